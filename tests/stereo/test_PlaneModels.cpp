// Plane fits on synthetic samples of known planes (q worked out by hand) and the world ->
// disparity plane conversion checked against ray-plane intersection and reprojection.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "SsTestScene.h"
#include "lsm/stereo/PlaneModels.h"

namespace lsm::stereo
{
namespace
{
StereoRig testRig()
{
	StereoRig r;
	r.width = 320;
	r.height = 240;
	r.fx = r.fy = 300;
	r.cx = 160;
	r.cy = 120;
	r.baseline_m = 0.12;
	r.T_robot_cam = testdata::cameraOnRobot(1.0, 15.0 * M_PI / 180);
	return r;
}

/** Disparity of pixel (c, r) on the robot-frame plane n.p + w = 0, by intersecting the pixel's ray. */
double disparityByRay(const StereoRig& rig, const WorldPlane& pl, double c, double r)
{
	const mrpt::math::TPoint3D ray_cam((c - rig.cx) / rig.fx, (r - rig.cy) / rig.fy, 1.0);
	mrpt::math::TPoint3D o, q;
	rig.T_robot_cam.composePoint(mrpt::math::TPoint3D(0, 0, 0), o);
	rig.T_robot_cam.composePoint(ray_cam, q);
	const double dir[3] = {q.x - o.x, q.y - o.y, q.z - o.z};
	const double s = -(pl.distance(o.x, o.y, o.z)) / (pl.nx * dir[0] + pl.ny * dir[1] + pl.nz * dir[2]);
	return rig.fx * rig.baseline_m / s;	 // s = camera depth since ray_cam.z = 1
}

/** Samples (features + disparities) of pixels on a world plane, with a fraction of gross outliers. */
void samplePlane(const PlaneBasis& basis, const StereoRig& rig, const WorldPlane& pl, int r0, int r1, double outliers, std::vector<float>& g,
				 std::vector<float>& d)
{
	std::mt19937 rng(3);
	std::uniform_real_distribution<double> u(0, 1);
	for (int r = r0; r < r1; r += 3)
		for (int c = 10; c < rig.width - 10; c += 7)
		{
			const double disp = disparityByRay(rig, pl, c, r);
			if (!(disp > 0)) continue;
			const auto f = basis.feature(c, r);
			g.insert(g.end(), {float(f[0]), float(f[1]), float(f[2])});
			d.push_back(float(u(rng) < outliers ? disp + 5 + 20 * u(rng) : disp));
		}
}
}  // namespace

TEST(PlaneModels, HorizontalFitRecoversHeight)
{
	const auto rig = testRig();
	const PlaneBasis basis(rig);
	for (double h : {0.0, -0.3, 0.25})
	{
		WorldPlane pl;	// z - h = 0  ->  q3 = -h
		pl.kind = PlaneKind::Horizontal;
		pl.nz = 1;
		pl.w = -h;
		std::vector<float> g, d;
		samplePlane(basis, rig, pl, 170, 240, 0.3, g, d);
		ASSERT_GT(d.size(), 100u);
		const auto fit = fitPlaneRobust(g, d, {false, false, true}, PlaneFitSettings(), 1);
		ASSERT_TRUE(fit);
		const auto w = basis.worldPlane(fit->theta, PlaneKind::Horizontal);
		ASSERT_TRUE(w);
		EXPECT_NEAR(w->nz, 1.0, 1e-12);
		EXPECT_NEAR(w->w, -h, 2e-3) << "height " << h;
		EXPECT_NEAR(w->heightM(), h, 2e-3);
	}
}

TEST(PlaneModels, VerticalFitRecoversQ)
{
	const auto rig = testRig();
	const PlaneBasis basis(rig);
	// x = 4  ->  q = (1, 0, -4);  x + y = 4  ->  q = (1/sqrt2, 1/sqrt2, -4/sqrt2) = (0.7071, 0.7071, -2.8284)
	const double s2 = std::sqrt(0.5);
	const WorldPlane planes[2] = {{PlaneKind::Vertical, 1, 0, 0, -4}, {PlaneKind::Vertical, s2, s2, 0, -4 * s2}};
	for (const auto& pl : planes)
	{
		std::vector<float> g, d;
		samplePlane(basis, rig, pl, 0, 110, 0.25, g, d);
		ASSERT_GT(d.size(), 100u);
		const auto fit = fitPlaneRobust(g, d, {true, true, false}, PlaneFitSettings(), 2);
		ASSERT_TRUE(fit);
		const auto w = basis.worldPlane(fit->theta, PlaneKind::Vertical);
		ASSERT_TRUE(w);
		EXPECT_NEAR(w->nx, pl.nx, 1e-3);
		EXPECT_NEAR(w->ny, pl.ny, 1e-3);
		EXPECT_EQ(w->nz, 0.0);
		EXPECT_NEAR(w->w, pl.w, 5e-3);
	}
}

TEST(PlaneModels, GeneralFitInDisparitySpace)
{
	// d = 0.05 c - 0.02 r + 12 on a 200 x 100 image, 30 % outliers
	const PlaneBasis basis(200, 100);
	std::vector<float> g, d;
	std::mt19937 rng(5);
	std::uniform_real_distribution<double> u(0, 1);
	for (int r = 0; r < 100; r += 2)
		for (int c = 0; c < 200; c += 3)
		{
			const auto f = basis.feature(c, r);
			g.insert(g.end(), {float(f[0]), float(f[1]), float(f[2])});
			const double v = 0.05 * c - 0.02 * r + 12;
			d.push_back(float(u(rng) < 0.3 ? v - 8 * u(rng) - 2 : v));
		}
	const auto fit = fitPlaneRobust(g, d, {true, true, true}, PlaneFitSettings(), 3);
	ASSERT_TRUE(fit);
	const auto p = basis.disparityPlane(fit->theta);
	EXPECT_NEAR(p.a, 0.05, 1e-4);
	EXPECT_NEAR(p.b, -0.02, 1e-4);
	EXPECT_NEAR(p.e, 12, 2e-2);
	EXPECT_GT(fit->inliers, static_cast<int>(0.6 * d.size()));
}

TEST(PlaneModels, DegenerateFitsAreRejected)
{
	const PlaneBasis basis(200, 100);
	std::vector<float> g, d;
	for (int c = 0; c < 200; ++c)  // one row only: the row slope b is undetermined
	{
		const auto f = basis.feature(c, 40);
		g.insert(g.end(), {float(f[0]), float(f[1]), float(f[2])});
		d.push_back(float(0.1 * c + 3));
	}
	EXPECT_FALSE(fitPlaneRobust(g, d, {true, true, true}, PlaneFitSettings(), 1));
	const std::vector<float> d7(d.size(), 7.0f);
	const auto c7 = fitPlaneRobust(g, d7, {false, false, true}, PlaneFitSettings(), 1);  // a constant still fits
	ASSERT_TRUE(c7);
	EXPECT_NEAR(basis.disparityPlane(c7->theta).e, 7.0, 1e-6);
	std::vector<float> g3(g.begin(), g.begin() + 9), d3(d.begin(), d.begin() + 3);
	EXPECT_FALSE(fitPlaneRobust(g3, d3, {true, true, true}, PlaneFitSettings(), 1));  // too few samples
	std::vector<float> gz(g.size(), 0.0f);
	EXPECT_FALSE(fitPlaneRobust(gz, d, {false, false, true}, PlaneFitSettings(), 1));  // all-zero features
}

TEST(PlaneModels, WorldToDisparityMatchesReprojection)
{
	const auto rig = testRig();
	const PlaneBasis basis(rig);
	const double s2 = std::sqrt(0.5);
	const WorldPlane planes[3] = {{PlaneKind::Horizontal, 0, 0, 1, 0.2}, {PlaneKind::Vertical, s2, -s2, 0, -3}, {PlaneKind::General, 0.6, 0, 0.8, -2}};
	for (const auto& pl : planes)
	{
		const auto dp = basis.toDisparity(pl);
		ASSERT_TRUE(dp);
		int checked = 0;
		for (int r = 0; r < rig.height; r += 20)
			for (int c = 0; c < rig.width; c += 20)
			{
				const double d = disparityByRay(rig, pl, c, r);
				if (!(d > 0.5)) continue;
				++checked;
				EXPECT_NEAR(dp->at(c, r), d, 1e-6 * std::max(1.0, d)) << "pixel " << c << "," << r;
				// the reprojected 3D point of (c, r, d) lies on the plane
				mrpt::math::TPoint3D pc((c - rig.cx) * rig.baseline_m / d, (r - rig.cy) * rig.fx * rig.baseline_m / (rig.fy * d), rig.fx * rig.baseline_m / d), pr;
				rig.T_robot_cam.composePoint(pc, pr);
				EXPECT_NEAR(pl.distance(pr.x, pr.y, pr.z), 0.0, 1e-9);
			}
		EXPECT_GT(checked, 20);
		const auto th = basis.theta(pl);
		ASSERT_TRUE(th);
		const auto back = basis.worldPlane(*th, pl.kind);
		ASSERT_TRUE(back);
		const double sgn = back->w * pl.w < 0 ? -1 : 1;	 // the same plane up to the sign convention
		EXPECT_NEAR(sgn * back->nx, pl.nx, 1e-9);
		EXPECT_NEAR(sgn * back->ny, pl.ny, 1e-9);
		EXPECT_NEAR(sgn * back->w, pl.w, 1e-9);
	}
	WorldPlane through_camera{PlaneKind::Horizontal, 0, 0, 1, -1.0};  // z = 1: the camera centre's height
	EXPECT_FALSE(basis.toDisparity(through_camera));
	EXPECT_FALSE(basis.worldPlane({0, 0, 0}, PlaneKind::General));
}

}  // namespace lsm::stereo
