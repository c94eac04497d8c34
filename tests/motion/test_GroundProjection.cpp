// Ground-plane geometry of the motion cue, against hand-computed points of the lsm-sim camera
// (config/sim.ini: 1.2 m high, 0.10 m forward, pitched down 20 deg, left camera 0.06 m left).
#include <gtest/gtest.h>

#include <cmath>

#include "lsm/core/Trajectory.h"
#include "lsm/motion/GroundProjection.h"

namespace lsm::motion
{
namespace
{
using mrpt::poses::CPose3D;

stereo::StereoRig simRig()
{
	stereo::StereoRig r;
	r.width = 640, r.height = 480;
	r.fx = r.fy = 320.0 / std::tan(30 * M_PI / 180);  // 554.26 px (60 deg horizontal field of view)
	r.cx = 319.5, r.cy = 239.5;
	r.baseline_m = 0.12;
	r.T_robot_cam = cameraPoseOnRobot(0.10, 0, 1.2, 0, 20 * M_PI / 180) + CPose3D(-0.06, 0, 0, 0, 0, 0);
	return r;
}
}  // namespace

TEST(GroundProjection, PrincipalRayHitsTheGroundWherePitchAndHeightSay)
{
	const GroundCamera cam(simRig(), CPose3D());
	const auto g = cam.pixelToGround(319.5, 239.5);
	ASSERT_TRUE(g);
	EXPECT_NEAR(g->x, 0.10 + 1.2 / std::tan(20 * M_PI / 180), 1e-9);  // 3.3970 m
	EXPECT_NEAR(g->y, 0.06, 1e-9);
	// The same pixel with the robot at (2, 1) facing north (+y): the point rotates by 90 deg.
	const GroundCamera north(simRig(), CPose3D(2, 1, 0, M_PI / 2, 0, 0));
	const auto h = north.pixelToGround(319.5, 239.5);
	ASSERT_TRUE(h);
	EXPECT_NEAR(h->x, 2 - 0.06, 1e-9);
	EXPECT_NEAR(h->y, 1 + 3.39697, 1e-5);
}

TEST(GroundProjection, PixelsAtOrAboveTheHorizonDoNotMeetTheGround)
{
	const auto rig = simRig();
	const GroundCamera cam(rig, CPose3D());
	const double horizon_v = rig.cy - rig.fy * std::tan(20 * M_PI / 180);  // 37.77
	EXPECT_FALSE(cam.pixelToGround(100, horizon_v - 0.5));
	EXPECT_FALSE(cam.pixelToGround(320, 0));
	const auto just_below = cam.pixelToGround(320, horizon_v + 0.5);
	ASSERT_TRUE(just_below);
	EXPECT_GT(just_below->x, 100.0);  // very far
	EXPECT_FALSE(cam.groundToPixel(-5, 0));	 // behind the camera
}

TEST(GroundProjection, PixelToGroundToPixelRoundTrips)
{
	const GroundCamera cam(simRig(), CPose3D(1.5, -0.5, 0, 0.3, 0, 0));
	for (const auto& [u, v] : {std::pair{0.0, 479.0}, std::pair{320.0, 240.0}, std::pair{639.0, 100.0}, std::pair{17.3, 333.3}})
	{
		const auto g = cam.pixelToGround(u, v);
		ASSERT_TRUE(g);
		const auto p = cam.groundToPixel(g->x, g->y);
		ASSERT_TRUE(p);
		EXPECT_NEAR(p->x, u, 1e-6);
		EXPECT_NEAR(p->y, v, 1e-6);
	}
}

TEST(GroundProjection, HomographyMapsGroundPointsBetweenTwoPoses)
{
	const auto rig = simRig();
	const GroundCamera c1(rig, CPose3D(0.5, 0, 0, 0.05, 0, 0)), c2(rig, CPose3D(0.2, 0.02, 0, 0, 0, 0));
	const cv::Matx33d H = groundHomography(c1, c2);
	for (const auto& [x, y] : {std::pair{3.0, 0.0}, std::pair{2.0, 1.0}, std::pair{6.0, -1.5}})
	{
		const auto p1 = c1.groundToPixel(x, y), p2 = c2.groundToPixel(x, y);
		ASSERT_TRUE(p1 && p2);
		const auto q = applyHomography(H, *p1);
		ASSERT_TRUE(q);
		EXPECT_NEAR(q->x, p2->x, 1e-6);
		EXPECT_NEAR(q->y, p2->y, 1e-6);
	}
	// Hand check: straight ahead, a ground point at horizontal distance D from the camera is atan(h / D)
	// below the horizon. The principal ray meets the ground 3.297 m ahead of the camera; the robot
	// backs up 0.5 m -> D = 3.797 m, 17.54 deg below the horizon, 2.46 deg above the principal ray.
	const GroundCamera a(rig, CPose3D()), b(rig, CPose3D(-0.5, 0, 0, 0, 0, 0));
	const auto q = applyHomography(groundHomography(a, b), cv::Point2d(319.5, 239.5));
	ASSERT_TRUE(q);
	const double expected_v = rig.cy + rig.fy * std::tan(std::atan(1.2 / (3.29697 + 0.5)) - 20 * M_PI / 180);
	EXPECT_NEAR(q->y, expected_v, 1e-3);
	EXPECT_NEAR(q->x, 319.5, 1e-6);
}
TEST(GroundProjection, InfiniteHomographyMapsDirectionsAndLeavesTheGroundsParallax)
{
	const auto rig = simRig();
	const CPose3D T1(0.3, -0.2, 0, 0.1, 0, 0), T2(0.1, 0.05, 0, -0.15, 0, 0);
	const GroundCamera c1(rig, T1), c2(rig, T2);
	const cv::Matx33d Hinf = infiniteHomography(c1, c2);
	auto project = [&](const GroundCamera& c, double x, double y, double z) {
		double lx, ly, lz;
		c.T_map_cam.inverseComposePoint(x, y, z, lx, ly, lz);
		return cv::Point2d(rig.fx * lx / lz + rig.cx, rig.fy * ly / lz + rig.cy);
	};
	// A point 1e7 m away in a few directions ahead: H_inf maps its pixel in camera 1 to camera 2.
	for (const auto& [yaw, elev] : {std::pair{0.0, 0.0}, std::pair{0.3, 0.1}, std::pair{-0.25, -0.15}})
	{
		const double D = 1e7, x = D * std::cos(elev) * std::cos(yaw), y = D * std::cos(elev) * std::sin(yaw), z = D * std::sin(elev);
		const auto q = applyHomography(Hinf, project(c1, x, y, z));
		ASSERT_TRUE(q);
		const auto p2 = project(c2, x, y, z);
		EXPECT_NEAR(q->x, p2.x, 1e-3);
		EXPECT_NEAR(q->y, p2.y, 1e-3);
	}
	// The camera turning about its own centre: ground and infinity move alike, no parallax. (The
	// robot turning on the spot moves this rig's camera, which sits off the robot's origin.)
	auto centred = rig;
	centred.T_robot_cam = cameraPoseOnRobot(0, 0, 1.2, 0, 20 * M_PI / 180);
	const GroundCamera a(centred, CPose3D(1, 1, 0, 0.2, 0, 0)), b(centred, CPose3D(1, 1, 0, 0.35, 0, 0));
	const cv::Matx33d H = groundHomography(a, b), Hi = infiniteHomography(a, b);
	for (const auto& px : {cv::Point2d(100, 400), cv::Point2d(320, 300), cv::Point2d(600, 450)})
	{
		const auto g = applyHomography(H, px), i = applyHomography(Hi, px);
		ASSERT_TRUE(g && i);
		EXPECT_NEAR(g->x, i->x, 1e-6);
		EXPECT_NEAR(g->y, i->y, 1e-6);
	}
}

}  // namespace lsm::motion
