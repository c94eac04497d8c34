// The 2008 paper's §VI projection rules: hand-made columns with hand-worked labels, from band
// counts, from heights, from the two SS evidence grids and from a CS log-odds voxel map.
#include <gtest/gtest.h>
#include <mrpt/config/CConfigFileMemory.h>

#include <cmath>

#include "lsm/maps/CEvidenceVoxelMap.h"
#include "lsm/maps/CLogOddsVoxelMap.h"
#include "lsm/safety/ProjectionRules.h"

namespace lsm::safety
{
namespace
{
Label rule(int above, int ground, int below, const ProjectionRules& r = ProjectionRules())
{
	return r.classify(ColumnBands{above, ground, below});
}
}  // namespace

TEST(ProjectionRules, LabelsFromBandCounts)
{
	EXPECT_EQ(rule(0, 0, 0), Label::Unknown);  // no occupied cell
	EXPECT_EQ(rule(3, 0, 0), Label::AboveGround);  // all above 0.1 m
	EXPECT_EQ(rule(0, 3, 0), Label::Ground);
	EXPECT_EQ(rule(1, 2, 0), Label::Ground);  // 2 of 3 in the ground band: most
	EXPECT_EQ(rule(0, 3, 1), Label::Ground);
	EXPECT_EQ(rule(0, 1, 3), Label::BelowGround);  // 3 of 4 below
	EXPECT_EQ(rule(1, 0, 3), Label::BelowGround);
	// No band has the majority: unsafe. Something above -> ABOVE_GROUND (the foot of a wall: 2 ground
	// cells under 27 wall cells), else BELOW_GROUND.
	EXPECT_EQ(rule(27, 2, 0), Label::AboveGround);
	EXPECT_EQ(rule(2, 2, 0), Label::AboveGround);
	EXPECT_EQ(rule(1, 1, 1), Label::AboveGround);
	EXPECT_EQ(rule(0, 2, 2), Label::BelowGround);
}

TEST(ProjectionRules, OptionalRulesChangeOnlyTheirCases)
{
	ProjectionRules r;
	r.params.min_above_cells = 1;  // a table top over visible floor blocks the column
	EXPECT_EQ(rule(1, 4, 0, r), Label::AboveGround);
	EXPECT_EQ(rule(1, 4, 0), Label::Ground);
	EXPECT_EQ(rule(0, 4, 0, r), Label::Ground);
	r.params.min_above_cells = 0;
	r.params.majority_fraction = 0.6;  // 3 of 5 is not more than 60 %
	EXPECT_EQ(rule(0, 3, 2, r), Label::BelowGround);
	EXPECT_EQ(rule(0, 3, 2), Label::Ground);
}

TEST(ProjectionRules, HeightBandsAndIgnoredOverhead)
{
	const ProjectionRules r;
	// 0.05, 0.1 and -0.1 are ground (limits inclusive); 0.1001 and 1.5 above; -0.15 below; 1.6 is
	// above robot height + margin and not counted.
	const ColumnBands b = r.bands({0.05, 0.1, 0.1001, -0.1, -0.15, 1.6, 1.5});
	EXPECT_EQ(b.above, 2);
	EXPECT_EQ(b.ground, 3);
	EXPECT_EQ(b.below, 1);
	// Heights are relative to the robot's ground.
	const ColumnBands raised = r.bands({0.55, 0.35, 2.05}, 0.5);
	EXPECT_EQ(raised.ground, 1);
	EXPECT_EQ(raised.below, 1);
	EXPECT_EQ(raised.above, 0);
}

TEST(ProjectionRules, SafetyMapFromTheEvidenceGrids)
{
	// 1 m x 1 m x 3 m from z = -0.5, 10 cm cells: centres at x, y = -0.45 .. 0.45, z = -0.45 .. 2.45.
	CEvidenceVoxelMap grids(1.0, 1.0, 3.0, -0.5, 0.1);
	grids.insertionOptions.occupied_threshold = 2.0;  // three frames
	const auto& g = grids.geometry();
	const auto at = [&](int ix, int iy, double z) { return mrpt::math::TPoint3Df(float(g.centreX(ix)), float(g.centreY(iy)), float(z)); };
	std::vector<mrpt::math::TPoint3Df> pts;
	std::vector<uint8_t> kinds;
	const auto add = [&](int ix, int iy, double z, uint8_t kind) { pts.push_back(at(ix, iy, z)), kinds.push_back(kind); };
	add(2, 2, 0.05, kPointHorizontal);	// A: floor -> GROUND
	for (int k = 0; k < 10; ++k) add(5, 5, 0.05 + 0.1 * k, kPointVertical);	 // B: wall 0.05..0.95: 1 ground + 9 above -> ABOVE
	add(7, 2, -0.35, kPointHorizontal);	 // C: lower floor -> BELOW
	add(1, 8, 0.05, kPointHorizontal);	// D: floor under an overhang at 1.75 (ignored) -> GROUND
	add(1, 8, 1.75, kPointVertical);
	add(8, 8, 1.75, kPointVertical);  // E: only the ignored overhang -> UNKNOWN
	add(3, 7, 0.05, kPointGeneral);	// G: one ground cell in both grids counts once, + 1 above -> tie -> ABOVE
	add(3, 7, 0.25, kPointVertical);
	for (int f = 0; f < 3; ++f) grids.insertFrame(pts, kinds);
	grids.insertFrame({at(6, 1, 0.05)}, {kPointHorizontal});  // F: one frame only, not occupied -> UNKNOWN
	grids.insertFrame({at(6, 1, 0.05)}, {kPointHorizontal});

	const ProjectionRules r;
	const SafetyMapData m = r.project(grids);
	ASSERT_EQ(m.geom.width, 10);
	ASSERT_EQ(m.geom.height, 10);
	EXPECT_DOUBLE_EQ(m.geom.origin_x_m, -0.5);
	EXPECT_DOUBLE_EQ(m.geom.resolution_m, 0.1);
	EXPECT_EQ(m.method, "ss");
	EXPECT_EQ(m.frames, 5);
	for (int iy = 0; iy < 10; ++iy)
		for (int ix = 0; ix < 10; ++ix)
		{
			Label want = Label::Unknown;
			if (ix == 2 && iy == 2) want = Label::Ground;
			if (ix == 5 && iy == 5) want = Label::AboveGround;
			if (ix == 7 && iy == 2) want = Label::BelowGround;
			if (ix == 1 && iy == 8) want = Label::Ground;
			if (ix == 3 && iy == 7) want = Label::AboveGround;
			EXPECT_EQ(m.labelAt(ix, iy), want) << "column " << ix << ", " << iy;
		}
	EXPECT_NEAR(m.height_m[m.geom.linear(5, 5)], 0.95, 1e-6);  // float layer
	EXPECT_NEAR(m.height_m[m.geom.linear(1, 8)], 0.05, 1e-6);	 // the ignored overhang is not the top
	EXPECT_TRUE(std::isnan(m.height_m[m.geom.linear(8, 8)]));
	// The robot's ground 0.3 m higher: the floor at 0.05 is now 0.25 m below it.
	EXPECT_EQ(r.project(grids, 0.3).labelAt(2, 2), Label::BelowGround);
}

TEST(ProjectionRules, SafetyMapFromTheLogOddsVoxelMap)
{
	CLogOddsVoxelMap voxels(2.0, 2.0, 2.0, -0.5, 0.1);	// x, y -1 .. 1
	std::vector<mrpt::math::TPoint3Df> pts = {{0.22f, 0.22f, 0.03f}, {-0.58f, 0.42f, -0.37f}};	// floor, lower floor
	for (int k = 0; k < 8; ++k) pts.push_back({0.92f, -0.58f, 0.03f + 0.1f * k});	// wall 0..0.8 m
	for (int step = 0; step < 3; ++step) voxels.insertPointCloud(pts, mrpt::math::TPoint3D(0, 0, 1.2));
	const auto& g = voxels.geometry();
	ASSERT_TRUE(voxels.isOccupied(g.toIx(0.22), g.toIy(0.22), g.toIz(0.03)));
	const SafetyMapData m = ProjectionRules().project(voxels);
	EXPECT_EQ(m.method, "cs");
	for (int iy = 0; iy < g.ny; ++iy)
		for (int ix = 0; ix < g.nx; ++ix)
		{
			Label want = Label::Unknown;
			if (ix == g.toIx(0.22) && iy == g.toIy(0.22)) want = Label::Ground;
			if (ix == g.toIx(-0.58) && iy == g.toIy(0.42)) want = Label::BelowGround;
			if (ix == g.toIx(0.92) && iy == g.toIy(-0.58)) want = Label::AboveGround;	 // 1 ground + 7 above
			EXPECT_EQ(m.labelAt(ix, iy), want) << "column " << ix << ", " << iy;
		}
}

TEST(ProjectionRules, DropEdgeRuleMarksGroundBesideBelowGround)
{
	// One row of 10 cm columns: GROUND x = 0..4, UNKNOWN 5..6 (the strip a lip hides), BELOW 7..9;
	// a second row: GROUND 0..4 beside ABOVE_GROUND 5..9 (a wall, not a drop).
	SafetyMapData m;
	m.geom.width = 10, m.geom.height = 2, m.geom.resolution_m = 0.1;
	m.labels.assign(20, lsm::code(Label::Ground));
	for (int ix = 5; ix < 10; ++ix)
	{
		m.labels[m.geom.linear(ix, 0)] = lsm::code(ix < 7 ? Label::Unknown : Label::BelowGround);
		m.labels[m.geom.linear(ix, 1)] = lsm::code(Label::AboveGround);
	}
	const auto labelsWith = [&](double search_m) {
		ProjectionRules r;
		r.params.drop_edge_search_m = search_m;
		SafetyMapData out = m;
		r.markDropEdges(out);
		return out;
	};
	const SafetyMapData off = labelsWith(0.0), near = labelsWith(0.1), wide = labelsWith(0.3);
	EXPECT_EQ(off.labels, m.labels);  // the paper's rules: no DROP_OFF_EDGE
	EXPECT_EQ(near.labels, m.labels);  // 1 cell: the lower side lies beyond the 2 unknown columns
	for (int iy = 0; iy < 2; ++iy)
		for (int ix = 0; ix < 10; ++ix)
		{
			const Label want = iy == 0 && ix == 4 ? Label::DropOffEdge : m.labelAt(ix, iy);
			EXPECT_EQ(wide.labelAt(ix, iy), want) << "column " << ix << ", " << iy;
		}
	// Beside the BELOW cells of the first row, the second row's GROUND (x = 4) sees ABOVE first: no edge.
	EXPECT_EQ(wide.labelAt(4, 1), Label::Ground);
}

TEST(ProjectionRules, ParametersFromTheIniSection)
{
	mrpt::config::CConfigFileMemory cfg(
		"[safety_ss]\nabove_ground_min_m = 0.15\nbelow_ground_max_m = -0.2\nignore_above_m = 1.2\nmajority_fraction = 0.6\nmin_above_cells = 2\ndrop_edge_search_m = 0.4\n");
	ProjectionRules::Parameters p;
	p.loadFromConfigFile(cfg, "safety_ss");
	EXPECT_DOUBLE_EQ(p.above_ground_min_m, 0.15);
	EXPECT_DOUBLE_EQ(p.below_ground_max_m, -0.2);
	EXPECT_DOUBLE_EQ(p.ignore_above_m, 1.2);
	EXPECT_DOUBLE_EQ(p.majority_fraction, 0.6);
	EXPECT_EQ(p.min_above_cells, 2);
	EXPECT_DOUBLE_EQ(p.drop_edge_search_m, 0.4);
	const auto errorOf = [](const std::string& text) {
		try
		{
			mrpt::config::CConfigFileMemory c(text);
			ProjectionRules::Parameters q;
			q.loadFromConfigFile(c, "safety_ss");
		}
		catch (const std::exception& e)
		{
			return std::string(e.what());
		}
		return std::string();
	};
	const std::string typo = errorOf("[safety_ss]\nabove_ground_m = 0.1\n");
	EXPECT_NE(typo.find("safety_ss"), std::string::npos) << typo;
	EXPECT_NE(typo.find("above_ground_m"), std::string::npos) << typo;
	EXPECT_NE(errorOf("[safety_ss]\nbelow_ground_max_m = 0.2\n").find("below_ground_max_m"), std::string::npos);
	EXPECT_NE(errorOf("[safety_ss]\nmajority_fraction = 0.4\n").find("majority_fraction"), std::string::npos);
	EXPECT_NE(errorOf("[safety_ss]\nignore_above_m = 0.05\n").find("ignore_above_m"), std::string::npos);
}

}  // namespace lsm::safety
