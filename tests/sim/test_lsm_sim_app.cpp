// lsm-sim end to end: the built binary on a tiny scene, its files, the rawlog's contents and
// order (read with MRPT and with rawlog-edit), and determinism.
#include <gtest/gtest.h>
#include <mrpt/img/CImage.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CObservationStereoImages.h>
#include <mrpt/obs/CRawlog.h>

#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <regex>

#include "SimAppRunner.h"
#include "lsm/core/SafetyMapFiles.h"
#include "lsm/core/Trajectory.h"
#include "lsm/sim/GroundTruth.h"

namespace lsm::sim
{
namespace
{
namespace fs = std::filesystem;
constexpr int kFrames = 5;

/** A 5 x 4 m floor with a box and a step down, small images so the run takes a fraction of a second. */
std::string tinyScene(int seed = 3)
{
	std::string s = test::sceneText(R"(  - {type: ground, rect: [-1, -2, 3, 2], height: 0}
  - {type: ground, rect: [3, -2, 4, 2], height: -0.3}
  - {type: box, center: [2, 0.8], size: [0.5, 0.5, 0.5]}
)",
									"sensors: {stereo: {width: 160, height: 120}}\n", "[-1, -2, 4, 2]");
	return std::regex_replace(s, std::regex("seed: 3"), "seed: " + std::to_string(seed));
}

/** Number of samples at `rate_hz` from t = 0 up to and including `end_s`. */
int samplesUpTo(double end_s, double rate_hz) { return static_cast<int>(std::floor(end_s * rate_hz + 1e-9)) + 1; }

/** "Sensor (Label/Occurs/Rate/Durat.) :  STEREO /  5 /..." -> 5; -1 if the label is not listed. */
int rawlogEditCount(const std::string& info, const std::string& label)
{
	std::smatch m;
	if (!std::regex_search(info, m, std::regex(label + "\\s*/\\s*(\\d+)\\s*/"))) return -1;
	return std::stoi(m[1]);
}

cv::Mat readLeft(const std::string& out, int frame)
{
	char name[64];
	std::snprintf(name, sizeof(name), "/t_Images/STEREO_%06d_left.png", frame);
	return cv::imread(out + name, cv::IMREAD_UNCHANGED);
}
}  // namespace

class LsmSimApp : public test::SimAppTest
{
};

TEST_F(LsmSimApp, TinySceneWritesRawlogImagesAndGroundTruth)
{
	const std::string out = path("out");
	const test::RunResult r = runScene(tinyScene(), out);
	ASSERT_EQ(r.exit_code, 0) << r.output;
	for (const char* f : {"t.rawlog", "sim.ini", "gt/labels.png", "gt/safety_map.yaml", "gt/visible.png", "gt/first_visible_frame.png",
						  "gt/slope_deg.png", "gt/height_cm.png", "gt/safety_map.png", "gt/trajectory.tum", "gt/dropoffs.json"})
		EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
	EXPECT_FALSE(fs::exists(out + "/t.rawlog.part"));
	for (int i = 0; i < kFrames; ++i)
	{
		const cv::Mat left = readLeft(out, i);
		ASSERT_FALSE(left.empty()) << "frame " << i;
		EXPECT_EQ(left.cols, 160);
		EXPECT_EQ(left.rows, 120);
		char right[64];
		std::snprintf(right, sizeof(right), "/t_Images/STEREO_%06d_right.png", i);
		EXPECT_TRUE(fs::exists(out + right));
	}
	EXPECT_FALSE(fs::exists(out + "/t_Images/STEREO_000005_left.png"));

	// The parameters used, with the scene's override, load back as they were (sim.ini).
	const SimParameters shipped = test::shippedParameters(), used = loadSimParameters(out + "/sim.ini");
	EXPECT_EQ(used.stereo.width, 160);
	EXPECT_EQ(used.stereo.height, 120);
	EXPECT_DOUBLE_EQ(used.start_time, shipped.start_time);
	EXPECT_DOUBLE_EQ(used.stereo.hfov_deg, shipped.stereo.hfov_deg);
	EXPECT_DOUBLE_EQ(used.odometry.rate_hz, shipped.odometry.rate_hz);
	EXPECT_EQ(used.laser.sensor_label, shipped.laser.sensor_label);

	// Ground truth: start cell GROUND, the step's lip a drop-off 0.3 m high, some cells seen.
	const SafetyMapData gt = readSafetyMap(out + "/gt");
	EXPECT_EQ(gt.method, "ground_truth");
	EXPECT_EQ(gt.frames, kFrames);
	EXPECT_EQ(gt.labelAtPoint(0.025, 0.025), Label::Ground);
	EXPECT_EQ(gt.labelAtPoint(2.975, -1.025), Label::DropOffEdge);
	EXPECT_EQ(gt.labelAtPoint(3.525, 0.025), Label::BelowGround);
	EXPECT_EQ(gt.labelAtPoint(2.025, 0.825), Label::AboveGround);
	ASSERT_EQ(gt.visible.size(), gt.labels.size());
	size_t seen = 0;
	for (size_t i = 0; i < gt.visible.size(); ++i)
		if (gt.visible[i])
		{
			++seen;
			EXPECT_GE(gt.first_frame[i], 0);
			EXPECT_LT(gt.first_frame[i], kFrames);
		}
	EXPECT_GT(seen, 100u);
	const auto drops = readDropOffs(out + "/gt/dropoffs.json");
	ASSERT_EQ(drops.size(), 1u);
	EXPECT_NEAR(drops[0].height_m, 0.3, 1e-3);
	// The true trajectory: one pose per stereo frame, 0.5 m/s along +x from the origin.
	const TimedPoses traj = readTum(out + "/gt/trajectory.tum");
	ASSERT_EQ(traj.size(), static_cast<size_t>(kFrames));
	for (int i = 0; i < kFrames; ++i)
	{
		const double t = i / shipped.stereo.rate_hz;
		EXPECT_NEAR(traj[i].t, shipped.start_time + t, 1e-5);
		EXPECT_NEAR(traj[i].pose.x(), 0.5 * t, 1e-5);
		EXPECT_NEAR(traj[i].pose.y(), 0.0, 1e-6);
	}
}

TEST_F(LsmSimApp, RawlogHoldsTheExpectedObservationsInTimeOrder)
{
	const std::string out = path("out");
	ASSERT_EQ(runScene(tinyScene(), out).exit_code, 0);
	const SimParameters p = test::shippedParameters();
	// The schedule: kFrames stereo frames; laser and odometry up to the last frame's time.
	const double end = (kFrames - 1) / p.stereo.rate_hz;
	const int nLaser = samplesUpTo(end, p.laser.rate_hz), nOdo = samplesUpTo(end, p.odometry.rate_hz);
	ASSERT_EQ(nLaser, 3);  // with the shipped 15 / 10 / 20 Hz: t = 0, 0.1, 0.2
	ASSERT_EQ(nOdo, 6);

	mrpt::obs::CRawlog rawlog;
	ASSERT_TRUE(rawlog.loadFromRawLogFile(out + "/t.rawlog"));
	ASSERT_EQ(rawlog.size(), static_cast<size_t>(kFrames + nLaser + nOdo));
	int nStereo = 0, laser = 0, odo = 0;
	double last = -1;
	const std::string oldBase = mrpt::img::CImage::getImagesPathBase();
	mrpt::img::CImage::setImagesPathBase(out + "/t_Images");
	for (size_t i = 0; i < rawlog.size(); ++i)
	{
		const auto obs = rawlog.getAsObservation(i);
		ASSERT_TRUE(obs) << "entry " << i << " is not an observation";
		const double t = mrpt::Clock::toDouble(obs->timestamp) - p.start_time;
		EXPECT_GE(t, last - 1e-9) << "entry " << i << " out of time order";
		last = t;
		if (auto st = std::dynamic_pointer_cast<mrpt::obs::CObservationStereoImages>(obs))
		{
			EXPECT_EQ(st->sensorLabel, p.stereo.sensor_label);
			EXPECT_NEAR(t, nStereo / p.stereo.rate_hz, 1e-5);
			EXPECT_EQ(st->leftCamera.ncols, 160u);
			EXPECT_TRUE(st->hasImageRight);
			const cv::Mat img = st->imageLeft.asCvMat<cv::Mat>(mrpt::img::DEEP_COPY);
			EXPECT_EQ(cv::norm(img, readLeft(out, nStereo), cv::NORM_INF), 0.0) << "frame " << nStereo;
			++nStereo;
		}
		else if (auto sc = std::dynamic_pointer_cast<mrpt::obs::CObservation2DRangeScan>(obs))
		{
			EXPECT_EQ(sc->sensorLabel, p.laser.sensor_label);
			EXPECT_NEAR(t, laser / p.laser.rate_hz, 1e-5);
			EXPECT_EQ(sc->getScanSize(), static_cast<size_t>(p.laser.rayCount()));
			++laser;
		}
		else if (auto od = std::dynamic_pointer_cast<mrpt::obs::CObservationOdometry>(obs))
		{
			EXPECT_EQ(od->sensorLabel, p.odometry.sensor_label);
			EXPECT_NEAR(t, odo / p.odometry.rate_hz, 1e-5);
			++odo;
		}
		else
			ADD_FAILURE() << "unexpected class " << obs->GetRuntimeClass()->className;
	}
	mrpt::img::CImage::setImagesPathBase(oldBase);
	EXPECT_EQ(nStereo, kFrames);
	EXPECT_EQ(laser, nLaser);
	EXPECT_EQ(odo, nOdo);
	EXPECT_NEAR(last, end, 1e-5);
	// The first observation is at the configured start time, not rounded.
	EXPECT_NEAR(mrpt::Clock::toDouble(rawlog.getAsObservation(0)->timestamp), p.start_time, 1e-5);

	// MRPT's own tool reads it the same way.
	if (runCommand("command -v rawlog-edit").exit_code != 0) GTEST_SKIP() << "rawlog-edit not on PATH";
	const test::RunResult info = runCommand("rawlog-edit --info -i '" + out + "/t.rawlog'");
	ASSERT_EQ(info.exit_code, 0) << info.output;
	EXPECT_EQ(rawlogEditCount(info.output, p.stereo.sensor_label), kFrames) << info.output;
	EXPECT_EQ(rawlogEditCount(info.output, p.laser.sensor_label), nLaser) << info.output;
	EXPECT_EQ(rawlogEditCount(info.output, p.odometry.sensor_label), nOdo) << info.output;
}

TEST_F(LsmSimApp, SameSeedSameImagesOtherSeedOtherImages)
{
	ASSERT_EQ(runScene(tinyScene(3), path("a"), "--frames 3").exit_code, 0);
	ASSERT_EQ(runScene(tinyScene(3), path("b"), "--frames 3").exit_code, 0);
	ASSERT_EQ(runScene(tinyScene(4), path("c"), "--frames 3").exit_code, 0);
	for (int i = 0; i < 3; ++i)
	{
		const cv::Mat a = readLeft(path("a"), i), b = readLeft(path("b"), i), c = readLeft(path("c"), i);
		ASSERT_FALSE(a.empty() || b.empty() || c.empty());
		EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0) << "frame " << i;
		EXPECT_GT(cv::norm(a, c, cv::NORM_L1), 0.0) << "frame " << i << ": another seed should change the noise";
	}
}

TEST_F(LsmSimApp, SetOverridesTheConfigAndTheScenesSensors)
{
	// tinyScene() sets the stereo size to 160 x 120; --set has the last word over it and over the
	// config file, and sim.ini records the values the run used.
	const std::string out = path("out");
	const test::RunResult r = runScene(tinyScene(), out, "--frames 2 --set stereo/width=200 --set Laser/rate_hz=30 --set stereo/width=96");
	ASSERT_EQ(r.exit_code, 0) << r.output;
	const cv::Mat left = readLeft(out, 0);
	ASSERT_FALSE(left.empty());
	EXPECT_EQ(left.cols, 96);  // the last of the two width overrides
	EXPECT_EQ(left.rows, 120);	// the scene's value, not overridden
	const SimParameters used = loadSimParameters(out + "/sim.ini");
	EXPECT_EQ(used.stereo.width, 96);
	EXPECT_DOUBLE_EQ(used.laser.rate_hz, 30.0);
	EXPECT_DOUBLE_EQ(used.stereo.hfov_deg, test::shippedParameters().stereo.hfov_deg);
}
}  // namespace lsm::sim
