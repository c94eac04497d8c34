// CorrelationStereo on synthetic pairs with known disparity, run for both matchers through the
// DisparityAlgorithm contract: constant shift, occlusion (left-right check), flat region (texture
// filter), low texture (multi-scale fill), bad input.
#include <gtest/gtest.h>

#include <iostream>
#include <map>
#include <stdexcept>

#include "StereoTestData.h"
#include <opencv2/imgproc.hpp>

#include "lsm/core/Trajectory.h"
#include "lsm/stereo/CorrelationStereo.h"
#include "lsm/stereo/StereoRig.h"

namespace lsm::stereo
{
namespace
{
using testdata::roiStats;
using testdata::RoiStats;
using Matcher = CorrelationStereo::Matcher;

constexpr int kW = 400, kH = 300;

/** A 40 px margin keeps the matcher's borders (block, left-edge columns) out of the statistics. */
const cv::Rect kInterior(40, 40, kW - 80, kH - 80);

class CorrelationStereoTest : public ::testing::TestWithParam<Matcher>
{
   protected:
	static CorrelationStereo::Parameters baseParams()
	{
		CorrelationStereo::Parameters p;
		p.num_disparities = 32;
		p.bm_texture_threshold = 0;	 // the tests of lsm's own filters isolate them
		return p;
	}
	cv::Mat run(const CorrelationStereo::Parameters& p, const cv::Mat& left, const cv::Mat& right) const
	{
		CorrelationStereo cs(GetParam(), p);
		cv::Mat d;
		cs.compute(testdata::bgr(left), testdata::bgr(right), d);
		EXPECT_EQ(d.type(), CV_32FC1);
		EXPECT_EQ(d.size(), left.size());
		return d;
	}
};

std::string matcherName(const ::testing::TestParamInfo<Matcher>& i) { return i.param == Matcher::BM ? "BM" : "SGBM"; }
}  // namespace

TEST_P(CorrelationStereoTest, ConstantShiftGivesThatDisparity)
{
	const cv::Mat scene = testdata::randomTexture(kW + 12, kH, 1.0, 40.0, 7);
	const auto pair = testdata::shiftedPair(scene, kW, 12);
	for (const std::string lr : {"none", "fast", "full"})
	{
		auto p = baseParams();
		p.lr_check = lr;
		const auto s = roiStats(run(p, pair.left, pair.right), kInterior, 12.0, 0.5);
		EXPECT_NEAR(s.median, 12.0, 0.25) << lr;
		EXPECT_GT(s.valid, 0.90) << lr;
		EXPECT_GT(s.correct, 0.90) << lr;
	}
}

TEST_P(CorrelationStereoTest, LeftBorderStripIsMatchedOnlyWhenPadded)
{
	const cv::Mat scene = testdata::randomTexture(kW + 12, kH, 1.0, 40.0, 8);
	const auto pair = testdata::shiftedPair(scene, kW, 12);
	auto p = baseParams();
	// Default: OpenCV leaves the first min_disparity + num_disparities (32) columns invalid.
	EXPECT_EQ(roiStats(run(p, pair.left, pair.right), cv::Rect(0, 40, 32, kH - 80), 12.0).valid, 0.0);
	// Padded: column c can hold a disparity d with c - d >= block / 2, so with d = 12 columns from
	// about 15 on are valid and columns < 12, whose match lies outside the right image, are not.
	p.pad_left_border = true;
	const cv::Mat d = run(p, pair.left, pair.right);
	EXPECT_GT(roiStats(d, cv::Rect(20, 40, 20, kH - 80), 12.0, 0.5).correct, 0.90);
	EXPECT_EQ(roiStats(d, cv::Rect(0, 40, 11, kH - 80), 12.0).valid, 0.0);
}

TEST_P(CorrelationStereoTest, LeftRightCheckInvalidatesOccludedBand)
{
	// Background at d = 8, a square at d = 24: in the left image the 16 columns left of the square
	// show background hidden from the right camera by the square.
	const int dBg = 8, dFg = 24;
	const cv::Rect square(200, 100, 100, 100);
	const cv::Mat bg = testdata::randomTexture(kW + dBg, kH, 1.0, 40.0, 11), fg = testdata::randomTexture(kW + dFg, kH, 1.0, 40.0, 12);
	auto pair = testdata::shiftedPair(bg, kW, dBg);
	fg(square).copyTo(pair.left(square));
	fg(square).copyTo(pair.right(square - cv::Point(dFg, 0)));

	const cv::Rect occluded(square.x - (dFg - dBg), square.y + 5, dFg - dBg, square.height - 10);
	const cv::Rect squareInside(square.x + 10, square.y + 10, square.width - 20, square.height - 20);
	auto p = baseParams();
	p.uniqueness_ratio = 0;	 // so that only the left-right check can reject the band
	p.speckle_window_size = 0;
	std::map<std::string, RoiStats> band;
	for (const std::string lr : {"none", "fast", "full"})
	{
		p.lr_check = lr;
		const cv::Mat d = run(p, pair.left, pair.right);
		band[lr] = roiStats(d, occluded, dBg, 1.0);
		EXPECT_GT(roiStats(d, squareInside, dFg, 0.5).correct, 0.9) << lr;
		EXPECT_GT(roiStats(d, cv::Rect(40, 40, 100, kH - 80), dBg, 0.5).correct, 0.9) << lr;
	}
	// StereoBM alone keeps the band; OpenCV 4.6's SGBM always runs its own check (disp12MaxDiff >= 1).
	if (GetParam() == Matcher::BM)
	{
		EXPECT_GT(band["none"].valid, 0.9);
	}
	EXPECT_LT(band["fast"].valid, 0.15);
	EXPECT_LT(band["full"].valid, 0.08);
}

TEST_P(CorrelationStereoTest, TextureFilterInvalidatesFlatRegion)
{
	cv::Mat scene = testdata::randomTexture(kW + 12, kH, 1.0, 40.0, 21);
	const cv::Rect flat(150, 80, 120, 120);	 // in scene coordinates: left image columns 150..269
	scene(flat).setTo(128);
	const auto pair = testdata::shiftedPair(scene, kW, 12);
	auto p = baseParams();
	p.min_texture = 2.0;
	const cv::Mat d = run(p, pair.left, pair.right);
	const int margin = p.blockSize(GetParam()) / 2 + 1;
	const cv::Rect flatInside(flat.x + margin, flat.y + margin, flat.width - 2 * margin, flat.height - 2 * margin);
	EXPECT_EQ(roiStats(d, flatInside, 12.0).valid, 0.0);
	EXPECT_GT(roiStats(d, cv::Rect(40, 40, 100, kH - 80), 12.0, 0.5).correct, 0.9) << "texture elsewhere is kept";
}

TEST_P(CorrelationStereoTest, CorrelationFilterInvalidatesMatchesInIndependentNoise)
{
	// A textured scene shifted by 12 px, except a block where both views hold independent noise of
	// the same strength (a blank sky under sensor noise): the texture filter cannot tell it from
	// texture, but its matches do not correlate; the textured part keeps its disparity.
	const auto pair = testdata::shiftedPair(testdata::randomTexture(kW + 12, kH, 1.5, 25.0, 7), kW, 12);
	cv::Mat left = pair.left.clone(), right = pair.right.clone();
	const cv::Rect noise(150, 80, 120, 120);
	testdata::randomTexture(noise.width, noise.height, 0.0, 4.0, 21).copyTo(left(noise));
	testdata::randomTexture(noise.width, noise.height, 0.0, 4.0, 22).copyTo(right(noise));
	auto p = baseParams();
	const cv::Rect inside(noise.x + 10, noise.y + 10, noise.width - 20, noise.height - 20);
	const cv::Rect textured(60, 220, 280, 40);
	const double off = roiStats(run(p, left, right), inside, 12.0).valid;
	// SGBM carries disparities into the block (BM's own uniqueness test already rejects most).
	if (GetParam() == Matcher::SGBM) { EXPECT_GT(off, 0.05) << "the texture filter alone keeps matches in the noise"; }
	p.min_correlation = 0.3;
	const cv::Mat d = run(p, left, right);
	EXPECT_LT(roiStats(d, inside, 12.0).valid, 0.05) << "without the filter: " << off;
	EXPECT_GT(roiStats(d, textured, 12.0).valid, 0.9);
	EXPECT_GT(roiStats(d, textured, 12.0).correct, 0.9);
}

TEST_P(CorrelationStereoTest, MultiscaleFillsLowTextureHoles)
{
	// Smooth low-contrast texture: its gradient is below min_texture at full resolution and above
	// it at half resolution (twice the gradient per pixel), so only the coarse level matches it.
	const cv::Mat scene = testdata::randomTexture(kW + 12, kH, 5.0, 10.0, 31);
	const auto pair = testdata::shiftedPair(scene, kW, 12);
	auto p = baseParams();
	p.min_texture = 1.0;
	const cv::Mat single = run(p, pair.left, pair.right);
	p.multiscale = true;
	const cv::Mat multi = run(p, pair.left, pair.right);
	const auto s1 = roiStats(single, kInterior, 12.0, 1.0), s2 = roiStats(multi, kInterior, 12.0, 1.0);
	// measured: BM 0.51 -> 0.99, SGBM 0.43 -> 0.88 valid, all of it within 1 px
	EXPECT_LT(s1.valid, 0.6);
	EXPECT_GT(s2.valid, s1.valid + 0.3);
	EXPECT_GT(s2.correct, 0.85);
	// Pixels valid at full resolution are left as they are.
	int changed = 0;
	for (int r = 0; r < kH; ++r)
		for (int c = 0; c < kW; ++c)
			changed += single.at<float>(r, c) >= 0 && multi.at<float>(r, c) != single.at<float>(r, c);
	EXPECT_EQ(changed, 0);
}

TEST_P(CorrelationStereoTest, RejectsBadImages)
{
	CorrelationStereo cs(GetParam(), baseParams());
	cv::Mat d;
	const cv::Mat a(kH, kW, CV_8UC3, cv::Scalar::all(0)), small(kH / 2, kW / 2, CV_8UC3, cv::Scalar::all(0));
	try
	{
		cs.compute(a, small, d);
		FAIL() << "size mismatch accepted";
	}
	catch (const std::invalid_argument& e)
	{
		EXPECT_NE(std::string(e.what()).find("differ in size"), std::string::npos) << e.what();
	}
	EXPECT_THROW(cs.compute(cv::Mat(), a, d), std::invalid_argument);
	EXPECT_THROW(cs.compute(cv::Mat(kH, kW, CV_16UC1), cv::Mat(kH, kW, CV_16UC1), d), std::invalid_argument);
	EXPECT_THROW(cs.compute(cv::Mat(kH, 30, CV_8UC3), cv::Mat(kH, 30, CV_8UC3), d), std::invalid_argument);	// narrower than the range
}

TEST_P(CorrelationStereoTest, MinDepthWidensTheSearchForTheRig)
{
	// A plane 1.5 m away seen by a rig with f * B = 500 px * 0.3 m = 150 px m: disparity 100 px,
	// beyond the configured 64. min_depth_m = 1.1 asks for ceil(150 / 1.1) = 137 -> 138 disparities
	// (0..137), rounded up to 144.
	constexpr int kShift = 100, kWide = 480;
	const cv::Mat scene = testdata::randomTexture(kWide + kShift, kH, 1.0, 40.0, 11);
	const auto pair = testdata::shiftedPair(scene, kWide, kShift);
	StereoRig rig;
	rig.width = kWide, rig.height = kH, rig.fx = rig.fy = 500, rig.cx = kWide / 2.0, rig.cy = kH / 2.0, rig.baseline_m = 0.3;
	auto p = baseParams();
	p.num_disparities = 64;
	const cv::Rect interior(200, 40, kWide - 240, kH - 80);	 // right of the widest search's invalid strip
	{
		CorrelationStereo off(GetParam(), p);  // min_depth_m = 0: the configured search
		off.setRig(rig);
		EXPECT_EQ(off.maxDisparityPx(), 63);
		cv::Mat d;
		off.compute(testdata::bgr(pair.left), testdata::bgr(pair.right), d);
		EXPECT_LT(roiStats(d, interior, kShift, 0.5).correct, 0.05);  // 100 px is outside 0..63
	}
	p.min_depth_m = 1.1;
	CorrelationStereo cs(GetParam(), p);
	EXPECT_EQ(cs.numDisparitiesFor(rig), 144);
	EXPECT_EQ(cs.maxDisparityPx(), 63);  // no rig yet: as configured
	cs.setRig(rig);
	EXPECT_EQ(cs.maxDisparityPx(), 143);
	cv::Mat d;
	cs.compute(testdata::bgr(pair.left), testdata::bgr(pair.right), d);
	const auto s = roiStats(d, interior, kShift, 0.5);
	EXPECT_NEAR(s.median, kShift, 0.25);
	EXPECT_GT(s.correct, 0.90);
	// The configured count is the floor, 256 the ceiling, the image width a limit.
	StereoRig small = rig;
	small.fx = 100, small.baseline_m = 0.1;	// 10 px m: 10 disparities would do
	EXPECT_EQ(cs.numDisparitiesFor(small), 64);
	StereoRig kitti = rig;
	kitti.width = 1241, kitti.fx = 718.856, kitti.baseline_m = 0.537;  // 386 px m: 352 needed
	EXPECT_EQ(cs.numDisparitiesFor(kitti), 256);
	StereoRig narrow = kitti;
	narrow.width = 200;  // 200 - block size, down to 16: at most 176 (BM: 11 px block) / 192 (SGBM: 5)
	EXPECT_EQ(cs.numDisparitiesFor(narrow), GetParam() == Matcher::BM ? 176 : 192);
	cs.setRig(small);  // back to the configured search
	EXPECT_EQ(cs.maxDisparityPx(), 63);
	// Multiscale: the half-resolution level (half the width, same block, half the disparities
	// rounded up to 16) must fit too. 200 px: 176 -> half level 96 + block > 100 px, so 160 (80 + block <= 100).
	p.multiscale = true;
	CorrelationStereo ms(GetParam(), p);
	EXPECT_EQ(ms.numDisparitiesFor(narrow), 160);
	ms.setRig(narrow);
	const auto small_pair = testdata::shiftedPair(testdata::randomTexture(200 + 20, 60, 1.0, 40.0, 5), 200, 20);
	EXPECT_NO_THROW(ms.compute(testdata::bgr(small_pair.left), testdata::bgr(small_pair.right), d));
}

namespace
{
/** A camera 1.0 m above the robot's floor, pitched 30 deg down: every row of a 400 x 300 image
 * (f = 300 px, B = 0.12 m) sees the floor, 2 to 33 px of disparity. */
StereoRig floorRig()
{
	StereoRig rig;
	rig.width = kW, rig.height = kH, rig.fx = rig.fy = 300, rig.cx = (kW - 1) / 2.0, rig.cy = (kH - 1) / 2.0, rig.baseline_m = 0.12;
	rig.T_robot_cam = cameraPoseOnRobot(0.2, 0.0, 1.0, 0.0, 30.0 * M_PI / 180);
	return rig;
}

/** Brute force: the disparity of the floor z = 0 at pixel (u, v), from two points of the pixel's
 * ray mapped into the robot frame (no plane formula). */
double floorDisparity(const StereoRig& rig, double u, double v)
{
	const auto o = rig.T_robot_cam.composePoint(mrpt::math::TPoint3D(0, 0, 0));
	const auto p = rig.T_robot_cam.composePoint(mrpt::math::TPoint3D((u - rig.cx) / rig.fx, (v - rig.cy) / rig.fy, 1.0));
	const double s = -o.z / (p.z - o.z);  // the ray's depth Z where it meets z = 0
	return s > 0 ? rig.fx * rig.baseline_m / s : 0.0;
}
}  // namespace

TEST(CorrelationStereoGroundShift, RowShiftsAreTheFloorsWholeDisparityLessTheMargin)
{
	const StereoRig rig = floorRig();
	const auto shift = CorrelationStereo::groundRowShifts(rig, 6);
	ASSERT_EQ(shift.size(), static_cast<size_t>(kH));
	for (int v = 0; v < kH; ++v)
	{
		double d = 1e9;
		for (int u = 0; u < kW; ++u) d = std::min(d, floorDisparity(rig, u, v));
		EXPECT_NEAR(shift[v], std::max(0.0, d - 6), 1e-9) << "row " << v;
	}
	EXPECT_EQ(shift.front(), 0);   // 2 px of floor: within the margin
	EXPECT_GE(shift.back(), 25);  // 33 px of floor
	// A rig looking up (or without height above its floor) shifts nothing.
	StereoRig up = rig;
	up.T_robot_cam = cameraPoseOnRobot(0.2, 0.0, 1.0, 0.0, -50.0 * M_PI / 180);
	for (double s : CorrelationStereo::groundRowShifts(up, 6)) ASSERT_EQ(s, 0);
	StereoRig flat = rig;
	flat.T_robot_cam = cameraPoseOnRobot(0.2, 0.0, 0.0, 0.0, 30.0 * M_PI / 180);
	for (double s : CorrelationStereo::groundRowShifts(flat, 6)) ASSERT_EQ(s, 0);
}

TEST_P(CorrelationStereoTest, GroundShiftMatchesARenderedFloor)
{
	// The floor of floorRig() rendered: right(v, x) = left(v, x + d(v)), d(v) from floorDisparity.
	const StereoRig rig = floorRig();
	// Weak texture and sensor noise (as lsm-sim renders far asphalt): smoothness, not the data
	// term, then decides, and SGBM's paths from above drag the slanted floor.
	const cv::Mat scene = testdata::randomTexture(kW + 48, kH, 1.2, 6.0, 21);
	cv::Mat mapx(kH, kW, CV_32FC1), mapy(kH, kW, CV_32FC1), truth(kH, kW, CV_32FC1);
	for (int v = 0; v < kH; ++v)
		for (int x = 0; x < kW; ++x)
		{
			const double d = floorDisparity(rig, x, v);
			truth.at<float>(v, x) = static_cast<float>(d);
			mapx.at<float>(v, x) = static_cast<float>(x + d), mapy.at<float>(v, x) = static_cast<float>(v);
		}
	cv::Mat left = scene.colRange(0, kW).clone(), right;
	cv::remap(scene, right, mapx, mapy, cv::INTER_LINEAR, cv::BORDER_REFLECT);
	cv::RNG rng(3);
	for (cv::Mat* m : {&left, &right})
	{
		cv::Mat n(kH, kW, CV_16SC1), img;
		rng.fill(n, cv::RNG::NORMAL, 0.0, 2.0);
		m->convertTo(img, CV_16SC1);
		cv::Mat(img + n).convertTo(*m, CV_8UC1);
	}
	auto p = baseParams();
	p.num_disparities = 48;
	const cv::Rect roi(60, 20, kW - 80, kH - 40);
	auto bias = [&](bool shift, double& correct) {
		p.ground_shift = shift;
		CorrelationStereo cs(GetParam(), p);
		EXPECT_TRUE(cs.rowShifts().empty());  // no rig yet
		cs.setRig(rig);
		EXPECT_EQ(cs.rowShifts().empty(), !shift);
		cv::Mat d;
		cs.compute(testdata::bgr(left), testdata::bgr(right), d);
		double sum = 0;
		int n = 0, good = 0, all = 0;
		for (int v = roi.y; v < roi.y + roi.height; ++v)
			for (int x = roi.x; x < roi.x + roi.width; ++x)
			{
				++all;
				const float e = d.at<float>(v, x);
				if (!(e >= 0)) continue;
				const double err = e - truth.at<float>(v, x);
				sum += err, ++n, good += std::abs(err) <= 0.5;
			}
		correct = static_cast<double>(good) / all;
		return n ? sum / n : 1e9;
	};
	double c0 = 0, c1 = 0;
	const double b0 = bias(false, c0), b1 = bias(true, c1);
	std::cout << "[ floor ] " << (GetParam() == Matcher::BM ? "bm" : "sgbm") << ": bias " << b0 << " px, within 0.5 px " << c0 << "; ground_shift: bias " << b1
			  << " px, within 0.5 px " << c1 << "\n";
	EXPECT_LT(std::abs(b1), 0.1);
	EXPECT_GT(c1, 0.85);
	EXPECT_GE(c1, c0 - 0.02);  // never worse on the floor
}

INSTANTIATE_TEST_SUITE_P(Matchers, CorrelationStereoTest, ::testing::Values(Matcher::BM, Matcher::SGBM), matcherName);

}  // namespace lsm::stereo
