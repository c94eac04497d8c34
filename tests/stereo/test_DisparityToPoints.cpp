// DisparityToPoints: hand-computed reprojection of a few pixels into the camera, robot and map
// frames with a pitched, offset camera; pixel selection options; bad input.
#include <gtest/gtest.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/math/CMatrixFixed.h>

#include <cmath>
#include <stdexcept>

#include "lsm/core/Params.h"
#include "lsm/core/Trajectory.h"
#include "lsm/stereo/DisparityToPoints.h"

namespace lsm::stereo
{
namespace
{
constexpr double kPitch = 20.0 * M_PI / 180.0;

/** fx 500, fy 480, principal point (320, 240), baseline 0.1 m, 640x480; left camera 0.1 m ahead of
 * and 1.2 m above the robot origin, looking forward, pitched down 20 deg. */
StereoRig testRig()
{
	StereoRig rig;
	rig.width = 640;
	rig.height = 480;
	rig.fx = 500;
	rig.fy = 480;
	rig.cx = 320;
	rig.cy = 240;
	rig.baseline_m = 0.1;
	// Columns: camera x (right), y (down), z (forward) in robot axes (x forward, y left, z up).
	const double s = std::sin(kPitch), c = std::cos(kPitch);
	mrpt::math::CMatrixDouble33 R;
	R(0, 0) = 0, R(0, 1) = -s, R(0, 2) = c;
	R(1, 0) = -1, R(1, 1) = 0, R(1, 2) = 0;
	R(2, 0) = 0, R(2, 1) = -c, R(2, 2) = -s;
	mrpt::math::CVectorFixedDouble<3> t;
	t[0] = 0.1, t[1] = 0.0, t[2] = 1.2;
	rig.T_robot_cam = mrpt::poses::CPose3D(R, t);
	return rig;
}

cv::Mat emptyDisparity() { return cv::Mat(480, 640, CV_32FC1, cv::Scalar(kInvalidDisparity)); }

/** Three pixels: (col 420, row 300, d 25), (320, 240, 10), (100, 50, 50). */
cv::Mat threePixelDisparity()
{
	cv::Mat d = emptyDisparity();
	d.at<float>(300, 420) = 25.f;
	d.at<float>(240, 320) = 10.f;
	d.at<float>(50, 100) = 50.f;
	return d;
}

void expectPoint(const mrpt::math::TPoint3Df& p, double x, double y, double z, double tol = 1e-5)
{
	EXPECT_NEAR(p.x, x, tol);
	EXPECT_NEAR(p.y, y, tol);
	EXPECT_NEAR(p.z, z, tol);
}
}  // namespace

TEST(DisparityToPoints, CameraPoseMatchesCameraPoseOnRobot)
{
	// The hand-built rig pose is the one lsm::cameraPoseOnRobot gives (DESIGN §4 camera axes).
	const auto p = cameraPoseOnRobot(0.1, 0.0, 1.2, 0.0, kPitch);
	const auto R1 = p.getRotationMatrix(), R2 = testRig().T_robot_cam.getRotationMatrix();
	for (int i = 0; i < 3; ++i)
		for (int j = 0; j < 3; ++j) EXPECT_NEAR(R1(i, j), R2(i, j), 1e-12) << i << "," << j;
}

TEST(DisparityToPoints, PixelToCameraByHand)
{
	const auto rig = testRig();
	// Z = 500 * 0.1 / 25 = 2; X = (420 - 320) * 2 / 500 = 0.4; Y = (300 - 240) * 2 / 480 = 0.25
	const auto p = DisparityToPoints::pixelToCamera(420, 300, 25, rig);
	ASSERT_TRUE(p.has_value());
	EXPECT_NEAR(p->x, 0.4, 1e-12);
	EXPECT_NEAR(p->y, 0.25, 1e-12);
	EXPECT_NEAR(p->z, 2.0, 1e-12);
	EXPECT_FALSE(DisparityToPoints::pixelToCamera(10, 10, 0, rig).has_value());
	EXPECT_FALSE(DisparityToPoints::pixelToCamera(10, 10, kInvalidDisparity, rig).has_value());
}

TEST(DisparityToPoints, ThreePixelsInCameraRobotAndMapFrames)
{
	const auto rig = testRig();
	const DisparityToPoints d2p;
	StereoPoints cam, robot, map;
	const cv::Mat disp = threePixelDisparity();
	d2p.compute(disp, rig, mrpt::poses::CPose3D(), cam);
	ASSERT_EQ(cam.size(), 3u);
	// Row-major order: (100, 50) first, then (320, 240), then (420, 300).
	EXPECT_EQ(cam.pixels[0], 50 * 640 + 100);
	EXPECT_EQ(cam.pixels[1], 240 * 640 + 320);
	EXPECT_EQ(cam.pixels[2], 300 * 640 + 420);
	// (100, 50, 50): Z = 1, X = -220 / 500 = -0.44, Y = -190 / 480
	expectPoint(cam.points[0], -0.44, -190.0 / 480.0, 1.0);
	expectPoint(cam.points[1], 0.0, 0.0, 5.0);
	expectPoint(cam.points[2], 0.4, 0.25, 2.0);
	expectPoint(cam.origin, 0, 0, 0);

	// Robot frame: p = t + X * (0, -1, 0) + Y * (-sin, 0, -cos) + Z * (cos, 0, -sin), t = (0.1, 0, 1.2)
	d2p.compute(disp, rig, rig.T_robot_cam, robot);
	ASSERT_EQ(robot.size(), 3u);
	const double s = std::sin(kPitch), c = std::cos(kPitch);
	expectPoint(robot.points[2], 0.1 - 0.25 * s + 2 * c, -0.4, 1.2 - 0.25 * c - 2 * s);	// (1.893880, -0.4, 0.281037)
	expectPoint(robot.points[1], 0.1 + 5 * c, 0.0, 1.2 - 5 * s);
	expectPoint(robot.origin, 0.1, 0.0, 1.2);

	// Map frame: robot at (2, 1, 0) heading +y (yaw 90 deg): (x, y, z)_map = (2 - y_r, 1 + x_r, z_r)
	const mrpt::poses::CPose3D T_map_robot(2, 1, 0, M_PI / 2, 0, 0);
	d2p.computeInMap(disp, rig, T_map_robot, map);
	ASSERT_EQ(map.size(), 3u);
	expectPoint(map.points[2], 2.0 + 0.4, 1.0 + 0.1 - 0.25 * s + 2 * c, 1.2 - 0.25 * c - 2 * s);
	expectPoint(map.points[0], 2.0 - 0.44, 1.0 + 0.1 + (-190.0 / 480.0) * -s + 1.0 * c, 1.2 + (-190.0 / 480.0) * -c - s);
	expectPoint(map.origin, 2.0, 1.1, 1.2);
	EXPECT_EQ(map.width, 640);
}

TEST(DisparityToPoints, RangeLimitsDropNearAndFarPoints)
{
	cv::Mat disp = threePixelDisparity();
	disp.at<float>(10, 10) = 2.f;  // Z = 25 m
	disp.at<float>(20, 20) = 400.f;	 // Z = 0.125 m
	StereoPoints out;
	DisparityToPoints().compute(disp, testRig(), mrpt::poses::CPose3D(), out);
	EXPECT_EQ(out.size(), 3u);	// defaults keep 0.3 .. 10 m
	DisparityToPoints::Parameters p;
	p.min_range_m = 2.5;  // point at Z = 2 m with X, Y offsets has range sqrt(4.2225) = 2.055 m
	p.max_range_m = 40;  // the 25 m deep point lies 31.7 m from the camera
	DisparityToPoints(p).compute(disp, testRig(), mrpt::poses::CPose3D(), out);
	ASSERT_EQ(out.size(), 2u);	// 5 m and 25 m remain
	EXPECT_EQ(out.pixels[0], 10 * 640 + 10);
	EXPECT_EQ(out.pixels[1], 240 * 640 + 320);
}

TEST(DisparityToPoints, StepBorderAndMaskSelectPixels)
{
	const cv::Mat disp(480, 640, CV_32FC1, cv::Scalar(20.f));  // Z = 2.5 m everywhere
	StereoPoints out;
	DisparityToPoints::Parameters p;
	p.step_px = 4;
	p.border_px = 8;
	DisparityToPoints(p).compute(disp, testRig(), mrpt::poses::CPose3D(), out);
	// rows 8, 12, ..., 468 (116) x cols 8, 12, ..., 628 (156); corner ranges stay < 10 m
	EXPECT_EQ(out.size(), 116u * 156u);
	EXPECT_EQ(out.pixels.front(), 8 * 640 + 8);
	cv::Mat mask = cv::Mat::zeros(480, 640, CV_8UC1);
	mask(cv::Rect(100, 200, 10, 5)).setTo(255);
	p.step_px = 1;
	p.border_px = 0;
	DisparityToPoints(p).compute(disp, testRig(), mrpt::poses::CPose3D(), out, mask);
	EXPECT_EQ(out.size(), 50u);
	EXPECT_EQ(out.pixels.front(), 200 * 640 + 100);
}

TEST(DisparityToPoints, RejectsBadInput)
{
	StereoPoints out;
	const DisparityToPoints d2p;
	EXPECT_THROW(d2p.compute(cv::Mat(480, 640, CV_16SC1, cv::Scalar(0)), testRig(), {}, out), std::invalid_argument);
	EXPECT_THROW(d2p.compute(cv::Mat(240, 320, CV_32FC1, cv::Scalar(1)), testRig(), {}, out), std::invalid_argument);
	EXPECT_THROW(d2p.compute(emptyDisparity(), testRig(), {}, out, cv::Mat(10, 10, CV_8UC1)), std::invalid_argument);
	auto rig = testRig();
	rig.baseline_m = 0;
	EXPECT_THROW(d2p.compute(emptyDisparity(), rig, {}, out), std::invalid_argument);
}

TEST(DisparityToPoints, ParametersFromIniNameSectionAndKey)
{
	DisparityToPoints::Parameters p;
	p.loadFromConfigFile(mrpt::config::CConfigFileMemory(std::string("[pts]\nstep_px = 3\nmax_range_m = 7.5\n")), "pts");
	EXPECT_EQ(p.step_px, 3);
	EXPECT_DOUBLE_EQ(p.max_range_m, 7.5);
	try
	{
		p.loadFromConfigFile(mrpt::config::CConfigFileMemory(std::string("[pts]\nmax_range = 7.5\n")), "pts");
		FAIL() << "unknown key accepted";
	}
	catch (const ConfigError& e)
	{
		EXPECT_NE(std::string(e.what()).find("[pts] max_range"), std::string::npos) << e.what();
	}
	EXPECT_THROW(p.loadFromConfigFile(mrpt::config::CConfigFileMemory(std::string("[pts]\nstep_px = 0\n")), "pts"), ConfigError);
	EXPECT_THROW(p.loadFromConfigFile(mrpt::config::CConfigFileMemory(std::string("[pts]\nmin_range_m = 5\nmax_range_m = 4\n")), "pts"), ConfigError);
}

}  // namespace lsm::stereo
