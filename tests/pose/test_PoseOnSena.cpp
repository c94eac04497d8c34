// MRPT's real SENA dataset (mrpt-common): our ICP-SLAM against the stock icp-slam app's logic.
#include <gtest/gtest.h>
#include <mrpt/poses/CPose3DPDF.h>
#include <mrpt/slam/CMetricMapBuilderICP.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "PoseTestUtils.h"
#include "lsm/pose/TrajectoryError.h"

namespace
{
const std::string kSena = "/usr/share/mrpt/datasets/2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog";
const std::string kStockIni = "/usr/share/mrpt/config_files/icp-slam/icp-slam_demo_classic.ini";

/** What the icp-slam app does with an action/sensory-frame rawlog (ICP_SLAM_App_Base::run):
 * CMetricMapBuilderICP configured from [MappingApplication] and [ICP], processActionObservation()
 * per pair; the pose after each pair is taken at the frame's scan time. */
lsm::TimedPoses stockIcpSlamApp()
{
	const mrpt::config::CConfigFile ini(kStockIni);
	mrpt::slam::CMetricMapBuilderICP builder;
	builder.ICP_options.loadFromConfigFile(ini, "MappingApplication");
	builder.ICP_params.loadFromConfigFile(ini, "ICP");
	builder.setMinLoggingLevel(mrpt::system::LVL_ERROR);
	builder.initialize();
	mrpt::io::CFileGZInputStream f(kSena);
	auto ar = mrpt::serialization::archiveFrom(f);
	mrpt::obs::CActionCollection::Ptr acts;
	mrpt::obs::CSensoryFrame::Ptr sf;
	mrpt::obs::CObservation::Ptr obs;
	size_t index = 0;
	lsm::TimedPoses path;
	while (mrpt::obs::CRawlog::getActionObservationPairOrObservation(ar, acts, sf, obs, index))
	{
		if (!acts || !sf || sf->size() == 0) continue;
		builder.processActionObservation(*acts, *sf);
		path.push_back({mrpt::Clock::toDouble((*sf->begin())->timestamp), builder.getCurrentPoseEstimation()->getMeanVal()});
	}
	return path;
}

/** Runs MRPT's icp-slam app on SENA with its stock .ini (no GUI, logs to `dir`); returns the path it
 * logs (log_estimated_path.txt: "step x y phi"), or empty if the app is not installed. */
std::vector<mrpt::math::TPose2D> runIcpSlamApp(const std::string& dir)
{
	const std::string app = "/usr/bin/icp-slam";
	if (!std::filesystem::exists(app)) return {};
	mrpt::config::CConfigFile src(kStockIni);
	mrpt::config::CConfigFileMemory ini;
	std::vector<std::string> sections, keys;
	src.getAllSections(sections);
	for (const auto& sec : sections)
	{
		src.getAllKeys(sec, keys);
		for (const auto& k : keys) ini.write(sec, k, src.read_string(sec, k, "", false));
	}
	ini.write("MappingApplication", "rawlog_file", kSena);
	ini.write("MappingApplication", "logOutput_dir", dir + "/log");
	ini.write("MappingApplication", "SHOW_PROGRESS_3D_REAL_TIME", "0");
	ini.write("MappingApplication", "SAVE_3D_SCENE", "0");
	std::ofstream(dir + "/icp-slam.ini") << ini.getContent();
	const std::string cmd = app + " \"" + dir + "/icp-slam.ini\" > \"" + dir + "/out.txt\" 2>&1";
	if (std::system(cmd.c_str()) != 0) throw std::runtime_error("icp-slam failed: " + cmd);
	std::ifstream log(dir + "/log/log_estimated_path.txt");
	std::vector<mrpt::math::TPose2D> path;
	double step, x, y, phi;
	while (log >> step >> x >> y >> phi) path.emplace_back(x, y, phi);
	return path;
}

class PoseOnSena : public ::testing::Test
{
   protected:
	static void SetUpTestSuite()
	{
		if (!std::filesystem::exists(kSena) || !std::filesystem::exists(kStockIni)) return;
		stock_ = new lsm::TimedPoses(stockIcpSlamApp());
	}
	static void TearDownTestSuite()
	{
		delete stock_;
		stock_ = nullptr;
	}
	void SetUp() override
	{
		if (!stock_) GTEST_SKIP() << "mrpt-common's SENA dataset or icp-slam config is not installed";
	}
	static lsm::TimedPoses run(const mrpt::config::CConfigFileMemory& cfg)
	{
		lsm::pose::PoseEstimator est(lsm::test::loadParams(cfg));
		lsm::test::replayRawlog(est, kSena);
		return est.trajectory();
	}
	static inline lsm::TimedPoses* stock_ = nullptr;
};

TEST_F(PoseOnSena, OurIcpSlamIsConsistentWithTheStockApp)
{
	ASSERT_EQ(stock_->size(), 224u);
	const auto ours = run(lsm::test::shippedPoseIni());
	// Same frame (identity at the first reading); measured: 0.15 m RMS, 0.46 m max, 0.18 m at the
	// end of the 60 m loop, where odometry alone is 3.3 m RMS away.
	const auto a = lsm::pose::ate(ours, *stock_);
	EXPECT_EQ(a.n, stock_->size());
	EXPECT_LT(a.rmse_m, 0.3);
	EXPECT_LT(a.max_m, 0.8);
	const auto& s = stock_->back().pose;
	const auto o = lsm::interpolatePose(ours, stock_->back().t);
	ASSERT_TRUE(o);
	EXPECT_LT(std::hypot(o->x() - s.x(), o->y() - s.y()), 0.4);
	EXPECT_LT(std::abs(std::remainder(o->yaw() - s.yaw(), 2 * M_PI)), 5 * M_PI / 180);

	auto odoCfg = lsm::test::shippedPoseIni();
	odoCfg.write("pose", "mode", "odometry");
	EXPECT_GT(lsm::pose::ate(run(odoCfg), *stock_).rmse_m, 1.0);  // the comparison has teeth
}

TEST_F(PoseOnSena, ReferenceIsWhatTheIcpSlamAppComputes)
{
	const auto dir = std::filesystem::temp_directory_path() / ("lsm_test_pose_icpslam_" + std::to_string(::getpid()));
	std::filesystem::create_directories(dir);
	const auto app = runIcpSlamApp(dir.string());
	std::filesystem::remove_all(dir);
	if (app.empty()) GTEST_SKIP() << "mrpt-apps' icp-slam is not installed";
	ASSERT_EQ(app.size(), stock_->size());
	for (size_t i = 0; i < app.size(); ++i)
	{
		EXPECT_NEAR(app[i].x, (*stock_)[i].pose.x(), 1e-5) << "step " << i;
		EXPECT_NEAR(app[i].y, (*stock_)[i].pose.y(), 1e-5) << "step " << i;
	}
}

TEST_F(PoseOnSena, StockModeReproducesTheStockApp)
{
	auto cfg = lsm::test::shippedPoseIni();
	cfg.write("pose", "mode", "icp_stock");
	lsm::test::importIcpSlamIni(kStockIni, cfg);
	const auto a = lsm::pose::ate(run(cfg), *stock_);
	EXPECT_EQ(a.n, stock_->size());
	EXPECT_LT(a.max_m, 1e-6);
}

}  // namespace
