// lsm-live without hardware: the simulated rawlog of tests/pipeline replayed through MRPT's
// CCameraSensor (grabber_type = rawlog) and lsm's CRawlogReplaySensor (laser, odometry) at a
// multiple of real time. The live map must agree with lsm-build's offline map of the same
// rawlog; a sensor that stops is reported and the map keeps its state; a pipeline slower than the
// camera skips frames instead of queueing them; the shipped live .ini files load.
#include <gtest/gtest.h>

#include <thread>

#include "LiveTestUtils.h"
#include "lsm/core/Params.h"

namespace lsm::live::test
{
class LiveReplay : public SimulatedBuildTest
{
};

TEST_F(LiveReplay, LiveMapMatchesTheOfflineMap)
{
	const auto offline = build("");
	ASSERT_EQ(offline.exit_code, 0) << offline.all();
	LiveRunner runner(replayIni(), replayOverrides(rawlog(), rawlog(), 1.0));
	runner.setOutputDir(path("live"));
	runner.setRecordPath(path("rec/live.rawlog"));
	std::atomic<bool> stop{false};
	const LiveStats st = runner.run(stop, 20.0);
	const int frames = static_cast<int>(stereoTimes(rawlog()).size());
	EXPECT_EQ(st.stereo_received, static_cast<size_t>(frames));
	EXPECT_EQ(st.stereo_delivered + st.stereo_skipped, st.stereo_received);	// each frame processed or skipped, none queued
	EXPECT_GE(st.frames_processed, frames / 4) << "skipped " << st.stereo_skipped;
	EXPECT_LT(st.wall_s, 8.0);	// 3 s of data at real time, not stuck
	// Tolerance: cells labelled in both maps agree on >= 85 % and the live map labels >= 60 % as
	// many cells as the offline one: the live run skips the frames that arrive while the pipeline
	// is busy (measured on 2 shared cores: 15 of 46 frames at 2x speed gave 88.9 % agreement on
	// 5090 of the offline map's 8021 labelled cells).
	const SafetyMapData live = readSafetyMap(path("live")), off = readSafetyMap(path("out"));
	const auto [agree, both] = agreement(live, off);
	int known_off = 0;
	for (auto l : off.labels) known_off += l != 0;
	std::cout << "live vs offline: " << both << " cells labelled in both (offline " << known_off << "), agreement " << 100 * agree << " %, "
			  << st.frames_processed << " of " << frames << " frames processed" << std::endl;
	EXPECT_GE(agree, 0.85);
	EXPECT_GE(both, 0.6 * known_off);
	// The recording holds every received observation.
	EXPECT_EQ(readObservations(path("rec/live.rawlog")).size(), readObservations(rawlog()).size());
}

TEST_F(LiveReplay, SilentSensorsAreReportedAndTheMapKeepsItsState)
{
	// The camera is "unplugged" after 20 frames (its rawlog ends); the laser stops after 1 s.
	const std::string cam = path("cam/cam.rawlog");
	rewriteRawlog(rawlog(), cam, [](const mrpt::obs::CObservation::Ptr& o, int stereo) -> mrpt::obs::CObservation::Ptr {
		return stereo >= 0 && stereo < 20 ? o : nullptr;
	});
	auto ov = replayOverrides(cam, rawlog(), 2.0);
	ov.push_back({"LIDAR", "stop_after_s", "1.05"});
	ov.push_back({"live", "sensor_timeout_s", "0.3"});
	LiveRunner runner(replayIni(), ov);
	runner.setOutputDir(path("live"));
	std::ostringstream out, err;
	runner.setLog(&out, &err);
	std::atomic<bool> stop{false};
	const LiveStats st = runner.run(stop, 3.0);	 // the silent laser never ends: --duration stops the run
	ASSERT_EQ(st.sensors.size(), 3u);
	EXPECT_EQ(st.sensors[0].section, "CAMERA");
	EXPECT_EQ(st.sensors[0].received, 20u);
	EXPECT_NE(st.sensors[0].error.find("EOF"), std::string::npos) << st.sensors[0].error;	// reported, not thrown
	EXPECT_EQ(st.sensors[1].section, "LIDAR");
	EXPECT_EQ(st.sensors[1].received, 11u);	 // scans at 0, 0.1, ..., 1.0 s
	EXPECT_TRUE(contains(err.str(), "sensor [LIDAR] sent nothing")) << err.str();
	EXPECT_EQ(st.sensors[2].received, 61u);	 // odometry went on to the end
	EXPECT_LE(st.frames_processed, 20);
	EXPECT_GE(st.frames_processed, 3);
	// The map keeps what the 20 frames gave it.
	const SafetyMapData live = readSafetyMap(path("live"));
	int known = 0;
	for (auto l : live.labels) known += l != 0;
	EXPECT_GT(known, 200);
	EXPECT_EQ(live.frames, st.frames_processed);
}

TEST_F(LiveReplay, SlowPipelineSkipsFramesInsteadOfQueueing)
{
	LiveRunner runner(replayIni(), replayOverrides(rawlog(), rawlog(), 1.0));
	std::vector<double> lag_s;	// wall time since the frame's replay time, at its processing
	const auto wall0 = std::chrono::steady_clock::now();
	const double t0 = stereoTimes(rawlog()).front();
	runner.setFrameCallback([&](int, double t, const mrpt::poses::CPose3D&) {
		lag_s.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count() - (t - t0));
		std::this_thread::sleep_for(std::chrono::milliseconds(250));  // a stage 4x slower than the 15 Hz camera
	});
	std::atomic<bool> stop{false};
	const LiveStats st = runner.run(stop, 20.0);
	EXPECT_EQ(st.stereo_received, 46u);
	EXPECT_EQ(st.stereo_delivered + st.stereo_skipped, 46u);
	EXPECT_GE(st.stereo_skipped, 25u);	// 3 s at 0.25 s a frame: about 12 processed
	EXPECT_LE(st.frames_processed, 20);
	ASSERT_GE(lag_s.size(), 5u);
	// Never behind by more than one slow frame plus startup: the lag does not grow with time.
	EXPECT_LT(lag_s.back(), 1.0) << "lag of the last frame " << lag_s.back() << " s";
}

TEST(LiveConfig, ShippedIniFilesLoad)
{
	registerAllClasses_lsm_live();
	for (const std::string f : {"live-replay.ini", "live-stereo-laser.ini"})
	{
		LiveRunner runner(std::string(LSM_SOURCE_DIR) + "/config/" + f);
		EXPECT_GE(runner.sensorSections().size(), 2u) << f;
	}
	EXPECT_THROW(LiveRunner(replayIni(), {{"live", "save_every", "1"}}), lsm::ConfigError);
	// --set into a section neither file has (a typo of CAMERA): an error naming it.
	try
	{
		LiveRunner(replayIni(), {{"CAMRA", "rawlog_file", "x.rawlog"}});
		FAIL() << "unknown section accepted";
	}
	catch (const std::runtime_error& e)
	{
		EXPECT_TRUE(contains(e.what(), "no section [CAMRA]")) << e.what();
	}
	try
	{
		LiveRunner(replayIni(), {{"LIDAR", "driver", "CNoSuchSensor"}});
		FAIL();
	}
	catch (const lsm::ConfigError& e)
	{
		EXPECT_TRUE(contains(e.what(), "LIDAR")) << e.what();
		EXPECT_TRUE(contains(e.what(), "CNoSuchSensor")) << e.what();
	}
}

}  // namespace lsm::live::test
