// PoseEstimator on lsm-sim rawlogs generated at test time: a normal scene (ATE < 5 cm) and a
// corridor of parallel walls only (the laser-degenerate case of issue 3 §1).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "PoseTestUtils.h"
#include "lsm/pose/PoseReport.h"
#include "lsm/pose/TrajectoryError.h"

namespace
{
namespace fs = std::filesystem;
using lsm::pose::PoseEstimator;
using lsm::pose::PoseMode;

// 24 m of corridor 2.6 m wide, walls only (config/scenes/stairs.yaml without stairs, door frames
// and bin): nothing along the corridor for the laser to lock onto.
const char* kCorridor = R"(name: corridor
description: long corridor of parallel walls only (laser-degenerate)
seed: 5
extent: [-3, -2, 28, 2]
route:
  waypoints: [[0, 0], [24, 0]]
  speed_mps: 0.8
objects:
  - {type: ground, rect: [-3, -1.3, 28, 1.3], height: 0}
  - {type: wall, from: [-3, 1.3], to: [28, 1.3], thickness: 0.2, height: 2.8}
  - {type: wall, from: [-3, -1.3], to: [28, -1.3], thickness: 0.2, height: 2.8}
)";

struct PoseRun
{
	lsm::TimedPoses trajectory;
	lsm::pose::AteResult ate;  //!< first-pose aligned, planar
	PoseEstimator::Statistics stats;
	std::vector<std::string> warnings;
	PoseMode mode = PoseMode::ICP;
};

class PoseOnSimulation : public ::testing::Test
{
   protected:
	static void TearDownTestSuite()
	{
		if (!dir_.empty()) fs::remove_all(dir_);
		dir_.clear();
		rawlogs_.clear();
	}

	/** The rawlog of scene `name` ("office", "stairs": shipped; "corridor": kCorridor), simulated on
	 * first use (ctest runs every test in its own process, so each simulates only what it needs). */
	static const std::string& rawlog(const std::string& name)
	{
		if (dir_.empty())
		{
			dir_ = (fs::temp_directory_path() / ("lsm_test_pose_sim_" + std::to_string(::getpid()))).string();
			fs::create_directories(dir_);
			lsm::test::writeFastSimIni(dir_ + "/sim_fast.ini");
			std::ofstream(dir_ + "/corridor.yaml") << kCorridor;
		}
		auto it = rawlogs_.find(name);
		if (it != rawlogs_.end()) return it->second;
		const std::string scene = name == "corridor" ? dir_ + "/corridor.yaml" : std::string(LSM_SOURCE_DIR) + "/config/scenes/" + name + ".yaml";
		return rawlogs_[name] = lsm::test::simulate(scene, dir_ + "/sim_fast.ini", dir_ + "/" + name, name);
	}

	static lsm::TimedPoses truth(const std::string& rawlog) { return lsm::readTum(fs::path(rawlog).parent_path().string() + "/gt/trajectory.tum"); }

	static PoseRun run(const std::string& rawlog, mrpt::config::CConfigFileMemory cfg)
	{
		PoseEstimator est(lsm::test::loadParams(cfg));
		est.setMinLoggingLevel(mrpt::system::LVL_ERROR);
		lsm::test::replayRawlog(est, rawlog);
		const auto gt = truth(rawlog);
		return {est.trajectory(), lsm::pose::ate(lsm::pose::alignToFirstPose(est.trajectory(), gt), gt), est.statistics(), est.warnings(),
				est.effectiveMode()};
	}
	static PoseRun runMode(const std::string& rawlog, const std::string& mode)
	{
		auto cfg = lsm::test::shippedPoseIni();
		cfg.write("pose", "mode", mode);
		return run(rawlog, cfg);
	}

	static inline std::string dir_;
	static inline std::map<std::string, std::string> rawlogs_;
};

TEST_F(PoseOnSimulation, OfficeAteIsBelowFiveCentimetres)
{
	const PoseRun ours = runMode(rawlog("office"), "icp");
	const PoseRun odo = runMode(rawlog("office"), "odometry");
	// Measured: 0.4 cm RMS, 1.2 cm max (odometry 25 cm) over the 388 frames of the 12 m route.
	EXPECT_GT(ours.ate.n, 300u);
	EXPECT_LT(ours.ate.rmse_m, 0.05);
	EXPECT_LT(ours.ate.max_m, 0.10);
	EXPECT_GT(odo.ate.rmse_m, 0.10);
	EXPECT_EQ(ours.stats.scans_rejected, 0u);
}

TEST_F(PoseOnSimulation, ReportCarriesTheAte)
{
	PoseEstimator est(lsm::test::loadParams(lsm::test::shippedPoseIni()));
	lsm::test::replayRawlog(est, rawlog("office"));
	const auto gt = truth(rawlog("office"));
	const auto j = lsm::pose::poseReport(est, &gt);
	const auto first = lsm::pose::ate(lsm::pose::alignToFirstPose(est.trajectory(), gt), gt);
	EXPECT_DOUBLE_EQ(j["ate"]["first_pose_aligned"]["rmse_m"].get<double>(), first.rmse_m);
	EXPECT_LE(j["ate"]["rigid_aligned"]["rmse_m"].get<double>(), first.rmse_m + 1e-12);
	EXPECT_EQ(j["mode"], "icp");
	EXPECT_EQ(j["scans"].get<size_t>(), est.statistics().scans);
	EXPECT_GT(j["scan_ms"]["median"].get<double>(), 0.0);
}

TEST_F(PoseOnSimulation, CorridorIsDetectedAndFusedWithOdometry)
{
	const std::string stockIni = "/usr/share/mrpt/config_files/icp-slam/icp-slam_demo_classic.ini";
	if (!fs::exists(stockIni)) GTEST_SKIP() << "mrpt-common's icp-slam config is not installed";
	const PoseRun ours = runMode(rawlog("corridor"), "icp");
	const PoseRun odo = runMode(rawlog("corridor"), "odometry");
	auto plainCfg = lsm::test::shippedPoseIni();
	plainCfg.write("pose", "fuse_degenerate", "false");
	const PoseRun plain = run(rawlog("corridor"), plainCfg);
	auto stockCfg = lsm::test::shippedPoseIni();
	stockCfg.write("pose", "mode", "icp_stock");
	lsm::test::importIcpSlamIni(stockIni, stockCfg);
	const PoseRun stock = run(rawlog("corridor"), stockCfg);

	// Every scan sees two parallel walls only.
	EXPECT_GE(ours.stats.scans_corridor, ours.stats.scans * 9 / 10);
	// Measured (first-pose aligned RMS): ours 0.14 m (odometry's 1 % scale error along the walls,
	// heading and lateral position from the walls), odometry 0.75 m, our loop without the fusion
	// 13.7 m and MRPT's stock builder 12.6 m (point-to-point ICP slides back along the walls).
	EXPECT_LT(ours.ate.rmse_m, 0.25);
	EXPECT_LT(ours.ate.rmse_m, 0.5 * odo.ate.rmse_m);
	EXPECT_GT(stock.ate.rmse_m, 3.0 * odo.ate.rmse_m);
	EXPECT_GT(stock.ate.rmse_m, 2.0);
	EXPECT_GT(plain.ate.rmse_m, 2.0);
}

TEST_F(PoseOnSimulation, StairsCorridorUsesItsDoorFramesAndBin)
{
	// The shipped stairs scene: the same parallel walls, plus door frames and a bin whose faces
	// see along the corridor. Measured: ours 2.3 cm RMS (5.5 cm max), odometry 17.7 cm, MRPT's
	// stock builder 4.7 m.
	const PoseRun ours = runMode(rawlog("stairs"), "icp");
	const PoseRun odo = runMode(rawlog("stairs"), "odometry");
	EXPECT_GE(ours.stats.scans_corridor, ours.stats.scans * 9 / 10);
	EXPECT_LT(ours.ate.rmse_m, 0.05);
	EXPECT_LT(ours.ate.max_m, 0.10);
	EXPECT_LT(ours.ate.rmse_m, 0.3 * odo.ate.rmse_m);
}

TEST_F(PoseOnSimulation, WithoutLaserScansOdometryIsUsedWithAWarning)
{
	auto cfg = lsm::test::shippedPoseIni();
	cfg.write("pose", "laser_label", "NO_SUCH_LASER");
	const PoseRun noLaser = run(rawlog("office"), cfg);
	const PoseRun odo = runMode(rawlog("office"), "odometry");
	EXPECT_EQ(noLaser.mode, PoseMode::ODOMETRY);
	ASSERT_EQ(noLaser.warnings.size(), 1u);
	EXPECT_NE(noLaser.warnings[0].find("NO_SUCH_LASER"), std::string::npos);
	ASSERT_EQ(noLaser.trajectory.size(), odo.trajectory.size());
	for (size_t i = 0; i < odo.trajectory.size(); ++i)
		EXPECT_NEAR(noLaser.trajectory[i].pose.distanceTo(odo.trajectory[i].pose), 0.0, 1e-9);
}

TEST_F(PoseOnSimulation, WithoutLaserAndOdometryItIsAnError)
{
	auto cfg = lsm::test::shippedPoseIni();
	cfg.write("pose", "laser_label", "NO_SUCH_LASER");
	cfg.write("pose", "odometry_label", "NO_SUCH_ODOMETRY");
	EXPECT_THROW(run(rawlog("office"), cfg), std::runtime_error);
}

}  // namespace
