#pragma once
/** @file BuildTestScene.h
 * The small scene the lsm-build end-to-end tests simulate, its geometry as constants (the tests
 * compute the cells they check from these), and a fixture that provides its simulation (made
 * once per build of lsm-sim and cached in the build tree) and a temporary folder per test.
 *
 * Seen from above (map frame, x east, y north; the robot drives from (0, 0) to (kRouteEndX, 0)):
 *
 *     y
 *     ^   floor z = 0            |  lower floor z = -kStepDepth   | wall
 *     |          [box]           |                                |
 *     +--robot-->                |                                |
 *     |                          |                                |
 *     0          kBox            kStepX                           kWallX  -> x
 */
#include <unistd.h>

#include <sstream>

#include "PipelineTestUtils.h"
#include "TempDirTest.h"

namespace lsm::pipeline::test
{
constexpr double kRouteEndX = 1.5;	//!< the route: (0, 0) -> (kRouteEndX, 0) at 0.5 m/s
constexpr double kBoxX0 = 2.2, kBoxX1 = 2.8, kBoxY0 = 0.3, kBoxY1 = 0.9, kBoxHeight = 0.5;
constexpr double kStepX = 4.5;	//!< the floor steps down here...
constexpr double kStepDepth = 0.2;	//!< ...by this much
constexpr double kWallX = 7.0, kWallThickness = 0.2;
constexpr int kImageWidth = 320, kImageHeight = 240;

inline std::string buildTestSceneText()
{
	std::ostringstream s;
	s << "name: pipe\n"
	  << "description: flat floor, a box ahead, a step down at the far end, a wall behind it\n"
	  << "seed: 7\n"
	  << "extent: [-1, -2.5, 7.5, 2.5]\n"
	  << "sensors: {stereo: {width: " << kImageWidth << ", height: " << kImageHeight << "}}\n"
	  << "route:\n  waypoints: [[0, 0], [" << kRouteEndX << ", 0]]\n  speed_mps: 0.5\n"
	  << "objects:\n"
	  << "  - {type: ground, rect: [-3, -4, " << kStepX << ", 4], height: 0}\n"
	  << "  - {type: ground, rect: [" << kStepX << ", -4, 8, 4], height: " << -kStepDepth
	  << ", texture: {type: tiles, color: [150, 140, 130], contrast: 0.9, scale_m: 0.4}}\n"
	  << "  - {type: box, center: [" << 0.5 * (kBoxX0 + kBoxX1) << ", " << 0.5 * (kBoxY0 + kBoxY1) << "], size: [" << kBoxX1 - kBoxX0 << ", "
	  << kBoxY1 - kBoxY0 << ", " << kBoxHeight << "], texture: wood}\n"
	  << "  - {type: wall, from: [" << kWallX << ", -3], to: [" << kWallX << ", 3], thickness: " << kWallThickness
	  << ", height: 1.5, texture: {type: concrete, color: [180, 120, 100], contrast: 1.0}}\n";
	return s.str();
}

/** The simulated rawlog, made once and shared: ctest runs every test in its own process, so the
 * simulation is cached in the build tree (LSM_PIPELINE_SIM_CACHE/<key>), keyed by the scene
 * text, config/sim.ini and the size and time of lsm-sim and its libraries. A new entry is built
 * under a temporary name and renamed, so concurrent test processes never see half of one. */
inline std::string simulatedSceneDir(const std::string& scene_text = buildTestSceneText(), const std::string& stem = "pipe")
{
	std::string key_text = scene_text + readTextFile(std::string(LSM_SOURCE_DIR) + "/config/sim.ini");
	std::stringstream files(LSM_SIM_STAMP_FILES);
	for (std::string f; std::getline(files, f, '|');)
		key_text += f + std::to_string(fs::file_size(f)) + std::to_string(fs::last_write_time(f).time_since_epoch().count());
	const fs::path cache(LSM_PIPELINE_SIM_CACHE);
	const fs::path dir = cache / (stem + "_" + std::to_string(std::hash<std::string>()(key_text)));
	if (fs::exists(dir / "done")) return dir.string();
	std::error_code ec;
	for (const auto& e : fs::directory_iterator(cache, ec))	 // entries of older builds (not ours, not in the making)
	{
		const std::string name = e.path().filename().string();
		if (name.rfind(stem + "_", 0) == 0 && name != dir.filename().string() && name.find(".tmp") == std::string::npos) fs::remove_all(e.path(), ec);
	}
	const fs::path tmp = cache / (dir.filename().string() + ".tmp" + std::to_string(::getpid()));
	fs::remove_all(tmp);
	fs::create_directories(tmp);
	std::ofstream((tmp / (stem + ".yaml")).string()) << scene_text;
	const auto r = runCommand(std::string("'") + LSM_SIM_BIN + "' -q -s '" + (tmp / (stem + ".yaml")).string() + "' -o '" + tmp.string() + "'",
							  (tmp / "sim").string());
	if (r.exit_code != 0) throw std::runtime_error("lsm-sim failed:\n" + r.all());
	std::ofstream((tmp / "done").string()) << "ok\n";
	fs::rename(tmp, dir, ec);  // fails if another process got there first: use theirs
	if (ec) fs::remove_all(tmp);
	if (!fs::exists(dir / "done")) throw std::runtime_error("cannot create '" + dir.string() + "': " + ec.message());
	return dir.string();
}

/** A fixture with the simulated scene (looked up or made once per test suite, SetUpTestSuite)
 * and a temporary folder per test (TempDirTest) for the outputs. */
class SimulatedBuildTest : public lsm::test::TempDirTest
{
   protected:
	static void SetUpTestSuite()
	{
		try
		{
			sim_dir_ = simulatedSceneDir();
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

	static std::string rawlog() { return sim_dir_ + "/pipe.rawlog"; }
	static std::string gtDir() { return sim_dir_ + "/gt"; }
	/** lsm-build on `rawlog` into this test's `out` folder with the shipped config plus `extra`. */
	RunResult build(const std::string& extra, const std::string& raw = rawlog(), const std::string& out = "out") const
	{
		return runBuild("-q -r '" + raw + "' -c '" + shippedConfig() + "' -o '" + path(out) + "' " + extra, path(out + "_run"));
	}

	static inline std::string sim_dir_;
};

}  // namespace lsm::pipeline::test
