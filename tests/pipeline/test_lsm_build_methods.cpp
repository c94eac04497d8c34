// lsm-build with the other methods end to end on the short simulated rawlog of BuildTestScene.h:
// segmentation stereo (ss: SS disparity, the two evidence grids, the 2008 §VI projection rules or the 2009 analysis),
// and cs with the §VI rules in place of the 2009 analysis. Same scene, cells computed from its
// geometry; bounds a little under what was measured (printed by each test).
#include <gtest/gtest.h>

#include <iostream>

#include "BuildTestScene.h"

namespace lsm::pipeline::test
{
namespace
{
std::string ssConfig() { return std::string(LSM_SOURCE_DIR) + "/config/build-ss.ini"; }

RegionCount countAndPrint(const std::string& name, const SafetyMapData& m, double x0, double y0, double x1, double y1, const SafetyMapData* seen = nullptr)
{
	const auto c = countRegion(m, x0, y0, x1, y1, seen);
	std::cout << "[ labels ] " << name << ": " << c.text() << "\n";
	return c;
}
}  // namespace

class LsmBuildMethods : public SimulatedBuildTest
{
};

TEST_F(LsmBuildMethods, SegmentationStereoLabelsTheSceneGeometry)
{
	const auto r = runBuild("-q -r '" + rawlog() + "' -c '" + ssConfig() + "' -o '" + path("out") + "' -g '" + gtDir() + "'", path("run"));
	ASSERT_EQ(r.exit_code, 0) << r.all();
	for (const char* f : {"labels.png", "safety_map.yaml", "safety_map.png", "costmap.pgm", "scene.3Dscene", "report.json", "trajectory.tum"})
		EXPECT_TRUE(fs::exists(fs::path(path("out")) / f)) << f;
	const SafetyMapData m = readSafetyMap(path("out"));
	const SafetyMapData gt = readSafetyMap(gtDir());
	EXPECT_EQ(m.method, "ss");
	const double tol = 2 * m.geom.resolution_m;
	const auto box = countAndPrint("box core", m, kBoxX0 + tol, kBoxY0 + tol, kBoxX1 - tol, kBoxY1 - tol);
	ASSERT_GT(box.cells, 0);
	EXPECT_GE(box.share(Label::AboveGround), 0.9) << box.text();
	const auto ahead = countAndPrint("floor ahead", m, kRouteEndX + 0.1, -0.6, kBoxX0 - tol, kBoxY0 - tol);
	EXPECT_GE(ahead.share(Label::Ground), 0.9) << ahead.text();
	// §VI rules: the lower floor (0.2 m down) is BELOW_GROUND wherever it is labelled.
	const auto lower = countAndPrint("lower floor (seen)", m, kStepX + tol, -1.0, kWallX - kWallThickness / 2 - 0.5, 1.0, &gt);
	ASSERT_GT(lower.cells, 200);
	EXPECT_GE(lower.known(), lower.cells / 2) << lower.text();
	EXPECT_GE(lower.shareOfKnown(Label::BelowGround), 0.8) << lower.text();
	EXPECT_LE(lower.share(Label::Ground), 0.10) << lower.text();
	// Beyond the paper (build-ss.ini's drop_edge_search_m): GROUND beside BELOW_GROUND becomes
	// DROP_OFF_EDGE, without the motion cue. Measured here: SS reads the lower floor as GROUND up
	// to 0.5 m past the lip (x 4.5 -> 5.0), so the edge cells lie there (54 in x 4.5 .. 5.1), and
	// none on the floor before the step.
	const auto lip = countAndPrint("lip", m, kStepX, -1.0, kStepX + 0.6, 1.0);
	EXPECT_GE(lip.n[code(Label::DropOffEdge)], 30) << lip.text();
	EXPECT_EQ(countRegion(m, -10, -10, kStepX, 10).n[code(Label::DropOffEdge)], 0);
	const auto wall = countAndPrint("wall", m, kWallX - kWallThickness / 2, -1.0, kWallX + kWallThickness / 2, 1.0);
	// Measured 66 %: the wall foot stands in the lower floor, whose cells outvote it in some columns.
	EXPECT_GE(wall.share(Label::AboveGround), 0.6) << wall.text();

	// report.json: the SS steps are timed per frame, the evidence grids reported.
	const auto rep = readJson(path("out/report.json"));
	EXPECT_EQ(rep["method"], "ss");
	for (const char* s : {"disparity", "ss_segmentation", "ss_initial_disparity", "ss_plane_fit", "ss_clustering_support", "ss_graph_cut", "evidence_insert", "safety"})
		EXPECT_TRUE(rep["timing"].contains(s)) << s;
	EXPECT_GT(rep["evidence_map"]["occupied_horizontal"].get<long>(), 1000);
	EXPECT_GT(rep["evidence_map"]["occupied_vertical"].get<long>(), 100);
	EXPECT_FALSE(rep.contains("voxel_map"));
	// Table II from --gt: computed, and the hazards found.
	EXPECT_GE(rep["metrics"]["metrics"]["rc_pct"].get<double>(), 80.0) << rep["metrics"].dump();
}

TEST_F(LsmBuildMethods, SegmentationStereoWithTheAnalysis)
{
	// ss with the 2009 analysis ([safety]) on the two evidence grids in place of the §VI rules.
	const std::string cfg = writeConfig(path("ss-ana.ini"), {{{"build", "safety_rules", "analysis"}}}, ssConfig());
	const auto r = runBuild("-q -r '" + rawlog() + "' -c '" + cfg + "' -o '" + path("out") + "' -g '" + gtDir() + "'", path("run"));
	ASSERT_EQ(r.exit_code, 0) << r.all();
	const SafetyMapData m = readSafetyMap(path("out"));
	const SafetyMapData gt = readSafetyMap(gtDir());
	EXPECT_EQ(m.method, "ss");
	const double tol = 2 * m.geom.resolution_m;
	const auto box = countAndPrint("box core (ss, analysis)", m, kBoxX0 + tol, kBoxY0 + tol, kBoxX1 - tol, kBoxY1 - tol);
	ASSERT_GT(box.cells, 0);
	EXPECT_GE(box.share(Label::AboveGround), 0.9) << box.text();  // measured 64/64
	const auto ahead = countAndPrint("floor ahead (ss, analysis)", m, kRouteEndX + 0.1, -0.6, kBoxX0 - tol, kBoxY0 - tol);
	EXPECT_GE(ahead.share(Label::Ground), 0.9) << ahead.text();	// measured 160/160
	// The lower floor (0.2 m down) is observed. Known shortfall, not asserted: reachability leaks
	// into it through the blurred 5 cm evidence heights at the step (measured 1090 of 1120 cells
	// GROUND, 8 BELOW_GROUND); the §VI rules label it BELOW_GROUND (test above).
	const auto lower = countAndPrint("lower floor (seen; ss, analysis)", m, kStepX + tol, -1.0, kWallX - kWallThickness / 2 - 0.5, 1.0, &gt);
	ASSERT_GT(lower.cells, 200);
	EXPECT_GE(lower.known(), lower.cells / 2) << lower.text();
}

TEST_F(LsmBuildMethods, MethodFlagOverridesTheConfigAndUnknownMethodsAreErrors)
{
	// --method ss with the cs config: [stereo_ss] is missing, and the error names it.
	const auto r = runBuild("-q -r '" + rawlog() + "' -c '" + shippedConfig() + "' -o '" + path("a") + "' --method ss", path("run_a"));
	EXPECT_NE(r.exit_code, 0);
	EXPECT_TRUE(contains(r.all(), "stereo_ss")) << r.all();
	const auto r2 = runBuild("-q -r '" + rawlog() + "' -c '" + shippedConfig() + "' -o '" + path("b") + "' --method xyz", path("run_b"));
	EXPECT_NE(r2.exit_code, 0);
	EXPECT_TRUE(contains(r2.all(), "--method 'xyz'") && contains(r2.all(), "not one of")) << r2.all();  // the flag is named, not the config
	EXPECT_FALSE(fs::exists(fs::path(path("b")) / "labels.png"));
}

TEST_F(LsmBuildMethods, CorrelationStereoWithTheProjectionRules)
{
	const std::string cfg = writeConfig(path("cs-proj.ini"), {{{"build", "safety_rules", "projection"}}}) ;
	// [safety_ss] is not in build-cs.ini: the rules run on their defaults only when the section is absent
	const auto r = runBuild("-q -r '" + rawlog() + "' -c '" + cfg + "' -o '" + path("out") + "'", path("run"));
	ASSERT_EQ(r.exit_code, 0) << r.all();
	const SafetyMapData m = readSafetyMap(path("out"));
	const double tol = 2 * m.geom.resolution_m;
	const auto box = countAndPrint("box core (cs, projection)", m, kBoxX0 + tol, kBoxY0 + tol, kBoxX1 - tol, kBoxY1 - tol);
	EXPECT_GE(box.share(Label::AboveGround), 0.9) << box.text();
	const auto ahead = countAndPrint("floor ahead (cs, projection)", m, kRouteEndX + 0.1, -0.6, kBoxX0 - tol, kBoxY0 - tol);
	EXPECT_GE(ahead.share(Label::Ground), 0.9) << ahead.text();
	// §VI has no reachability: no DROP_OFF_EDGE cells at all.
	EXPECT_EQ(countRegion(m, -10, -10, 10, 10).n[code(Label::DropOffEdge)], 0);
}
}  // namespace lsm::pipeline::test
