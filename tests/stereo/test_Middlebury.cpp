// Regression on the Middlebury v2 scenes (/work/shared/data/middlebury_v2): nonocc bad-pixel rate
// at 1 px (pixels without an estimate count as bad). Parameters: the defaults, except the scene's
// disparity range, min_texture = 0 (the images are noise-free; the default threshold is set for
// camera noise) and pad_left_border = true (the benchmark scores the leftmost columns). Bounds are
// a little above the rates measured when they were set (printed by the test); a rise above them
// is a regression.
#include <gtest/gtest.h>

#include <cstdio>
#include <ostream>

#include "StereoTestData.h"
#include "lsm/stereo/CorrelationStereo.h"

namespace lsm::stereo
{
namespace
{
struct Case
{
	const char* scene;
	CorrelationStereo::Matcher matcher;
	double max_bad_percent;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.scene << (c.matcher == CorrelationStereo::Matcher::BM ? " BM" : " SGBM") << " < " << c.max_bad_percent << " %"; }

std::string caseName(const ::testing::TestParamInfo<Case>& i)
{
	return std::string(i.param.scene) + (i.param.matcher == CorrelationStereo::Matcher::BM ? "_BM" : "_SGBM");
}

class Middlebury : public ::testing::TestWithParam<Case>
{
};
}  // namespace

TEST_P(Middlebury, BadPixelRateBelowBound)
{
	const Case& c = GetParam();
	const auto scene = testdata::loadMiddlebury(std::string(LSM_SHARED_DIR) + "/data/middlebury_v2/" + c.scene);
	CorrelationStereo::Parameters p;
	p.num_disparities = (scene.ndisp + 15) / 16 * 16;
	p.min_texture = 0;
	p.pad_left_border = true;
	CorrelationStereo cs(c.matcher, p);
	cv::Mat d;
	cs.compute(scene.left, scene.right, d);
	const double bad = testdata::badPixelRate(d, scene);
	std::printf("[ measured ] %s %s: nonocc bad pixels (1 px) = %.2f %%\n", c.scene, cs.name().c_str(), bad);
	RecordProperty("bad_percent", std::to_string(bad));
	EXPECT_LT(bad, c.max_bad_percent);
}

// Measured (OpenCV 4.6): BM 11.51 / 8.90 / 19.95 / 13.52 %, SGBM 5.42 / 2.15 / 9.86 / 6.99 %
// (tsukuba / venus / teddy / cones).
INSTANTIATE_TEST_SUITE_P(Scenes, Middlebury,
						 ::testing::Values(Case{"tsukuba", CorrelationStereo::Matcher::BM, 12.5}, Case{"tsukuba", CorrelationStereo::Matcher::SGBM, 6.5},
										   Case{"venus", CorrelationStereo::Matcher::BM, 10.0}, Case{"venus", CorrelationStereo::Matcher::SGBM, 3.0},
										   Case{"teddy", CorrelationStereo::Matcher::BM, 21.0}, Case{"teddy", CorrelationStereo::Matcher::SGBM, 11.0},
										   Case{"cones", CorrelationStereo::Matcher::BM, 14.5}, Case{"cones", CorrelationStereo::Matcher::SGBM, 8.0}),
						 caseName);

}  // namespace lsm::stereo
