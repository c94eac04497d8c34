#pragma once
// An analytically rendered rectified pair of a two-plane scene for the segmentation-stereo tests:
// a textured ground z = 0 and a textured wall x = wall_x_m in the robot frame, seen by a rig 1 m
// above the ground looking along robot x, pitched down. Ground-truth disparity per left pixel.
#include <mrpt/math/CMatrixFixed.h>
#include <mrpt/poses/CPose3D.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "StereoTestData.h"
#include "lsm/stereo/StereoRig.h"

namespace lsm::stereo::testdata
{
struct TwoPlaneScene
{
	StereoRig rig;
	cv::Mat left, right;  //!< BGR
	cv::Mat gt_px;	//!< CV_32F disparity of the left image
	cv::Mat gt_kind;  //!< CV_8U: 1 ground, 2 wall
	double wall_x_m = 4.0;
};

/** Camera (z forward, x right, y down) on the robot at (0, 0, height), looking along robot x, pitched down. */
inline mrpt::poses::CPose3D cameraOnRobot(double height_m, double pitch_down_rad)
{
	mrpt::math::CMatrixDouble33 R0;	 // columns: camera x, y, z axes in the robot frame
	R0(0, 0) = 0, R0(0, 1) = 0, R0(0, 2) = 1;
	R0(1, 0) = -1, R0(1, 1) = 0, R0(1, 2) = 0;
	R0(2, 0) = 0, R0(2, 1) = -1, R0(2, 2) = 0;
	mrpt::math::CMatrixDouble33 Ry;	 // rotation about robot y: forward tilts down
	const double c = std::cos(pitch_down_rad), s = std::sin(pitch_down_rad);
	Ry(0, 0) = c, Ry(0, 1) = 0, Ry(0, 2) = s;
	Ry(1, 0) = 0, Ry(1, 1) = 1, Ry(1, 2) = 0;
	Ry(2, 0) = -s, Ry(2, 1) = 0, Ry(2, 2) = c;
	mrpt::math::CMatrixDouble33 R = Ry * R0;
	return mrpt::poses::CPose3D::FromRotationAndTranslation(R, mrpt::math::CVectorFixedDouble<3>({0.0, 0.0, height_m}));
}

/** Bilinear, wrapped sample of a CV_8U texture. */
inline double sampleTexture(const cv::Mat& tex, double u, double v)
{
	const double fu = std::floor(u), fv = std::floor(v);
	const int u0 = static_cast<int>(fu), v0 = static_cast<int>(fv);
	auto at = [&](int x, int y) { return static_cast<double>(tex.at<uint8_t>(((y % tex.rows) + tex.rows) % tex.rows, ((x % tex.cols) + tex.cols) % tex.cols)); };
	const double a = u - fu, b = v - fv;
	return (1 - a) * (1 - b) * at(u0, v0) + a * (1 - b) * at(u0 + 1, v0) + (1 - a) * b * at(u0, v0 + 1) + a * b * at(u0 + 1, v0 + 1);
}

/** Renders the scene; `texels_per_m` sets the texture scale; blank = uniform grey (no texture). */
inline TwoPlaneScene renderTwoPlaneScene(int width = 320, int height = 240, bool blank = false, double texels_per_m = 60)
{
	TwoPlaneScene s;
	auto& rig = s.rig;
	rig.width = width;
	rig.height = height;
	rig.fx = rig.fy = 0.9 * width;
	rig.cx = (width - 1) / 2.0;
	rig.cy = (height - 1) / 2.0;
	rig.baseline_m = 0.12;
	rig.T_robot_cam = cameraOnRobot(1.0, 15.0 * M_PI / 180);
	const cv::Mat ground_tex = randomTexture(512, 512, 1.2, 50, 7), wall_tex = randomTexture(512, 512, 1.2, 50, 11);
	const auto R = rig.T_robot_cam.getRotationMatrix();
	const double t[3] = {rig.T_robot_cam.x(), rig.T_robot_cam.y(), rig.T_robot_cam.z()};
	s.left.create(height, width, CV_8UC3);
	s.right.create(height, width, CV_8UC3);
	s.gt_px.create(height, width, CV_32F);
	s.gt_kind.create(height, width, CV_8U);
	for (int cam = 0; cam < 2; ++cam)
		for (int r = 0; r < height; ++r)
			for (int c = 0; c < width; ++c)
			{
				const double ray[3] = {(c - rig.cx) / rig.fx, (r - rig.cy) / rig.fy, 1.0};
				double dir[3], o[3];
				for (int i = 0; i < 3; ++i)
				{
					dir[i] = R(i, 0) * ray[0] + R(i, 1) * ray[1] + R(i, 2) * ray[2];
					o[i] = t[i] + (cam == 1 ? R(i, 0) * rig.baseline_m : 0.0);
				}
				const double s_ground = dir[2] < -1e-9 ? -o[2] / dir[2] : 1e9;
				const double s_wall = dir[0] > 1e-9 ? (s.wall_x_m - o[0]) / dir[0] : 1e9;
				const bool ground = s_ground < s_wall;
				const double depth = std::min(s_ground, s_wall);
				const double p[3] = {o[0] + depth * dir[0], o[1] + depth * dir[1], o[2] + depth * dir[2]};
				double v = 128;
				if (!blank) v = ground ? sampleTexture(ground_tex, p[0] * texels_per_m, p[1] * texels_per_m + 256) : sampleTexture(wall_tex, p[1] * texels_per_m + 256, p[2] * texels_per_m);
				const auto g = cv::saturate_cast<uint8_t>(v);
				(cam == 0 ? s.left : s.right).at<cv::Vec3b>(r, c) = cv::Vec3b(g, cv::saturate_cast<uint8_t>(ground ? v * 0.8 : v), g);
				if (cam == 0)
				{
					s.gt_px.at<float>(r, c) = static_cast<float>(rig.fx * rig.baseline_m / depth);
					s.gt_kind.at<uint8_t>(r, c) = ground ? 1 : 2;
				}
			}
	return s;
}

}  // namespace lsm::stereo::testdata
