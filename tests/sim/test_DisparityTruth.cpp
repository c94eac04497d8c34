// Rendered ground-truth disparity: occlusion and discontinuity masks on hand-made depth maps
// (counted by hand), the Middlebury scene folder read back by lsm-eval's reader, and lsm-sim's
// gt/disparity/ frames against the floor's analytic disparity.
#include <gtest/gtest.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/poses/CPose3DQuat.h>

#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "../common/TempDirTest.h"
#include "SimAppRunner.h"
#include "lsm/eval/DisparityEvaluation.h"
#include "lsm/sim/DisparityTruth.h"

namespace lsm::sim
{
namespace
{
namespace fs = std::filesystem;
constexpr double kF = 100, kB = 0.12;  // f * B = 12 px m

/** 40 x 3 depth maps: background at 4 m (d = 3 px), a box at 2 m (d = 6 px) on left columns
 * 20..29, so on right columns 14..23; one sky pixel at left (row 1, column 35). */
void boxScene(cv::Mat& left, cv::Mat& right)
{
	left = cv::Mat(3, 40, CV_32FC1, cv::Scalar(4.0f));
	right = left.clone();
	left.colRange(20, 30).setTo(2.0f);
	right.colRange(14, 24).setTo(2.0f);
	left.at<float>(1, 35) = 0.0f;
}

std::vector<int> maskedColumns(const cv::Mat& m, int row)
{
	std::vector<int> cols;
	for (int c = 0; c < m.cols; ++c)
		if (m.at<uint8_t>(row, c) == 255) cols.push_back(c);
	return cols;
}

std::vector<int> range(int a, int b, std::vector<int> except = {})
{
	std::vector<int> v;
	for (int c = a; c <= b; ++c)
		if (std::find(except.begin(), except.end(), c) == except.end()) v.push_back(c);
	return v;
}
}  // namespace

TEST(DisparityTruth, DisparityIsFocalTimesBaselineOverDepth)
{
	cv::Mat l, r;
	boxScene(l, r);
	const DisparityTruth t = disparityTruth(l, r, kF, kB);
	EXPECT_FLOAT_EQ(t.disparity_px.at<float>(0, 5), 3.0f);
	EXPECT_FLOAT_EQ(t.disparity_px.at<float>(0, 25), 6.0f);
	EXPECT_EQ(t.disparity_px.at<float>(1, 35), 0.0f);  // sky
}

TEST(DisparityTruth, OccludedWhereTheRightViewSeesSomethingElseOrNothing)
{
	cv::Mat l, r;
	boxScene(l, r);
	const DisparityTruth t = disparityTruth(l, r, kF, kB, 0.5, 1.0, 1);
	// Row 0: columns 0..2 map outside the right image (c - 3 < 0); background columns 17..19 map
	// onto the box in the right view (right columns 14..16 show the box at 6 px, not 3 px);
	// everything else is seen by both cameras.
	EXPECT_EQ(maskedColumns(t.nonocc, 0), range(3, 39, {17, 18, 19}));
	// Row 1 also loses its sky pixel.
	EXPECT_EQ(maskedColumns(t.nonocc, 1), range(3, 39, {17, 18, 19, 35}));
}

TEST(DisparityTruth, DiscontinuityMaskIsTheDilatedJumpsOnNonOccludedPixels)
{
	cv::Mat l, r;
	boxScene(l, r);
	const DisparityTruth t = disparityTruth(l, r, kF, kB, 0.5, 1.0, 1);
	// Jumps between columns 19|20 and 29|30 (3 px > 1 px), dilated by one pixel: columns 18..21 and
	// 28..31, of which 18 and 19 are occluded. The sky pixel (row 1, column 35) and its four
	// neighbours are jumps too; dilated: columns 33..37 of all three rows, less the sky pixel.
	const std::vector<int> box = {20, 21, 28, 29, 30, 31};
	auto with = [&](std::vector<int> extra) {
		std::vector<int> v = box;
		v.insert(v.end(), extra.begin(), extra.end());
		return v;
	};
	EXPECT_EQ(maskedColumns(t.disc, 0), with({33, 34, 35, 36, 37}));
	EXPECT_EQ(maskedColumns(t.disc, 1), with({33, 34, 36, 37}));
	EXPECT_EQ(maskedColumns(t.disc, 2), with({33, 34, 35, 36, 37}));
}

class DisparityTruthFiles : public lsm::test::TempDirTest
{
};

TEST_F(DisparityTruthFiles, MiddleburyFolderReadsBackWithLsmEval)
{
	cv::Mat l, r;
	boxScene(l, r);
	l.at<float>(2, 8) = 4.1f;  // d = 2.9268... px: exercises the 1/256 px quantization
	const DisparityTruth t = disparityTruth(l, r, kF, kB, 0.5, 1.0, 1);
	const cv::Mat img(3, 40, CV_8UC3, cv::Scalar(10, 20, 30));
	const std::string dir = path("STEREO_000000");
	writeMiddleburyScene(dir, img, img, t);
	const auto s = eval::DisparityEvaluation::loadMiddleburyScene(dir);
	EXPECT_EQ(s.scale, 256.0);
	EXPECT_EQ(s.ndisp, 6);	// the largest disparity, rounded up
	EXPECT_NEAR(s.gt_px.at<float>(0, 25), 6.0f, 1e-6);
	EXPECT_NEAR(s.gt_px.at<float>(2, 8), 12 / 4.1, 0.5 / 256);
	EXPECT_EQ(s.gt_px.at<float>(1, 35), 0.0f);
	EXPECT_EQ(cv::countNonZero(s.nonocc != t.nonocc), 0);
	EXPECT_EQ(cv::countNonZero(s.disc != t.disc), 0);
	EXPECT_EQ(cv::countNonZero(s.all), 3 * 40 - 1);
	EXPECT_EQ(s.left.at<cv::Vec3b>(1, 1), cv::Vec3b(10, 20, 30));
	for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().filename().string().rfind('.', 0), std::string::npos) << "temporary file left: " << e.path();
}

class LsmSimDisparity : public test::SimAppTest
{
};

TEST_F(LsmSimDisparity, EveryNthFrameIsAMiddleburySceneWithTheFloorsAnalyticDisparity)
{
	const std::string scene = test::sceneText("  - {type: ground, rect: [-1, -2, 6, 2], height: 0}\n", "sensors: {stereo: {width: 160, height: 120}}\n",
											  "[-1, -2, 6, 2]");
	const std::string out = path("out");
	const test::RunResult run = runScene(scene, out, "--frames 5 --set ground_truth/disparity_every_n=2");
	ASSERT_EQ(run.exit_code, 0) << run.output;
	EXPECT_NE(run.output.find("3 frames as Middlebury scenes"), std::string::npos) << run.output;
	for (int i = 0; i < 5; ++i)
	{
		char name[32];
		std::snprintf(name, sizeof(name), "STEREO_%06d", i);
		EXPECT_EQ(fs::exists(out + "/gt/disparity/" + name + "/groundtruth.png"), i % 2 == 0) << name;
	}
	// The shipped rig (config/sim.ini): 60 deg field of view, 12 cm baseline, 1.2 m high, pitched
	// 20 deg down. A floor pixel of row v has camera depth z = h / (sin p + (v - cy) / f cos p),
	// whatever its column.
	const double f = 80 / std::tan(M_PI / 6), cy = 59.5, p = 20 * M_PI / 180, h = 1.2;
	const cv::Mat gt = cv::imread(out + "/gt/disparity/STEREO_000002/groundtruth.png", cv::IMREAD_ANYDEPTH);
	ASSERT_EQ(gt.type(), CV_16UC1);
	int checked = 0;
	for (int v = 70; v < 120; v += 7)
		for (int u = 10; u < 160; u += 30)
		{
			const double d = f * 0.12 * (std::sin(p) + (v - cy) / f * std::cos(p)) / h;
			EXPECT_NEAR(gt.at<uint16_t>(v, u) / 256.0, d, 2e-3) << "pixel (" << u << ", " << v << ")";
			++checked;
		}
	EXPECT_EQ(checked, 40);
	const auto s = eval::DisparityEvaluation::loadMiddleburyScene(out + "/gt/disparity/STEREO_000002");
	EXPECT_GT(cv::countNonZero(s.nonocc), cv::countNonZero(s.all) / 2);
	EXPECT_EQ(cv::countNonZero(s.nonocc & ~s.all), 0);
	// Its rig.txt: the same rig, the left camera 1.2 m up with its optical axis 20 deg below the
	// robot's x axis (the point 1 m along it: x + cos p, z - sin p).
	ASSERT_TRUE(s.has_rig);
	EXPECT_NEAR(s.rig_intrinsics[0], f, 1e-6);
	EXPECT_NEAR(s.rig_intrinsics[3], cy, 1e-9);
	EXPECT_NEAR(s.rig_intrinsics[4], 0.12, 1e-9);
	const double* q = s.rig_pose;
	const mrpt::poses::CPose3DQuat cam(q[0], q[1], q[2], mrpt::math::CQuaternionDouble(q[3], q[4], q[5], q[6]));
	const auto axis = mrpt::poses::CPose3D(cam).composePoint(mrpt::math::TPoint3D(0, 0, 1));
	EXPECT_NEAR(q[2], h, 1e-9);
	EXPECT_NEAR(axis.x - q[0], std::cos(p), 1e-6);
	EXPECT_NEAR(q[2] - axis.z, std::sin(p), 1e-6);
}
}  // namespace lsm::sim
