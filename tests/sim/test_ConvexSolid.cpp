// ConvexSolid ray hits and heights by hand; SceneIndex::cast against the brute-force reference.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "SimTestScenes.h"
#include "lsm/sim/ConvexSolid.h"
#include "lsm/sim/SceneIndex.h"

namespace lsm::sim
{
namespace
{
using Eigen::Vector3d;
constexpr double kInf = std::numeric_limits<double>::infinity();

/** Outward normal of the plane a hit entered through. */
Vector3d entryNormal(const ConvexSolid& s, const RayHit& h) { return s.planes()[h.plane].n; }

void expectVecNear(const Vector3d& a, const Vector3d& b, double tol)
{
	EXPECT_NEAR(a.x(), b.x(), tol);
	EXPECT_NEAR(a.y(), b.y(), tol);
	EXPECT_NEAR(a.z(), b.z(), tol);
}
}  // namespace

TEST(ConvexSolid, BoxRayHitsByHand)
{
	// x in [0, 2], y in [1.5, 2.5], z in [0, 1].
	const ConvexSolid b = ConvexSolid::box({1, 2, 0.5}, {2, 1, 1}, 0.0, 0);
	RayHit h;
	ASSERT_TRUE(b.intersect({-3, 2, 0.5}, {1, 0, 0}, 0, kInf, h));
	EXPECT_NEAR(h.t, 3.0, 1e-12);
	expectVecNear(entryNormal(b, h), {-1, 0, 0}, 1e-12);
	ASSERT_TRUE(b.intersect({1, 2, 5}, {0, 0, -1}, 0, kInf, h));
	EXPECT_NEAR(h.t, 4.0, 1e-12);
	expectVecNear(entryNormal(b, h), {0, 0, 1}, 1e-12);
	ASSERT_TRUE(b.intersect({0.5, 7, 0.2}, {0, -1, 0}, 0, kInf, h));
	EXPECT_NEAR(h.t, 4.5, 1e-12);
	expectVecNear(entryNormal(b, h), {0, 1, 0}, 1e-12);
	// Oblique, 45 deg down through the x = 0 face at z = 0.8: t = sqrt(2).
	const Vector3d d = Vector3d(1, 0, -1).normalized();
	ASSERT_TRUE(b.intersect({-1, 2, 1.8}, d, 0, kInf, h));
	EXPECT_NEAR(h.t, std::sqrt(2.0), 1e-12);
	expectVecNear(entryNormal(b, h), {-1, 0, 0}, 1e-12);
	// Misses: beside, pointing away, beyond t_max, and from inside (no entry).
	EXPECT_FALSE(b.intersect({-3, 3, 0.5}, {1, 0, 0}, 0, kInf, h));
	EXPECT_FALSE(b.intersect({-3, 2, 0.5}, {-1, 0, 0}, 0, kInf, h));
	EXPECT_FALSE(b.intersect({-3, 2, 0.5}, {1, 0, 0}, 0, 2.999, h));
	EXPECT_FALSE(b.intersect({1, 2, 0.5}, {1, 0, 0}, 0, kInf, h));
	// AABB.
	expectVecNear(b.aabbMin(), {0, 1.5, 0}, 1e-12);
	expectVecNear(b.aabbMax(), {2, 2.5, 1}, 1e-12);
}

TEST(ConvexSolid, RotatedBoxHitsTheDiagonalFace)
{
	// A 2 x 2 x 2 cube at the origin turned by 45 deg: corners at (+-sqrt2, 0), (0, +-sqrt2).
	// The face between (-sqrt2, 0) and (0, sqrt2) lies on -x + y = sqrt2, normal (-1, 1, 0)/sqrt2.
	const ConvexSolid b = ConvexSolid::box({0, 0, 0}, {2, 2, 2}, M_PI / 4, 0);
	RayHit h;
	ASSERT_TRUE(b.intersect({-5, 0.3, 0}, {1, 0, 0}, 0, kInf, h));
	EXPECT_NEAR(h.t, 5 + 0.3 - std::sqrt(2.0), 1e-12);
	expectVecNear(entryNormal(b, h), Vector3d(-1, 1, 0).normalized(), 1e-12);
	expectVecNear(b.aabbMax(), {std::sqrt(2.0), std::sqrt(2.0), 1}, 1e-12);
}

TEST(ConvexSolid, VerticalIntervalOfABox)
{
	const ConvexSolid b = ConvexSolid::box({1, 2, 0.5}, {2, 1, 1}, 0.0, 0);
	double lo, hi;
	ASSERT_TRUE(b.verticalInterval(0.3, 2.2, lo, hi));
	EXPECT_NEAR(lo, 0.0, 1e-12);
	EXPECT_NEAR(hi, 1.0, 1e-12);
	EXPECT_FALSE(b.verticalInterval(2.1, 2.2, lo, hi));
}

TEST(ConvexSolid, WedgeTopHeightByHand)
{
	// 4 m long along +x from (0, 0), 2 m wide, rising 0 -> 0.4: top z = 0.1 x.
	const ConvexSolid w = ConvexSolid::wedge({0, 0}, 0.0, 4.0, 2.0, 0.0, 0.4, -3.0, 0);
	double lo, hi;
	for (double x : {0.5, 2.0, 3.9})
	{
		ASSERT_TRUE(w.verticalInterval(x, 0.5, lo, hi)) << x;
		EXPECT_NEAR(hi, 0.1 * x, 1e-12) << x;
		EXPECT_NEAR(lo, -3.0, 1e-12) << x;
	}
	EXPECT_FALSE(w.verticalInterval(2.0, 1.01, lo, hi));  // beside (|y| > 1)
	EXPECT_FALSE(w.verticalInterval(4.01, 0.0, lo, hi));  // beyond the high end
	const int top = w.topPlaneAt(2.0, 0.0);
	ASSERT_GE(top, 0);
	const Vector3d n = w.planes()[top].n;
	expectVecNear(n, Vector3d(-0.1, 0, 1).normalized(), 1e-12);
	EXPECT_NEAR(std::acos(n.z()) * 180 / M_PI, std::atan(0.1) * 180 / M_PI, 1e-9);
	// A vertical ray down at x = 2 enters through the top at z = 0.2.
	RayHit h;
	ASSERT_TRUE(w.intersect({2, 0.5, 5}, {0, 0, -1}, 0, kInf, h));
	EXPECT_NEAR(h.t, 4.8, 1e-12);
	EXPECT_EQ(h.plane, top);
	// Going down instead (a curb cut), turned to run along +y from (1, 1): z = 0.4 - 0.1 d.
	const ConvexSolid c = ConvexSolid::wedge({1, 1}, M_PI / 2, 4.0, 2.0, 0.4, 0.0, -3.0, 0);
	ASSERT_TRUE(c.verticalInterval(1.5, 2.0, lo, hi));
	EXPECT_NEAR(hi, 0.4 - 0.1 * 1.0, 1e-12);
	EXPECT_NEAR(c.aabbMax().z(), 0.4, 1e-12);
}

class SceneIndexTest : public test::SceneFileTest
{
};

TEST_F(SceneIndexTest, CastEqualsBruteForceOnRandomRays)
{
	const Scene s = load(test::sceneText(R"(  - {type: ground, rect: [-2, -6, 6, 6], height: 0}
  - {type: ground, rect: [6, -6, 12, 0], height: -0.3}
  - {type: ground, rect: [6, 0, 12, 6], height: 0.2}
  - {type: ramp, from: [2, -4], to: [5, -4], width: 1.5, z_from: 0, z_to: 0.4}
  - {type: stairs, from: [7, 2], direction_deg: 90, width: 1.2, count: 5, rise: 0.15, run: 0.3}
  - {type: curb, from: [6, -6], to: [6, 0], width: 0.15, height: 0.05}
  - {type: table, center: [3, 2], size: [1.2, 0.8], yaw_deg: 20}
  - {type: chair, center: [3, 3.2], yaw_deg: -70}
  - {type: railing, from: [-1, -5], to: [4, -2], height: 0.9}
  - {type: fence, from: [8, -5], to: [11, -5], height: 1.2}
  - {type: pole, center: [1, 1], radius: 0.08, height: 3}
  - {type: planter, center: [9, 3], size: [1.5, 0.8], plants: 5}
  - {type: door_frame, center: [0, -3], yaw_deg: 30}
  - {type: wall, from: [-2, 5.5], to: [12, 5.5], thickness: 0.2, height: 2.5}
  - {type: box, center: [10, -2], size: [0.6, 0.4, 0.5], yaw_deg: 33, base_z: -0.3}
  - {type: box, center: [4.5, 0], size: [0.3, 0.3, 1.5], yaw_deg: 10}
)"));
	ASSERT_GT(s.solids.size(), 60u);
	const SceneIndex index(s);
	std::mt19937 rng(20260101);
	std::uniform_real_distribution<double> ux(-4, 14), uy(-8, 8), uz(0.05, 4), ut(0.5, 40);
	std::normal_distribution<double> n01;
	int hits = 0, ties = 0;
	const int kRays = 4000;
	for (int i = 0; i < kRays; ++i)
	{
		const Vector3d o(ux(rng), uy(rng), uz(rng));
		Vector3d d(n01(rng), n01(rng), n01(rng));
		if (i % 4 == 0) d.z() = -std::abs(d.z());	 // towards the floor and the objects on it
		if (i % 4 == 1) d.z() = 0;	// laser-like horizontal rays
		if (i % 50 == 2) d.x() = 0;	 // rays in the y-z plane (no x step in the DDA)
		if (i % 50 == 3) d.y() = 0, d.x() = 0;	// vertical rays
		d.normalize();
		const double t_max = ut(rng);
		SurfaceHit fast, ref;
		const bool hf = index.cast(o, d, t_max, fast), hr = index.castBruteForce(o, d, t_max, ref);
		ASSERT_EQ(hf, hr) << "ray " << i;
		if (!hr) continue;
		++hits;
		ASSERT_NEAR(fast.t, ref.t, 1e-9) << "ray " << i;
		if (fast.solid != ref.solid)
		{
			// Only acceptable when two solids are entered at the same t (touching faces).
			RayHit other;
			ASSERT_TRUE(s.solids[fast.solid].intersect(o, d, 0, kInf, other)) << "ray " << i;
			ASSERT_NEAR(other.t, ref.t, 1e-9) << "ray " << i;
			++ties;
			continue;
		}
		EXPECT_EQ(fast.plane, ref.plane) << "ray " << i;
		EXPECT_NEAR((fast.point - (o + d * ref.t)).norm(), 0.0, 1e-9) << "ray " << i;
		EXPECT_NEAR((fast.normal - ref.normal).norm(), 0.0, 1e-12) << "ray " << i;
	}
	// The test must exercise hits (not only misses) for the comparison to mean anything.
	EXPECT_GT(hits, kRays / 5);
	EXPECT_LT(ties, kRays / 100);
}

TEST_F(SceneIndexTest, SolidsAtListsTheOverlappingSolids)
{
	const Scene s = load(test::sceneText("  - {type: ground, rect: [-1, -2, 5, 2]}\n  - {type: box, center: [3, 0], size: [0.4, 0.4, 0.4]}\n"));
	const SceneIndex index(s, 0.5);
	EXPECT_EQ(index.solidsAt(3.0, 0.0), (std::vector<int>{0, 1}));
	EXPECT_EQ(index.solidsAt(0.0, 0.0), (std::vector<int>{0}));
	EXPECT_TRUE(index.solidsAt(50.0, 0.0).empty());
}
}  // namespace lsm::sim
