#include "lsm/motion/GroundProjection.h"

namespace lsm::motion
{
GroundCamera::GroundCamera(const stereo::StereoRig& rig, const mrpt::poses::CPose3D& T_map_robot)
	: fx(rig.fx), fy(rig.fy), cx(rig.cx), cy(rig.cy), T_map_cam(T_map_robot + rig.T_robot_cam)
{
	const auto R = T_map_cam.getRotationMatrix();
	const cv::Matx33d K(fx, 0, cx, 0, fy, cy, 0, 0, 1);
	cv::Matx33d Rt;
	for (int i = 0; i < 3; ++i)
		for (int j = 0; j < 3; ++j) Rt(i, j) = R(j, i);
	const cv::Matx33d B(1, 0, -T_map_cam.x(), 0, 1, -T_map_cam.y(), 0, 0, -T_map_cam.z());
	G = K * Rt * B;
	G_inv = G.inv();
}

std::optional<mrpt::math::TPoint2D> GroundCamera::pixelToGround(double u, double v) const
{
	const cv::Vec3d g = G_inv * cv::Vec3d(u, v, 1.0);
	if (!(g[2] > 1e-12)) return std::nullopt;  // g[2] = 1 / depth: the ray meets z = 0 in front only if > 0
	return mrpt::math::TPoint2D(g[0] / g[2], g[1] / g[2]);
}

std::optional<cv::Point2d> GroundCamera::groundToPixel(double x, double y) const
{
	const cv::Vec3d p = G * cv::Vec3d(x, y, 1.0);
	if (!(p[2] > 1e-12)) return std::nullopt;  // p[2] = depth of the point
	return cv::Point2d(p[0] / p[2], p[1] / p[2]);
}

cv::Matx33d groundHomography(const GroundCamera& from, const GroundCamera& to) { return to.G * from.G_inv; }

cv::Matx33d infiniteHomography(const GroundCamera& from, const GroundCamera& to)
{
	const auto R1 = from.T_map_cam.getRotationMatrix(), R2 = to.T_map_cam.getRotationMatrix();
	cv::Matx33d R;	// R_2^T R_1
	for (int i = 0; i < 3; ++i)
		for (int j = 0; j < 3; ++j)
		{
			double v = 0;
			for (int k = 0; k < 3; ++k) v += R2(k, i) * R1(k, j);
			R(i, j) = v;
		}
	const cv::Matx33d K1(from.fx, 0, from.cx, 0, from.fy, from.cy, 0, 0, 1), K2(to.fx, 0, to.cx, 0, to.fy, to.cy, 0, 0, 1);
	return K2 * R * K1.inv();
}

std::optional<cv::Point2d> applyHomography(const cv::Matx33d& H, const cv::Point2d& p)
{
	const cv::Vec3d q = H * cv::Vec3d(p.x, p.y, 1.0);
	if (!(q[2] > 1e-12)) return std::nullopt;
	return cv::Point2d(q[0] / q[2], q[1] / q[2]);
}
}  // namespace lsm::motion
