// lsm-build with the motion cue (md, cs+md) end to end on a short simulated rawlog at 640x480 (the
// motion cue measures sub-pixel image motion: BuildTestScene's 320x240 is too coarse for it): the
// robot drives straight at a 0.2 m step down, a frontal drop-off.
#include <gtest/gtest.h>

#include <iostream>
#include <sstream>

#include "BuildTestScene.h"

namespace lsm::pipeline::test
{
namespace
{
constexpr double kMdStepX = 3.5, kMdRouteEndX = 2.0;
std::string motionSceneText()
{
	std::ostringstream s;
	s << "name: pipemd\n"
	  << "description: flat floor, a 0.2 m step down ahead, a wall behind it (motion-cue test)\n"
	  << "seed: 5\n"
	  << "extent: [-1, -2.5, 6.5, 2.5]\n"
	  << "route:\n  waypoints: [[0, 0], [" << kMdRouteEndX << ", 0]]\n  speed_mps: 0.5\n"
	  << "objects:\n"
	  << "  - {type: ground, rect: [-3, -4, " << kMdStepX << ", 4], height: 0}\n"
	  << "  - {type: ground, rect: [" << kMdStepX << ", -4, 8, 4], height: -0.2, texture: {type: tiles, color: [150, 140, 130], contrast: 0.9, scale_m: 0.4}}\n"
	  << "  - {type: wall, from: [6, -3], to: [6, 3], thickness: 0.2, height: 1.5, texture: {type: concrete, color: [180, 120, 100], contrast: 1.0}}\n";
	return s.str();
}
}  // namespace

class LsmBuildMotion : public lsm::test::TempDirTest
{
   protected:
	static void SetUpTestSuite()
	{
		try
		{
			sim_dir_ = simulatedSceneDir(motionSceneText(), "pipemd");
		}
		catch (const std::exception& e)
		{
			sim_dir_.clear();
			FAIL() << e.what();
		}
	}
	void SetUp() override
	{
		TempDirTest::SetUp();
		ASSERT_FALSE(sim_dir_.empty()) << "the simulation failed";
	}
	static std::string gtDir() { return sim_dir_ + "/gt"; }
	RunResult build(const std::string& extra) const
	{
		return runBuild("-q -r '" + sim_dir_ + "/pipemd.rawlog' -c '" + shippedConfig() + "' -o '" + path("out") + "' " + extra, path("out_run"));
	}
	static inline std::string sim_dir_;
};

TEST_F(LsmBuildMotion, CsPlusMdFindsTheFrontalStepAndFusesItIntoTheMap)
{
	const auto r = build("-g '" + gtDir() + "' -m cs+md");
	ASSERT_EQ(r.exit_code, 0) << r.all();
	for (const char* f : {"motion_grid.png", "motion_grid.yaml", "dropoffs_md.json", "labels.png", "report.json"})
		EXPECT_TRUE(fs::exists(fs::path(path("out")) / f)) << f;
	const auto rep = readJson(path("out/report.json"));
	EXPECT_EQ(rep["method"], "cs+md");
	for (const char* s : {"motion", "md_edges", "md_features", "md_feature_match"}) EXPECT_TRUE(rep["timing"].contains(s)) << s;
	const auto& md = rep["md_dropoffs"];
	std::cout << "[ md ] " << md.dump() << "\n";
	ASSERT_EQ(md["true_dropoffs"].get<int>(), 1);
	const auto& d = md["per_dropoff"][0];
	EXPECT_TRUE(d["frontal"].get<bool>()) << "the route runs straight at the step";
	EXPECT_EQ(md["frontal"].get<int>(), 1);
	EXPECT_TRUE(d["detected"].get<bool>()) << md.dump();
	EXPECT_LE(d["localization_error_m"].get<double>(), 0.10);
	EXPECT_EQ(md["false_dropoffs"].get<int>(), 0);
	// Fusion: the motion grid's drop-off cells that are GROUND in the stereo map become DROP_OFF_EDGE,
	// so the map has DROP_OFF_EDGE cells within two cells of the lip.
	const SafetyMapData m = readSafetyMap(path("out"));
	int lip_hits = 0;
	for (double y = -0.5; y <= 0.5 + 1e-9; y += 0.1) lip_hits += labelNear(m, kMdStepX, y, 2, {Label::DropOffEdge});
	EXPECT_GE(lip_hits, 5);
	// Every drop-off of the report has a latency and a detection distance (robot to lip, >= 3 m here).
	ASSERT_EQ(rep["dropoffs"].size(), 1u);
	EXPECT_GE(rep["dropoffs"][0]["detection_distance_m"].get<double>(), kMdStepX - kMdRouteEndX - 0.2);
	EXPECT_GE(rep["dropoffs"][0]["latency_frames"].get<int>(), 0);
}

TEST_F(LsmBuildMotion, MdAloneLabelsOnlyDropOffEdges)
{
	const auto r = build("-m md");
	ASSERT_EQ(r.exit_code, 0) << r.all();
	const SafetyMapData m = readSafetyMap(path("out"));
	const auto all = countRegion(m, -10, -10, 10, 10);
	std::cout << "[ md ] " << all.text() << "\n";
	EXPECT_GT(all.n[code(Label::DropOffEdge)], 0);
	EXPECT_EQ(all.n[code(Label::Ground)] + all.n[code(Label::AboveGround)] + all.n[code(Label::BelowGround)], 0);
	const auto rep = readJson(path("out/report.json"));
	EXPECT_FALSE(rep.contains("voxel_map"));
	EXPECT_FALSE(rep["timing"].contains("disparity")) << "md alone runs no stereo matcher";
}
}  // namespace lsm::pipeline::test
