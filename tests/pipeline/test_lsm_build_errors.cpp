// lsm-build on bad input: each case with the binary's exit code and message checked, and what
// is (or is not) written. Sim-derived rawlogs are rewritten copies of BuildTestScene.h's.
#include <gtest/gtest.h>
#include <mrpt/img/CImage.h>
#include <mrpt/obs/CObservationOdometry.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "BuildTestScene.h"
#include "lsm/core/Trajectory.h"

namespace lsm::pipeline::test
{
namespace
{
using mrpt::obs::CObservation;
using mrpt::obs::CObservationStereoImages;

void expectNamed(const RunResult& r, const std::vector<std::string>& parts)
{
	for (const auto& p : parts) EXPECT_TRUE(contains(r.err, p)) << "missing '" << p << "' in\n" << r.all();
}
}  // namespace

class LsmBuildInputErrors : public SimulatedBuildTest
{
   protected:
	/** A copy of the simulated rawlog with frame `frame`'s stereo observation changed by `edit`. */
	std::string withStereoFrame(int frame, const std::function<void(CObservationStereoImages&)>& edit)
	{
		const std::string dst = path("edited/edited.rawlog");
		rewriteRawlog(rawlog(), dst, [&](const CObservation::Ptr& o, int i) -> CObservation::Ptr {
			if (i == frame) edit(dynamic_cast<CObservationStereoImages&>(*o));
			return o;
		});
		return dst;
	}
	/** Checks the outputs of a run that stopped at stereo frame `frame` (frames before it done). */
	void expectOutputsUpTo(int frame)
	{
		for (const std::string f : {"labels.png", "safety_map.yaml", "safety_map.bin.gz", "scene.3Dscene", "trajectory.tum", "report.json"})
			EXPECT_TRUE(fs::exists(path("out/" + f))) << f;
		const auto j = readJson(path("out/report.json"));
		EXPECT_EQ(j["frames_processed"].get<int>(), frame);
		EXPECT_TRUE(contains(j.value("frame_error", std::string()), "stereo frame " + std::to_string(frame))) << j.dump(1);
		EXPECT_EQ(readTum(path("out/trajectory.tum")).size(), static_cast<size_t>(frame));
		EXPECT_EQ(readSafetyMap(path("out")).frames, frame);
	}
};

TEST_F(LsmBuildInputErrors, RawlogWithoutStereo)
{
	const std::string raw = path("nostereo/nostereo.rawlog");
	filterRawlog(rawlog(), raw, {"LIDAR", "ODOMETRY"});
	const auto r = build("", raw);
	EXPECT_EQ(r.exit_code, 1) << r.all();
	expectNamed(r, {"lsm-build: error:", raw, "no stereo observations"});
	EXPECT_FALSE(fs::exists(path("out/report.json")));	// nothing written
	EXPECT_FALSE(fs::exists(path("out/labels.png")));
}

TEST_F(LsmBuildInputErrors, StereoWithoutLaserFallsBackToOdometry)
{
	const std::string raw = path("nolaser/nolaser.rawlog");
	filterRawlog(rawlog(), raw, {"STEREO", "ODOMETRY"});
	const int frames = static_cast<int>(stereoTimes(raw).size());
	const auto r = build("-g '" + gtDir() + "'", raw);
	ASSERT_EQ(r.exit_code, 0) << r.all();
	expectNamed(r, {"WARNING", "no 2D laser scans", "odometry"});
	const auto j = readJson(path("out/report.json"));
	EXPECT_EQ(j["pose"]["mode"], "odometry");
	EXPECT_EQ(j["pose"]["scans"].get<int>(), 0);
	EXPECT_FALSE(j["pose"]["warnings"].empty());
	EXPECT_EQ(j["frames_processed"].get<int>(), frames);
	// 1.5 m of simulated wheel odometry (1 % scale error, 0.2 deg/m yaw bias) stays within a few cm.
	EXPECT_LT(j["pose"]["ate"]["rmse_m"].get<double>(), 0.05);
	std::cout << "[ pose ] odometry-only ATE rmse " << j["pose"]["ate"]["rmse_m"] << " m\n";
}

TEST_F(LsmBuildInputErrors, NeitherLaserNorOdometryIsAnError)
{
	const std::string raw = path("stereoonly/stereoonly.rawlog");
	filterRawlog(rawlog(), raw, {"STEREO"});
	const auto r = build("", raw);
	EXPECT_NE(r.exit_code, 0) << r.all();
	expectNamed(r, {"lsm-build: error:", "no 2D laser scans", "odometry", "trajectory_file"});
	EXPECT_FALSE(fs::exists(path("out/report.json")));
}

TEST_F(LsmBuildInputErrors, ShortStereoOnlyRawlogIsAnErrorBeforeAnythingIsWritten)
{
	// 5 stereo frames (0.27 s at 15 Hz), under [pose] source_wait_s = 2 s: the run used to end with
	// exit code 0, no frame processed and no word.
	const std::string raw = path("short/short.rawlog");
	rewriteRawlog(rawlog(), raw, [](const CObservation::Ptr& o, int stereo) -> CObservation::Ptr { return stereo >= 0 && stereo < 5 ? o : nullptr; });
	ASSERT_EQ(stereoTimes(raw).size(), 5u);
	const auto r = build("", raw);
	EXPECT_EQ(r.exit_code, 1) << r.all();
	expectNamed(r, {"lsm-build: error:", "no 2D laser scans", "odometry", "trajectory_file"});
	EXPECT_FALSE(fs::exists(path("out")));	// decided before the output folder is made
}

TEST_F(LsmBuildInputErrors, MissingImagesFolderIsAnErrorBeforeAnythingIsWritten)
{
	const std::string raw = path("noimages/noimages.rawlog");
	filterRawlog(rawlog(), raw, {"STEREO", "LIDAR", "ODOMETRY"});
	fs::remove(RawlogWriter::imagesDirFor(raw));  // the link to the images
	const auto r = build("", raw);
	EXPECT_EQ(r.exit_code, 1) << r.all();
	expectNamed(r, {"lsm-build: error:", raw, "stores its images externally", "noimages_Images", "does not exist"});
	EXPECT_FALSE(fs::exists(path("out")));
}

TEST_F(LsmBuildInputErrors, IncompleteGroundTruthFolderIsAnErrorBeforeTheRun)
{
	// A copy of gt/ without visible.png: used to be found only after every frame was processed.
	const std::string gt = path("gt_novis");
	fs::create_directories(gt);
	for (const auto& e : fs::directory_iterator(gtDir()))
		if (e.path().filename() != "visible.png") fs::copy(e.path(), gt / e.path().filename());
	const auto r = build("-g '" + gt + "'");
	EXPECT_EQ(r.exit_code, 1) << r.all();
	expectNamed(r, {"lsm-build: error:", gt, "visible.png"});
	EXPECT_FALSE(fs::exists(path("out")));
	const auto r2 = build("-g '" + path("nowhere") + "'");
	EXPECT_EQ(r2.exit_code, 1) << r2.all();
	expectNamed(r2, {"lsm-build: error:", path("nowhere"), "does not exist"});
}

TEST_F(LsmBuildInputErrors, FrameRangeIsCheckedAgainstTheRawlog)
{
	const int frames = static_cast<int>(stereoTimes(rawlog()).size());
	const std::string past = std::to_string(frames) + ":" + std::to_string(frames + 10);
	const auto r = build("--frames " + past);
	EXPECT_EQ(r.exit_code, 1) << r.all();
	expectNamed(r, {"lsm-build: error:", "frames " + past, "has " + std::to_string(frames) + " stereo frames"});
	EXPECT_FALSE(fs::exists(path("out")));
	// A range ending past the last frame is clamped, with a warning, and scored on what it saw:
	// the cells the truth first sees after its last frame are left out.
	const int first = frames - 5;
	const auto r2 = build("--frames " + std::to_string(first) + ":" + std::to_string(frames + 10) + " -g '" + gtDir() + "'");
	ASSERT_EQ(r2.exit_code, 0) << r2.all();
	expectNamed(r2, {"WARNING", "processing " + std::to_string(first) + ":" + std::to_string(frames)});
	const auto j = readJson(path("out/report.json"));
	EXPECT_EQ(j["frames_processed"].get<int>(), 5);
	EXPECT_FALSE(j.contains("scored_until_frame"));	 // it reached the route's last frame
	// A range stopping early: scored on the cells first seen by its last frame, counted by hand
	// from the truth's first_visible_frame layer.
	const int last = frames / 2;
	const auto r3 = build("--frames 0:" + std::to_string(last + 1) + " -g '" + gtDir() + "'", rawlog(), "out_half");
	ASSERT_EQ(r3.exit_code, 0) << r3.all();
	const auto h = readJson(path("out_half/report.json"));
	EXPECT_EQ(h["scored_until_frame"].get<int>(), last);
	const SafetyMapData gt = readSafetyMap(gtDir());
	long seen = 0, all = 0;
	for (size_t i = 0; i < gt.visible.size(); ++i)
		if (gt.visible[i] && gt.labels[i] != 0) ++all, seen += gt.first_frame[i] >= 0 && gt.first_frame[i] <= last;
	ASSERT_GT(seen, 0);
	ASSERT_LT(seen, all);
	EXPECT_EQ(h["metrics"]["counts"]["scored"].get<long>(), seen);
}

TEST_F(LsmBuildInputErrors, NeitherLaserNorOdometryUsesTheTrajectoryFileWhenGiven)
{
	const std::string raw = path("stereoonly/stereoonly.rawlog");
	filterRawlog(rawlog(), raw, {"STEREO"});
	const std::string gtTum = gtDir() + "/trajectory.tum";
	const std::string cfg = writeConfig(path("traj.ini"), {{"pose", "trajectory_file", gtTum}});
	const auto r = runBuild("-q -r '" + raw + "' -c '" + cfg + "' -o '" + path("out") + "'", path("run"));
	ASSERT_EQ(r.exit_code, 0) << r.all();
	expectNamed(r, {"WARNING", "trajectory_file", gtTum});
	const auto j = readJson(path("out/report.json"));
	EXPECT_EQ(j["pose"]["mode"], "file");
	const auto times = stereoTimes(raw);
	EXPECT_EQ(j["frames_processed"].get<int>(), static_cast<int>(times.size()));
	// The poses used are the file's.
	const TimedPoses used = readTum(path("out/trajectory.tum")), truth = readTum(gtTum);
	ASSERT_EQ(used.size(), times.size());
	for (size_t i = 0; i < used.size(); ++i)
	{
		const auto gt = interpolatePose(truth, used[i].t);
		ASSERT_TRUE(gt) << i;
		EXPECT_NEAR(used[i].pose.x(), gt->x(), 1e-3) << i;
		EXPECT_NEAR(used[i].pose.y(), gt->y(), 1e-3) << i;
	}
}

TEST_F(LsmBuildInputErrors, ZeroFocalLengthNamesTheFrameAndKeepsEarlierOutputs)
{
	const int bad = 12;
	const std::string raw = withStereoFrame(bad, [](CObservationStereoImages& s) {
		s.leftCamera.fx(0);
		s.leftCamera.fy(0);
	});
	const auto r = build("", raw);
	EXPECT_EQ(r.exit_code, 1) << r.all();
	expectNamed(r, {"lsm-build: error:", "stereo frame " + std::to_string(bad), "focal length", "outputs up to that frame"});
	expectOutputsUpTo(bad);
}

TEST_F(LsmBuildInputErrors, ImageSizeMismatchNamesTheFrameAndKeepsEarlierOutputs)
{
	const int bad = 9;
	const std::string images = RawlogWriter::imagesDirFor(rawlog());
	const std::string raw = withStereoFrame(bad, [&](CObservationStereoImages& s) {
		// The right image, loaded from the simulation's folder, made 16 px narrower and stored inline.
		const std::string base = mrpt::img::CImage::getImagesPathBase();
		mrpt::img::CImage::setImagesPathBase(images);
		const cv::Mat right = s.imageRight.asCvMat<cv::Mat>(mrpt::img::DEEP_COPY);
		mrpt::img::CImage::setImagesPathBase(base);
		ASSERT_EQ(right.cols, kImageWidth);
		s.imageRight = mrpt::img::CImage(right.colRange(0, kImageWidth - 16).clone(), mrpt::img::DEEP_COPY);
	});
	const auto r = build("", raw);
	EXPECT_EQ(r.exit_code, 1) << r.all();
	expectNamed(r, {"lsm-build: error:", "stereo frame " + std::to_string(bad), "320x240", "304x240", "differ in size"});
	expectOutputsUpTo(bad);
}

TEST_F(LsmBuildInputErrors, TruncatedRawlogIsProcessedAndReported)
{
	const std::string raw = path("cut/cut.rawlog");
	fs::create_directories(path("cut"));
	fs::create_directory_symlink(RawlogWriter::imagesDirFor(rawlog()), RawlogWriter::imagesDirFor(raw));
	copyPrefix(rawlog(), raw, fs::file_size(rawlog()) / 2);
	const int frames = static_cast<int>(stereoTimes(raw).size());	// what MRPT itself can read
	const int all = static_cast<int>(stereoTimes(rawlog()).size());
	ASSERT_GT(frames, 5);
	ASSERT_LT(frames, all);
	const auto r = build("", raw);
	EXPECT_EQ(r.exit_code, 0) << r.all();
	expectNamed(r, {"WARNING", raw, "truncated"});
	for (const std::string f : {"labels.png", "safety_map.bin.gz", "trajectory.tum", "report.json"})
		EXPECT_TRUE(fs::exists(path("out/" + f))) << f;
	const auto j = readJson(path("out/report.json"));
	EXPECT_TRUE(j["truncated"].get<bool>());
	EXPECT_TRUE(contains(j.value("truncation", std::string()), raw)) << j.dump(1);
	EXPECT_EQ(j["stereo_frames_in_rawlog"].get<int>(), frames);
	// The last frames may lack a later pose reading to interpolate to (the file ends): at most one lost.
	EXPECT_GE(j["frames_processed"].get<int>(), frames - 1);
	EXPECT_LE(j["frames_processed"].get<int>(), frames);
	std::cout << "[ truncated ] " << frames << " of " << all << " stereo frames readable, " << j["frames_processed"] << " processed\n";
}

TEST_F(LsmBuildInputErrors, RawlogTruncatedBeforeItsFirstStereoFrameSaysSo)
{
	// 600 bytes: a few laser/odometry objects, then the cut inside the first stereo observation.
	const std::string raw = path("cut0/cut0.rawlog");
	fs::create_directories(path("cut0"));
	copyPrefix(rawlog(), raw, 600);
	ASSERT_TRUE(stereoTimes(raw).empty());
	const auto r = build("", raw);
	EXPECT_EQ(r.exit_code, 1) << r.all();
	expectNamed(r, {"lsm-build: error:", raw, "ends before its first stereo observation", "truncated"});
	EXPECT_FALSE(fs::exists(path("out")));
}

/** Configuration, file and option errors: a tiny hand-made rawlog (no simulation needed). */
class LsmBuildConfigErrors : public lsm::test::TempDirTest
{
   protected:
	void SetUp() override
	{
		TempDirTest::SetUp();
		raw_ = path("hand/hand.rawlog");
		RawlogWriter w(raw_);
		cv::Mat left(60, 80, CV_8UC1);
		cv::randu(left, 0, 255);
		const cv::Mat right = cv::Mat::zeros(60, 80, CV_8UC1);
		left.colRange(4, 80).copyTo(right.colRange(0, 76));	 // disparity 4 px everywhere
		for (int i = 0; i < 60; ++i)
		{
			const double t = 1767225600.0 + 0.05 * i;
			auto odo = mrpt::obs::CObservationOdometry::Create();
			odo->sensorLabel = "ODOMETRY";
			odo->timestamp = mrpt::Clock::fromDouble(t);
			odo->odometry = mrpt::poses::CPose2D(0.025 * i, 0, 0);
			w.write(*odo);
			if (i % 4 != 1 || i > 40) continue;
			auto st = CObservationStereoImages::Create();
			st->sensorLabel = "STEREO";
			st->timestamp = mrpt::Clock::fromDouble(t + 0.01);
			mrpt::img::TCamera c;
			c.ncols = 80;
			c.nrows = 60;
			c.fx(70);
			c.fy(70);
			c.cx(39.5);
			c.cy(29.5);
			st->leftCamera = st->rightCamera = c;
			st->cameraPose = mrpt::poses::CPose3DQuat(cameraPoseOnRobot(0.1, 0, 1.2, 0, 20 * M_PI / 180));
			st->rightCameraPose = mrpt::poses::CPose3DQuat(mrpt::poses::CPose3D(0.12, 0, 0, 0, 0, 0));
			st->imageLeft = mrpt::img::CImage(left, mrpt::img::DEEP_COPY);
			st->imageRight = mrpt::img::CImage(right, mrpt::img::DEEP_COPY);
			st->hasImageRight = true;
			w.write(*st);
		}
		w.close();
	}
	RunResult run(const std::string& args) const { return runBuild(args, path("run")); }
	std::string raw_;
};

TEST_F(LsmBuildConfigErrors, ValidInputRunsWithTheDefaultConfig)
{
	// The reference for the cases below. No --config: the shipped config/build-cs.ini.
	const auto r = run("-q -r '" + raw_ + "' -o '" + path("out") + "'");
	ASSERT_EQ(r.exit_code, 0) << r.all();
	const auto j = readJson(path("out/report.json"));
	EXPECT_EQ(fs::canonical(j["config_file"].get<std::string>()), fs::canonical(shippedConfig()));
	EXPECT_EQ(j["stereo_frames_in_rawlog"].get<int>(), 10);
	EXPECT_EQ(j["frames_processed"].get<int>(), 10);
}

TEST_F(LsmBuildConfigErrors, UnknownKeyNamesSectionAndKey)
{
	// [motion] too, though method cs does not use it: a typo there is reported all the same.
	for (const std::string section : {"safety", "build", "stereo_cs", "pose", "motion", "MetricMaps_logOddsVoxelMap_00_insertOpts"})
	{
		SCOPED_TRACE(section);
		const std::string cfg = writeConfig(path("bad.ini"), {{section, "max_stepp_m", "0.05"}});
		const auto r = run("-q -r '" + raw_ + "' -c '" + cfg + "' -o '" + path("out_" + section) + "'");
		EXPECT_NE(r.exit_code, 0) << r.all();
		expectNamed(r, {"lsm-build: error:", "[" + section + "] max_stepp_m: unknown key"});
		EXPECT_FALSE(fs::exists(path("out_" + section + "/report.json")));
	}
}

TEST_F(LsmBuildConfigErrors, UnknownSectionIsNamed)
{
	// A misspelt section used to be ignored: its keys silently took no effect.
	const std::string cfg = writeConfig(path("bad.ini"), {{"safty", "max_step_m", "0.5"}});
	const auto r = run("-q -r '" + raw_ + "' -c '" + cfg + "' -o '" + path("out") + "'");
	EXPECT_EQ(r.exit_code, 1) << r.all();
	expectNamed(r, {"lsm-build: error:", cfg, "unknown section [safty]", "safety"});
	EXPECT_FALSE(fs::exists(path("out")));
	// SS's initial matcher may read a section of its own.
	const std::string ok = writeConfig(path("ok.ini"), {{"stereo_ss", "initial_section", "my_initial"}, {"my_initial", "method", "sgbm"}});
	const auto r2 = run("-q -r '" + raw_ + "' -c '" + ok + "' -o '" + path("out2") + "'");
	EXPECT_EQ(r2.exit_code, 0) << r2.all();
}

TEST_F(LsmBuildConfigErrors, BadValueNamesSectionAndKey)
{
	const std::string cfg = writeConfig(path("bad.ini"), {{"build", "safety_every_n", "0"}});
	const auto r = run("-q -r '" + raw_ + "' -c '" + cfg + "' -o '" + path("out") + "'");
	EXPECT_NE(r.exit_code, 0) << r.all();
	expectNamed(r, {"lsm-build: error:", "[build]", "safety_every_n"});
	const std::string cfg3 = writeConfig(path("bad3.ini"), {{"build", "stereo_jobs", "9"}});
	const auto r3 = run("-q -r '" + raw_ + "' -c '" + cfg3 + "' -o '" + path("out") + "'");
	EXPECT_NE(r3.exit_code, 0) << r3.all();
	expectNamed(r3, {"[build]", "stereo_jobs"});
	const std::string cfg2 = writeConfig(path("bad2.ini"), {{"build", "method", "zz"}});
	const auto r2 = run("-q -r '" + raw_ + "' -c '" + cfg2 + "' -o '" + path("out") + "'");
	EXPECT_NE(r2.exit_code, 0) << r2.all();
	expectNamed(r2, {"[build]", "method", "zz"});
}

TEST_F(LsmBuildConfigErrors, MissingConfigFile)
{
	const std::string cfg = path("nope/missing.ini");
	const auto r = run("-q -r '" + raw_ + "' -c '" + cfg + "' -o '" + path("out") + "'");
	EXPECT_EQ(r.exit_code, 1) << r.all();
	expectNamed(r, {"lsm-build: error:", cfg, "does not exist"});
}

TEST_F(LsmBuildConfigErrors, MissingRawlog)
{
	const std::string raw = path("nope/missing.rawlog");
	const auto r = run("-q -r '" + raw + "' -c '" + shippedConfig() + "' -o '" + path("out") + "'");
	EXPECT_EQ(r.exit_code, 1) << r.all();
	expectNamed(r, {"lsm-build: error:", raw, "does not exist"});
}

TEST_F(LsmBuildConfigErrors, FileThatIsNotARawlog)
{
	const std::string raw = writeText("notes.rawlog", "a text file, not a serialized MRPT object stream\n");
	const auto r = run("-q -r '" + raw + "' -c '" + shippedConfig() + "' -o '" + path("out") + "'");
	EXPECT_EQ(r.exit_code, 1) << r.all();
	expectNamed(r, {"lsm-build: error:", raw, "not an MRPT rawlog"});
}

TEST_F(LsmBuildConfigErrors, UnwritableOutputFolder)
{
	// A folder below a regular file cannot be created (tests may run as root, so no chmod).
	const std::string file = writeText("plain_file", "x");
	const std::string out = file + "/out";
	const auto r = run("-q -r '" + raw_ + "' -c '" + shippedConfig() + "' -o '" + out + "'");
	EXPECT_EQ(r.exit_code, 1) << r.all();
	expectNamed(r, {"lsm-build: error:", out});
}

TEST_F(LsmBuildConfigErrors, BadFramesOptionNamesTheFlag)
{
	const auto r = run("-q -r '" + raw_ + "' -o '" + path("out") + "' --frames 10:5");
	EXPECT_EQ(r.exit_code, 1) << r.all();
	expectNamed(r, {"lsm-build: error:", "--frames", "10:5"});
	EXPECT_FALSE(fs::exists(path("out/report.json")));
}

TEST_F(LsmBuildConfigErrors, BadMethodFlagNamesTheFlag)
{
	const auto r = run("-q -r '" + raw_ + "' -o '" + path("out") + "' -m foo");
	EXPECT_EQ(r.exit_code, 1) << r.all();
	expectNamed(r, {"lsm-build: error:", "--method 'foo'", "cs+md"});
	EXPECT_FALSE(fs::exists(path("out")));
}

TEST_F(LsmBuildConfigErrors, SetOverridesAConfigValue)
{
	// 10 stereo frames; the override stops after 3, and --frames still has the last word.
	const auto r = run("-q -r '" + raw_ + "' -o '" + path("out") + "' --set build/last_frame=3 -s safety/max_step_m=0.04");
	ASSERT_EQ(r.exit_code, 0) << r.all();
	const auto j = readJson(path("out/report.json"));
	EXPECT_EQ(j["frames_processed"].get<int>(), 3);
	const mrpt::config::CConfigFileMemory used(j["config"].get<std::string>());	 // the configuration the run used
	EXPECT_DOUBLE_EQ(used.read_double("safety", "max_step_m", 0), 0.04);
	const auto r2 = run("-q -r '" + raw_ + "' -o '" + path("out2") + "' --set build/last_frame=3 --frames 0:5");
	ASSERT_EQ(r2.exit_code, 0) << r2.all();
	EXPECT_EQ(readJson(path("out2/report.json"))["frames_processed"].get<int>(), 5);
}

TEST_F(LsmBuildConfigErrors, BadSetNamesTheOverride)
{
	const auto r = run("-q -r '" + raw_ + "' -o '" + path("out") + "' --set safty/max_step_m=0.5");
	EXPECT_EQ(r.exit_code, 1) << r.all();
	expectNamed(r, {"lsm-build: error:", "--set safty/max_step_m=0.5: no section [safty]", fs::path(shippedConfig()).filename().string()});
	EXPECT_FALSE(fs::exists(path("out")));
	const auto r2 = run("-q -r '" + raw_ + "' -o '" + path("out") + "' --set safety/max_stepp_m=0.5");
	EXPECT_EQ(r2.exit_code, 1) << r2.all();
	expectNamed(r2, {"lsm-build: error:", "[safety] max_stepp_m: unknown key"});
	EXPECT_FALSE(fs::exists(path("out")));
	const auto r3 = run("-q -r '" + raw_ + "' -o '" + path("out") + "' --set max_step_m=0.5");
	EXPECT_EQ(r3.exit_code, 1) << r3.all();
	expectNamed(r3, {"lsm-build: error:", "--set 'max_step_m=0.5': expected SECTION/KEY=VALUE"});
	EXPECT_FALSE(fs::exists(path("out")));
}

TEST_F(LsmBuildConfigErrors, MissingRequiredFlags)
{
	const auto r = run("-q -o '" + path("out") + "'");	// no --rawlog
	EXPECT_NE(r.exit_code, 0) << r.all();
	EXPECT_TRUE(contains(r.err + r.out, "rawlog")) << r.all();
}

}  // namespace lsm::pipeline::test
