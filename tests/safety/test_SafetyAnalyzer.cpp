// The 2009 safety analysis on hand-made 3D models (one scene per label) and through the voxel map.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <optional>
#include <random>

#include <mrpt/config/CConfigFileMemory.h>

#include "../common/ConfigErrorOf.h"
#include "lsm/maps/CLogOddsVoxelMap.h"
#include "lsm/safety/ReachMemory.h"
#include "lsm/safety/SafetyAnalyzer.h"

namespace
{
using lsm::Label;
using lsm::safety::ColumnSurfaces;
using lsm::safety::SafetyAnalyzer;
using lsm::safety::Surface;

/** Per cell centre: the solid runs [z_lo, z_top] of the column (bottom-up), empty = unobserved. */
using Scene = std::function<std::vector<std::pair<float, float>>(double x, double y)>;

/** A 6 m x 4 m window from (-1, -2), 5 cm cells. */
ColumnSurfaces makeColumns(const Scene& scene)
{
	ColumnSurfaces c;
	c.geom = lsm::GridGeometry::covering(-1.0, -2.0, 5.0, 2.0, 0.05);
	c.columns.resize(c.geom.cellCount());
	for (int iy = 0; iy < c.geom.height; ++iy)
		for (int ix = 0; ix < c.geom.width; ++ix)
		{
			auto& col = c.columns[c.geom.linear(ix, iy)];
			const double x = c.geom.centreX(ix), y = c.geom.centreY(iy);
			for (const auto& [lo, top] : scene(x, y))
			{
				Surface s;
				s.z_lo = lo, s.z_top = top, s.x = static_cast<float>(x), s.y = static_cast<float>(y);
				if (!col.empty()) col.back().gap_above = lo - col.back().z_top;
				col.push_back(s);
			}
		}
	return c;
}

std::vector<std::pair<float, float>> floorAt(double h) { return {{static_cast<float>(h) - 0.05f, static_cast<float>(h)}}; }

struct Result
{
	lsm::safety::SafetyAnalysis a;
	Label at(double x, double y) const { return a.map.labelAtPoint(x, y); }
	float slopeAt(double x, double y) const
	{
		const auto c = a.map.geom.cellOf(x, y);
		return a.map.slope_deg[a.map.geom.linear(c->ix, c->iy)];
	}
};

Result analyze(const Scene& s)
{
	SafetyAnalyzer an;
	return {an.analyze(makeColumns(s), 0.0, 0.0, 0.0)};
}

TEST(SafetyAnalyzer, LevelPlaneIsGround)
{
	const auto r = analyze([](double, double) { return floorAt(0.0); });
	EXPECT_EQ(r.at(2.0, 0.5), Label::Ground);
	EXPECT_EQ(r.at(4.9, -1.9), Label::Ground);
	EXPECT_NEAR(r.slopeAt(2.0, 0.5), 0.0, 0.1);
	EXPECT_GE(r.a.start_regions, 1);
}

TEST(SafetyAnalyzer, BoxIsAboveGround)
{
	const auto r = analyze([](double x, double y) {
		if (x > 2.0 && x < 2.6 && y > 0.0 && y < 0.8) return std::vector<std::pair<float, float>>{{-0.05f, 0.5f}};
		return floorAt(0.0);
	});
	EXPECT_EQ(r.at(2.3, 0.4), Label::AboveGround);
	EXPECT_EQ(r.at(1.5, 0.4), Label::Ground);
	EXPECT_EQ(r.at(3.0, 0.4), Label::Ground);
}

TEST(SafetyAnalyzer, StepDownIsBelowGroundWithDropOffEdgeOnTheLip)
{
	const auto r = analyze([](double x, double) { return floorAt(x > 3.0 ? -0.2 : 0.0); });
	EXPECT_EQ(r.at(3.5, 0.0), Label::BelowGround);
	EXPECT_EQ(r.at(2.975, 0.0), Label::DropOffEdge);  // the reachable cell along the lip
	EXPECT_EQ(r.at(2.9, 0.0), Label::Ground);
}

TEST(SafetyAnalyzer, DropSeenOnlyBeyondTheOccludedStripStillMakesAnEdge)
{
	// Stereo sees the lower side only beyond the strip the lip hides: 0.3 m unobserved.
	const auto r = analyze([](double x, double) {
		if (x > 3.0 && x < 3.3) return std::vector<std::pair<float, float>>{};
		return floorAt(x > 3.0 ? -0.3 : 0.0);
	});
	EXPECT_EQ(r.at(2.975, 0.5), Label::DropOffEdge);
	EXPECT_EQ(r.at(3.15, 0.5), Label::Unknown);
	EXPECT_EQ(r.at(3.6, 0.5), Label::BelowGround);
}

TEST(SafetyAnalyzer, EightDegreeRampIsGroundWithItsSlope)
{
	const double k = std::tan(8.0 * M_PI / 180);
	const auto r = analyze([&](double x, double) { return floorAt(x > 1.5 ? (x - 1.5) * k : 0.0); });
	EXPECT_EQ(r.at(3.5, 0.0), Label::Ground);
	EXPECT_NEAR(r.slopeAt(3.5, 0.0), 8.0, 1.0);
	EXPECT_NEAR(r.slopeAt(0.5, 0.0), 0.0, 1.0);
}

TEST(SafetyAnalyzer, TwentyDegreeRampIsNotGround)
{
	const double k = std::tan(20.0 * M_PI / 180);
	const auto r = analyze([&](double x, double) { return floorAt(x > 2.0 ? (x - 2.0) * k : 0.0); });
	EXPECT_EQ(r.at(1.0, 0.0), Label::Ground);
	EXPECT_EQ(r.at(3.0, 0.0), Label::AboveGround);
	EXPECT_EQ(r.at(4.0, 1.0), Label::AboveGround);
}

Result analyzeWith(const Scene& s, double min_incline_length_m)
{
	SafetyAnalyzer an;
	an.params.min_incline_length_m = min_incline_length_m;
	return {an.analyze(makeColumns(s), 0.0, 0.0, 0.0)};
}

/** Floor at 0 up to x = 2, then down by `drop` over `length` (a plane), then level. */
Scene slopeDown(double drop, double length)
{
	return [=](double x, double) { return floorAt(x < 2.0 ? 0.0 : x < 2.0 + length ? -(x - 2.0) * drop / length : -drop); };
}

TEST(SafetyAnalyzer, ShortSlopedStripIsABlurredStepNotARamp)
{
	// Stereo at range blurs a 0.11 m drop's lip into a 0.55 m strip of 11.3 deg (within
	// max_slope_deg + slope_tolerance_deg = 11.5). Taken for a ramp, it would carry reachability
	// down to the lower level; as a step (rise 0.11 m > max_step_m) it does not.
	const auto off = analyzeWith(slopeDown(0.11, 0.55), 0.0);
	ASSERT_EQ(off.at(3.5, 0.0), Label::Ground);	 // the rule off: the strip is a ramp
	const auto r = analyzeWith(slopeDown(0.11, 0.55), 0.8);
	EXPECT_EQ(r.at(3.5, 0.0), Label::BelowGround);
	EXPECT_EQ(r.at(1.5, 0.0), Label::Ground);
	// A real ramp of the same slope, 1.2 m long (a curb cut), stays traversable.
	const auto ramp = analyzeWith(slopeDown(0.24, 1.2), 0.8);
	EXPECT_EQ(ramp.at(2.6, 0.0), Label::Ground);
	EXPECT_EQ(ramp.at(4.0, 0.0), Label::Ground);
	EXPECT_NEAR(ramp.slopeAt(2.6, 0.0), 11.3, 1.0);
}

TEST(SafetyAnalyzer, OnlyTheRegionTheRobotStandsOnStartsReachability)
{
	// A level 4.5 cm below the robot's floor begins 2.5 m ahead, inside the 3 m start radius and
	// within the seed height tolerance (max_step_m + 0.02), behind a 4.5 cm step. Only the robot's
	// own (larger) region seeds reachability, and the step keeps the lower level out of it.
	const auto r = analyze([](double x, double) { return floorAt(x > 2.5 ? -0.045 : 0.0); });
	EXPECT_EQ(r.a.start_regions, 1);
	int lower = 0, upper = 0;
	for (const auto& R : r.a.regions)
	{
		if (R.cells < 100) continue;
		if (std::abs(R.c + 0.045) < 0.005)
		{
			++lower;
			EXPECT_FALSE(R.reachable);
		}
		if (std::abs(R.c) < 0.005)
		{
			++upper;
			EXPECT_TRUE(R.reachable);
		}
	}
	EXPECT_EQ(lower, 1);
	EXPECT_EQ(upper, 1);
}

TEST(SafetyAnalyzer, TableOverhangIsAboveGround)
{
	const auto r = analyze([](double x, double y) {
		if (x > 2.0 && x < 3.0 && y > -0.5 && y < 0.5) return std::vector<std::pair<float, float>>{{-0.05f, 0.0f}, {0.70f, 0.74f}};
		return floorAt(0.0);
	});
	EXPECT_EQ(r.at(2.5, 0.0), Label::AboveGround);
	EXPECT_EQ(r.at(3.5, 0.0), Label::Ground);
}

TEST(SafetyAnalyzer, NoisyFloorWithHolesStaysGround)
{
	std::mt19937 rng(3);
	std::normal_distribution<double> noise(0.0, 0.006);
	std::uniform_real_distribution<double> u(0, 1);
	const auto r = analyze([&](double, double) {
		if (u(rng) < 0.15) return std::vector<std::pair<float, float>>{};  // texture-less holes
		return floorAt(noise(rng));
	});
	int ground = 0, hazard = 0;
	for (size_t i = 0; i < r.a.map.labels.size(); ++i)
	{
		ground += r.a.map.labels[i] == lsm::code(Label::Ground);
		hazard += lsm::isUnsafe(static_cast<Label>(r.a.map.labels[i]));
	}
	EXPECT_GT(ground, 7500);  // of 9600 cells, ~8160 observed
	EXPECT_LT(hazard, 50);
}

TEST(SafetyAnalyzer, EmptyModelIsUnknownEverywhere)
{
	const auto r = analyze([](double, double) { return std::vector<std::pair<float, float>>{}; });
	for (uint8_t l : r.a.map.labels) ASSERT_EQ(l, lsm::code(Label::Unknown));
	EXPECT_EQ(r.a.start_regions, 0);
}

TEST(SafetyAnalyzer, FromTheVoxelMapEndToEnd)
{
	// Points on the floor z = 0 and on a 0.6 m box, seen three times from a camera at 1.2 m.
	lsm::CLogOddsVoxelMap map;
	std::vector<mrpt::math::TPoint3Df> pts;
	for (double x = 1.5; x < 4.5; x += 0.02)
		for (double y = -1.0; y < 1.0; y += 0.02)
		{
			const bool box = x > 3.0 && x < 3.5 && y > -0.25 && y < 0.25;
			pts.push_back({static_cast<float>(x), static_cast<float>(y), box ? 0.6f : 0.01f});
		}
	for (double z = 0.0; z < 0.6; z += 0.02)
		for (double y = -0.24; y < 0.25; y += 0.02) pts.push_back({3.01f, static_cast<float>(y), static_cast<float>(z)});
	for (int k = 0; k < 3; ++k) map.insertPointCloud(pts, mrpt::math::TPoint3D(0, 0, 1.2));
	const ColumnSurfaces cols = SafetyAnalyzer::extractColumns(map);
	SafetyAnalyzer an;
	const auto a = an.analyze(cols, 0.0, 0.0, 0.0);
	EXPECT_EQ(a.map.labelAtPoint(2.0, 0.5), Label::Ground);
	EXPECT_EQ(a.map.labelAtPoint(3.25, 0.0), Label::AboveGround);
	EXPECT_EQ(a.map.labelAtPoint(0.5, 0.0), Label::Unknown);  // never seen
}
}  // namespace

namespace
{
TEST(SafetyAnalyzer, NoisyStereoRampThroughTheVoxelMapKeepsItsSlope)
{
	// A camera 1 m high drives from x = 0 to 2 m towards an 8 deg ramp (x = 2.5..5.5, on level
	// floor), 25 frames. Each point is displaced along its ray by stereo-like noise,
	// sigma = 0.004 m x range^2 (1.6 cm at 2 m, 10 cm at 5 m): far views scatter a surface over
	// several 5 cm voxels, near views are precise. The column heights must follow the ramp, not
	// step in 5 cm terraces (which make every terrace level and the ramp unreachable).
	const double k = std::tan(8.0 * M_PI / 180);
	auto truth = [&](double x) { return x > 2.5 ? std::min(x - 2.5, 3.0) * k : 0.0; };
	lsm::CLogOddsVoxelMap map;
	map.recentre(3.5, 0.0);
	std::mt19937 rng(7);
	std::normal_distribution<double> unit(0.0, 1.0);
	for (int f = 0; f < 25; ++f)
	{
		const mrpt::math::TPoint3D cam(2.0 * f / 24.0, 0.0, 1.0);
		std::vector<mrpt::math::TPoint3Df> pts;
		for (double x = cam.x + 1.0; x < 6.5; x += 0.025)
			for (double y = -0.8; y < 0.8; y += 0.025)
			{
				const double z = truth(x), dx = x - cam.x, dy = y - cam.y, dz = z - cam.z;
				const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
				const double e = 0.004 * r * r * unit(rng) / r;
				pts.push_back({static_cast<float>(x + e * dx), static_cast<float>(y + e * dy), static_cast<float>(z + e * dz)});
			}
		map.insertPointCloud(pts, cam);
	}
	const ColumnSurfaces cols = SafetyAnalyzer::extractColumns(map);
	std::vector<double> err;
	for (double x = 3.0; x < 5.2; x += 0.05)
		for (double y = -0.5; y < 0.5; y += 0.05)
		{
			const auto c = cols.geom.cellOf(x, y);
			ASSERT_TRUE(c.has_value());
			const auto& col = cols.at(c->ix, c->iy);
			ASSERT_FALSE(col.empty()) << "x = " << x << " y = " << y;
			err.push_back(std::abs(col.back().z_top - truth(cols.geom.centreX(c->ix))));
		}
	std::nth_element(err.begin(), err.begin() + err.size() / 2, err.end());
	EXPECT_LT(err[err.size() / 2], 0.012);	// terraces: median error ~ a quarter voxel (1.25 cm) and worse

	SafetyAnalyzer an;
	const auto a = an.analyze(cols, 2.0, 0.0, 0.0);
	for (double x : {3.0, 4.0, 5.0})
	{
		EXPECT_EQ(a.map.labelAtPoint(x, 0.0), Label::Ground) << "x = " << x;
		const auto c = a.map.geom.cellOf(x, 0.0);
		EXPECT_NEAR(a.map.slope_deg[a.map.geom.linear(c->ix, c->iy)], 8.0, 2.0) << "x = " << x;
	}
}
/** Robot's floor at 0 up to x = 1.5, an 8 deg ramp to x = 2.5 (rise 0.14 m), upper level beyond.
 * With `ramp_seen` false the ramp and the floor next to it are unobserved (left the window). */
Scene rampToUpperLevel(bool ramp_seen, double upper = 0.1405)
{
	const double k = std::tan(8.0 * M_PI / 180);
	return [=](double x, double) {
		if (!ramp_seen && x > 1.2 && x < 2.7) return std::vector<std::pair<float, float>>{};
		if (x < 1.5) return floorAt(0.0);
		if (x < 2.5) return floorAt((x - 1.5) * k);
		return floorAt(ramp_seen ? 0.1405 : upper);
	};
}

SafetyAnalyzer memoryAnalyzer()
{
	SafetyAnalyzer an;
	an.params.prior_seed_fraction = 0.5;
	return an;
}

TEST(SafetyAnalyzer, ReachabilityVerdictsPerCell)
{
	const auto an = memoryAnalyzer();
	const auto a = an.analyze(makeColumns(rampToUpperLevel(true)), 0.0, 0.0, 0.0, nullptr);
	const auto verdict = [&](double x, double y) { const auto c = a.map.geom.cellOf(x, y); return a.reachable[a.map.geom.linear(c->ix, c->iy)]; };
	EXPECT_EQ(verdict(3.5, 0.0), lsm::safety::SafetyAnalysis::kReached);  // up the ramp
	const auto b = an.analyze(makeColumns(rampToUpperLevel(false)), 0.0, 0.0, 0.0, nullptr);
	const auto c = b.map.geom.cellOf(3.5, 0.0), e = b.map.geom.cellOf(2.0, 0.0);
	EXPECT_EQ(b.reachable[b.map.geom.linear(c->ix, c->iy)], lsm::safety::SafetyAnalysis::kNotReached);
	EXPECT_EQ(b.reachable[b.map.geom.linear(e->ix, e->iy)], lsm::safety::SafetyAnalysis::kUnobserved);
}

TEST(SafetyAnalyzer, MemoryKeepsASurfaceReachableAfterItsRampLeftTheWindow)
{
	const auto an = memoryAnalyzer();
	lsm::safety::ReachMemory memory;
	memory.record(an.analyze(makeColumns(rampToUpperLevel(true)), 0.0, 0.0, 0.0, &memory));
	EXPECT_EQ(memory.countAt(3.5, 0.0), 1);
	EXPECT_NEAR(memory.heightAt(3.5, 0.0), 0.1405, 1e-3);
	EXPECT_EQ(memory.countAt(2.0, 0.0), 1);	 // the ramp

	// The ramp has left the window: without the memory the upper level (0.14 m up) is not ground.
	const auto cols = makeColumns(rampToUpperLevel(false));
	EXPECT_NE(an.analyze(cols, 0.0, 0.0, 0.0, nullptr).map.labelAtPoint(3.5, 0.0), Label::Ground);
	const auto with = an.analyze(cols, 0.0, 0.0, 0.0, &memory);
	EXPECT_EQ(with.map.labelAtPoint(3.5, 0.0), Label::Ground);
	EXPECT_EQ(with.map.labelAtPoint(0.5, 0.0), Label::Ground);
	// Reached through the memory only: not recorded, so the memory cannot feed on itself.
	memory.record(with);
	EXPECT_EQ(memory.countAt(3.5, 0.0), 1);
	EXPECT_EQ(memory.countAt(0.5, 0.0), 2);	 // the robot's own floor, reached directly twice

	// A surface seen now at another height is not the one reached before.
	EXPECT_NE(an.analyze(makeColumns(rampToUpperLevel(false, 0.30)), 0.0, 0.0, 0.0, &memory).map.labelAtPoint(3.5, 0.0), Label::Ground);
}

TEST(SafetyAnalyzer, MemoryOfMostlyUnreachedCellsSeedsNothing)
{
	const auto an = memoryAnalyzer();
	lsm::safety::ReachMemory memory;
	const auto cut = makeColumns(rampToUpperLevel(false));
	memory.record(an.analyze(makeColumns(rampToUpperLevel(true)), 0.0, 0.0, 0.0, &memory));	// reached once
	for (int i = 0; i < 3; ++i) memory.record(an.analyze(cut, 0.0, 0.0, 0.0, nullptr));	// then not, three times
	EXPECT_EQ(memory.countAt(3.5, 0.0), -2);
	EXPECT_NE(an.analyze(cut, 0.0, 0.0, 0.0, &memory).map.labelAtPoint(3.5, 0.0), Label::Ground);
	// Off (prior_seed_fraction 0): the memory is ignored.
	lsm::safety::ReachMemory fresh;
	fresh.record(an.analyze(makeColumns(rampToUpperLevel(true)), 0.0, 0.0, 0.0, nullptr));
	SafetyAnalyzer off;
	EXPECT_NE(off.analyze(cut, 0.0, 0.0, 0.0, &fresh).map.labelAtPoint(3.5, 0.0), Label::Ground);
}

TEST(ReachMemory, GrowsWithTheWindowAndClampsItsCounts)
{
	lsm::safety::ReachMemory memory(3);
	EXPECT_TRUE(memory.empty());
	EXPECT_EQ(memory.countAt(0.0, 0.0), 0);
	lsm::safety::SafetyAnalysis a;
	a.map.geom = lsm::GridGeometry::covering(0.0, 0.0, 1.0, 1.0, 0.05);
	a.map.height_m.assign(a.map.geom.cellCount(), 0.02f);
	a.reachable.assign(a.map.geom.cellCount(), lsm::safety::SafetyAnalysis::kReached);
	a.reachable[a.map.geom.linear(0, 0)] = lsm::safety::SafetyAnalysis::kNotReached;
	a.reachable[a.map.geom.linear(1, 0)] = lsm::safety::SafetyAnalysis::kUnobserved;
	for (int i = 0; i < 5; ++i) memory.record(a);
	EXPECT_EQ(memory.countAt(0.5, 0.5), 3);	 // clamped at +3
	EXPECT_EQ(memory.countAt(0.025, 0.025), -3);
	EXPECT_EQ(memory.countAt(0.075, 0.025), 0);
	EXPECT_TRUE(std::isnan(memory.heightAt(0.075, 0.025)));
	EXPECT_FLOAT_EQ(memory.heightAt(0.5, 0.5), 0.02f);
	// A window 10 m away: the grid grows, on the same lattice, and keeps what it had.
	a.map.geom = lsm::GridGeometry::covering(-10.0, 5.0, -9.0, 6.0, 0.05);
	memory.record(a);
	EXPECT_EQ(memory.countAt(-9.5, 5.5), 1);
	EXPECT_EQ(memory.countAt(0.5, 0.5), 3);
	EXPECT_EQ(memory.countAt(0.025, 0.025), -3);
	EXPECT_LE(memory.geom().origin_x_m, -10.0);
	EXPECT_NEAR(std::remainder(memory.geom().origin_x_m, 0.05), 0.0, 1e-9);
}
TEST(SafetyAnalyzer, ParametersFromTheIniSection)
{
	mrpt::config::CConfigFileMemory cfg("[safety]\nprior_seed_fraction = 0.5\nmax_step_m = 0.04\nstart_radius_m = 2.5\nincline_excess_m = 0.04\nlevel_excess_m = 0.06\nmax_ground_speck_cells = 5\nlower_blur_m = 0.1\n");
	SafetyAnalyzer::Parameters p;
	p.loadFromConfigFile(cfg, "safety");
	EXPECT_DOUBLE_EQ(p.prior_seed_fraction, 0.5);
	EXPECT_DOUBLE_EQ(p.max_step_m, 0.04);
	EXPECT_DOUBLE_EQ(p.start_radius_m, 2.5);
	EXPECT_DOUBLE_EQ(p.incline_excess_m, 0.04);
	EXPECT_DOUBLE_EQ(p.level_excess_m, 0.06);
	EXPECT_EQ(p.max_ground_speck_cells, 5);
	EXPECT_DOUBLE_EQ(p.lower_blur_m, 0.1);
	const auto errorOf = [](const std::string& text) {
		return lsm::test::configErrorOf([&] {
			mrpt::config::CConfigFileMemory c(text);
			SafetyAnalyzer::Parameters q;
			q.loadFromConfigFile(c, "safety");
		});
	};
	const std::string range = errorOf("[safety]\nprior_seed_fraction = 1.5\n");
	EXPECT_TRUE(lsm::test::contains(range, "prior_seed_fraction")) << range;
	EXPECT_TRUE(lsm::test::contains(errorOf("[safety]\nincline_excess_m = -0.1\n"), "incline_excess_m"));
	EXPECT_TRUE(lsm::test::contains(errorOf("[safety]\nlower_blur_m = -1\n"), "lower_blur_m"));
	const std::string typo = errorOf("[safety]\nprior_seed = 0.5\n");
	EXPECT_TRUE(lsm::test::contains(typo, "safety") && lsm::test::contains(typo, "prior_seed")) << typo;
}
TEST(SafetyAnalyzer, InclineSpanExcessComparesTheCellsWithTheirPlane)
{
	// A plane: 101 cells 0.01 m apart along the gradient of a 5.71 deg (0.1 m/m) incline. Span
	// (5th-95th percentile) = h[95] - h[5] = 0.090 m; rise = 0.1 * (0.90 + 0.05) = 0.095 m.
	std::vector<float> h, along;
	for (int i = 0; i <= 100; ++i) along.push_back(0.01f * i), h.push_back(0.001f * i);
	const double slope = std::atan(0.1) * 180 / M_PI;
	auto h1 = h, a1 = along;
	EXPECT_NEAR(SafetyAnalyzer::inclineSpanExcess(h1, a1, slope, 0.05), 0.090 - 0.095, 1e-6);
	// The same positions with the heights of a blurred lip: half the cells at 0, half at -0.12 m,
	// interleaved (no trend a plane could take): span 0.12 m, excess 0.12 - 0.095 = 0.025 m.
	std::vector<float> mixed;
	for (int i = 0; i <= 100; ++i) mixed.push_back(i % 2 ? 0.0f : -0.12f);
	auto a2 = along;
	EXPECT_NEAR(SafetyAnalyzer::inclineSpanExcess(mixed, a2, slope, 0.05), 0.025, 1e-6);
	// Shallower fit (2 deg) over the same band: rise 0.0332 m, excess 0.0868 m.
	auto m3 = mixed, a3 = along;
	EXPECT_NEAR(SafetyAnalyzer::inclineSpanExcess(m3, a3, 2.0, 0.05), 0.12 - std::tan(2.0 * M_PI / 180) * 0.95, 1e-6);
	// Level (0 deg): the excess is the span.
	auto m4 = mixed, a4 = along;
	EXPECT_NEAR(SafetyAnalyzer::inclineSpanExcess(m4, a4, 0.0, 0.05), 0.12, 1e-6);
	std::vector<float> none;
	EXPECT_EQ(SafetyAnalyzer::inclineSpanExcess(none, none, 5.0, 0.05), 0.0);
}

TEST(SafetyAnalyzer, LevelSpanTestSparesTheRegionTheRobotStandsOn)
{
	// A level floor whose cells alternate between 0 and 3.5 cm (a checkerboard: one region, span
	// 3.5 cm), a step 0.2 m down beyond x = 3.
	const Scene s = [](double x, double y) {
		if (x > 3.0) return floorAt(-0.2);
		const int k = static_cast<int>(std::floor(x / 0.05)) + static_cast<int>(std::floor(y / 0.05));
		return floorAt(k % 2 ? 0.035 : 0.0);
	};
	SafetyAnalyzer an;
	an.params.level_excess_m = 0.02;  // below the floor's span: the floor fails the test
	const auto a = an.analyze(makeColumns(s), 0.0, 0.0, 0.0);
	EXPECT_EQ(a.map.labelAtPoint(1.0, 0.0), Label::Ground);
	EXPECT_EQ(a.map.labelAtPoint(3.5, 0.0), Label::BelowGround);
	EXPECT_EQ(a.map.labelAtPoint(2.975, 0.0), Label::DropOffEdge);	// the lip of a reachable floor
	bool flagged = false;
	for (const auto& r : a.regions) flagged = flagged || (r.blurred_step && r.reachable);
	EXPECT_TRUE(flagged);  // the robot's floor failed the test and was still reached
}

TEST(SafetyAnalyzer, InclineExcessTestKeepsRampsGround)
{
	SafetyAnalyzer an;
	an.params.incline_excess_m = 0.04;
	const double k = std::tan(8.0 * M_PI / 180);
	const auto a = an.analyze(makeColumns([&](double x, double) { return floorAt(x > 1.5 ? (x - 1.5) * k : 0.0); }), 0.0, 0.0, 0.0);
	EXPECT_EQ(a.map.labelAtPoint(3.5, 0.0), Label::Ground);
	const auto c = a.map.geom.cellOf(3.5, 0.0);
	EXPECT_NEAR(a.map.slope_deg[a.map.geom.linear(c->ix, c->iy)], 8.0, 1.0);
	// A 6 deg ramp under +-1 cm of noise (hash of the cell) stays ground too.
	const double k6 = std::tan(6.0 * M_PI / 180);
	const auto b = an.analyze(makeColumns([&](double x, double y) {
		const double n = 0.01 * std::sin(12.9898 * x + 78.233 * y) * std::cos(39.3468 * x * y);
		return floorAt((x > 1.5 ? (x - 1.5) * k6 : 0.0) + n);
	}), 0.0, 0.0, 0.0);
	EXPECT_EQ(b.map.labelAtPoint(3.5, 0.5), Label::Ground);
	EXPECT_EQ(b.map.labelAtPoint(4.5, -1.0), Label::Ground);
}
TEST(SafetyAnalyzer, DropOffEdgeIsFoundAcrossTheLipsDescendingBlur)
{
	// Floor at 0 up to x = 3; then a 0.2 m strip 7 cm down (stereo's blur of a lip seen from afar:
	// the lower side next to the lip measured too high; unreachable, but within the ground band,
	// so GROUND) and the lower floor 0.30 m down beyond it. The floor's cell on the lip is the
	// drop's edge: the scan outwards passes the strip, which only descends, and meets BELOW_GROUND.
	auto scene = [](double far_h) {
		return Scene([far_h](double x, double) {
			if (x <= 3.0) return floorAt(0.0);
			if (x <= 3.2) return floorAt(-0.07);
			return floorAt(far_h);
		});
	};
	const auto drop = analyze(scene(-0.30));
	EXPECT_EQ(drop.at(3.025, 0.0), Label::Ground);	// the strip: ground cut off from the robot
	EXPECT_EQ(drop.at(3.5, 0.0), Label::BelowGround);
	EXPECT_EQ(drop.at(2.975, 0.0), Label::DropOffEdge);
	EXPECT_EQ(drop.at(2.925, 0.0), Label::Ground);
	// The same strip as a gutter (the floor beyond is level with the robot's): no drop, no edge.
	const auto gutter = analyze(scene(0.0));
	EXPECT_EQ(gutter.at(2.975, 0.0), Label::Ground);
	EXPECT_EQ(gutter.at(3.5, 0.0), Label::Ground);
}

TEST(SafetyAnalyzer, SteepStripThatOnlyFallsIsTheDropsEdgeNotAnObstacle)
{
	// Floor at 0 up to x = 3; then a strip 0.4 m wide that starts 4.5 cm down and falls 3 cm per
	// 5 cm cell (31 deg: too steep, one region), and a floor beyond 0.1 m below the strip's foot.
	// (A drop's lip as stereo blurs it at range.) `sign` = -1: the strip falls to a lower floor;
	// +1: it rises to a platform, a steep obstacle.
	auto scene = [](double sign) {
		return Scene([sign](double x, double) {
			if (x <= 3.0) return floorAt(0.0);
			if (x <= 3.4) return floorAt(sign * (0.045 + 0.03 * std::floor((x - 3.0) / 0.05)));
			return floorAt(sign * 0.355);
		});
	};
	const auto fall = analyze(scene(-1));
	EXPECT_EQ(fall.at(3.025, 0.0), Label::DropOffEdge);  // 4.5 cm down
	EXPECT_EQ(fall.at(3.075, 0.0), Label::DropOffEdge);  // 7.5 cm down: still above drop_min_m
	EXPECT_EQ(fall.at(3.175, 0.0), Label::BelowGround);	 // 13.5 cm down
	EXPECT_EQ(fall.at(3.7, 0.0), Label::BelowGround);
	EXPECT_EQ(fall.at(2.0, 0.0), Label::Ground);
	for (double x : {3.025, 3.075, 3.175, 3.375}) EXPECT_NE(fall.at(x, 1.0), Label::AboveGround) << x;
	const auto rise = analyze(scene(+1));
	EXPECT_EQ(rise.at(3.025, 0.0), Label::AboveGround);	 // 4.5 cm up, on a steep rise
	EXPECT_EQ(rise.at(3.175, 0.0), Label::AboveGround);
	EXPECT_EQ(rise.at(3.7, 0.0), Label::AboveGround);
	EXPECT_EQ(rise.at(2.0, 0.0), Label::Ground);
}

TEST(SafetyAnalyzer, GroundSpeckOverALowerLandingTakesTheHazardAroundIt)
{
	// Floor at 0 up to x = 3, a landing 1 m down beyond; over the landing a stray surface at floor
	// level, 2 x 2 cells at (4.0, 0.0) and 3 x 3 cells at (4.5, 1.0) (a mismatched voxel the
	// column's surface choice takes: the landing below it has too little headroom).
	const Scene s = [](double x, double y) {
		if (x <= 3.0) return floorAt(0.0);
		const bool speck2 = x > 3.95 && x < 4.05 && y > -0.05 && y < 0.05, speck3 = x > 4.425 && x < 4.575 && y > 0.925 && y < 1.075;
		if (speck2 || speck3) return std::vector<std::pair<float, float>>{{-1.05f, -1.0f}, {-0.02f, 0.0f}};
		return floorAt(-1.0);
	};
	const auto off = analyze(s);
	EXPECT_EQ(off.at(4.0, 0.0), Label::Ground);	 // the paper's analysis: level ground, cut off
	EXPECT_EQ(off.at(3.5, 0.0), Label::BelowGround);
	SafetyAnalyzer an;
	an.params.max_ground_speck_cells = 5;
	const auto on = an.analyze(makeColumns(s), 0.0, 0.0, 0.0);
	EXPECT_EQ(on.map.labelAtPoint(4.0, 0.0), Label::BelowGround);	// 4 cells in a sea of BELOW_GROUND
	EXPECT_EQ(on.map.labelAtPoint(4.5, 1.0), Label::Ground);	// 9 cells: larger than the limit
	EXPECT_EQ(on.map.labelAtPoint(1.0, 0.0), Label::Ground);
	EXPECT_EQ(on.map.labelAtPoint(2.975, 0.0), Label::DropOffEdge);
}
}  // namespace

namespace
{
TEST(SafetyAnalyzer, LowerBlurWithinReachOfBelowGroundBecomesBelowGround)
{
	// A lateral drop's long strip: floor at 0 up to x = 3, a strip 7 cm down at 3.0 < x <= 3.2
	// along the whole window (4 x 80 cells), one unobserved column of cells at 3.2 < x <= 3.25, the
	// lower floor 0.30 m down beyond. BELOW_GROUND starts at the cell centred at x = 3.275; counted
	// from it, the gap is 1 step away and the strip's cells at 3.175 / 3.125 / 3.075 / 3.025 are
	// 2 / 3 / 4 / 5 steps away.
	const Scene s = [](double x, double) {
		if (x <= 3.0) return floorAt(0.0);
		if (x <= 3.2) return floorAt(-0.07);
		if (x <= 3.25) return std::vector<std::pair<float, float>>{};
		return floorAt(-0.30);
	};
	auto run = [&](double reach_m) {
		SafetyAnalyzer an;
		an.params.lower_blur_m = reach_m;
		return Result{an.analyze(makeColumns(s), 0.0, 0.0, 0.0)};
	};
	const auto off = run(0.0);	// the paper's analysis: level ground, cut off
	EXPECT_EQ(off.at(3.125, 0.5), Label::Ground);
	EXPECT_EQ(off.at(3.5, 0.5), Label::BelowGround);
	const auto near3 = run(0.15);  // 3 steps
	EXPECT_EQ(near3.at(3.175, 0.5), Label::BelowGround);
	EXPECT_EQ(near3.at(3.125, 0.5), Label::BelowGround);
	EXPECT_EQ(near3.at(3.075, 0.5), Label::Ground);
	EXPECT_EQ(near3.at(3.025, -1.0), Label::Ground);
	const auto near5 = run(0.25);  // 5 steps: the whole strip
	for (double x : {3.025, 3.075, 3.125, 3.175}) EXPECT_EQ(near5.at(x, 0.5), Label::BelowGround) << x;
	EXPECT_EQ(near5.at(2.975, 0.5), Label::DropOffEdge);  // the lip
	EXPECT_EQ(near5.at(2.5, 0.5), Label::Ground);
	// The same strip as a gutter (the floor beyond level with the robot's): no BELOW_GROUND, no change.
	SafetyAnalyzer an;
	an.params.lower_blur_m = 0.25;
	const Result gutter{an.analyze(makeColumns([](double x, double) {
		if (x > 3.0 && x <= 3.2) return floorAt(-0.07);
		return floorAt(0.0);
	}), 0.0, 0.0, 0.0)};
	EXPECT_EQ(gutter.at(3.125, 0.5), Label::Ground);
	EXPECT_EQ(gutter.at(3.5, 0.5), Label::Ground);
}
}  // namespace
