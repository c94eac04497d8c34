// Segmentation stereo (plane_model = disparity) on the Middlebury v2 scenes: nonocc bad-pixel rate
// at 1 px (no estimate = bad), beside the SGBM it starts from. Parameters: one Middlebury set for
// all scenes (the accuracy settings of config/stereo-ss.ini's comments: no label pruning, full
// sampling); CS as in test_Middlebury.cpp plus uniqueness_ratio = 20; the scene's ndisp only sets
// the disparity range. Bounds a little above the measured rates (printed).
#include <gtest/gtest.h>

#include <cstdio>

#include "StereoTestData.h"
#include "lsm/stereo/CorrelationStereo.h"
#include "lsm/stereo/SegmentationStereo.h"

namespace lsm::stereo
{
namespace
{
struct Case
{
	const char* scene;
	double max_bad_percent;
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.scene << " < " << c.max_bad_percent << " %"; }
class MiddleburySS : public ::testing::TestWithParam<Case>
{
};
}  // namespace

/** The Middlebury settings of SS (also in /work/notes/ss-readme.md). */
SegmentationStereo::Parameters middleburyParameters()
{
	SegmentationStereo::Parameters p;
	p.plane_model = "disparity";
	p.seg_k = 60;
	p.seg_min_size = 20;
	p.fit_inlier_px = 0.5;
	p.fit_max_samples = 400;
	p.fit_ransac_iterations = 24;
	p.support_step_px = 4;
	p.cost_sample_step = 1;
	p.label_rings = 0;	// every plane for every segment (the paper's energy)
	p.max_expansion_cycles = 3;
	p.refine_band_px = 1;  // step (vii): 4.00 / 0.45 / 6.21 / 4.27 % without
	return p;
}

TEST_P(MiddleburySS, BadPixelRateBelowBound)
{
	const Case& c = GetParam();
	const auto scene = testdata::loadMiddlebury(std::string(LSM_SHARED_DIR) + "/data/middlebury_v2/" + c.scene);
	CorrelationStereo::Parameters cp;
	cp.num_disparities = (scene.ndisp + 15) / 16 * 16;
	cp.min_texture = 0;
	cp.pad_left_border = true;
	cp.uniqueness_ratio = 20;
	SegmentationStereo ss(middleburyParameters(), std::make_unique<CorrelationStereo>(CorrelationStereo::Matcher::SGBM, cp));
	cv::Mat d;
	ss.compute(scene.left, scene.right, d);
	const double bad = testdata::badPixelRate(d, scene), bad_cs = testdata::badPixelRate(ss.initialDisparity(), scene);
	std::printf("[ measured ] %s: SS nonocc bad pixels (1 px) = %.2f %% (its SGBM start: %.2f %%)\n", c.scene, bad, bad_cs);
	EXPECT_LT(bad, c.max_bad_percent);
	EXPECT_LT(bad, bad_cs);
}

// Measured: 3.26 / 0.36 / 6.04 / 3.72 % (SGBM start 5.80 / 2.15 / 10.27 / 7.38 %); SGM published 3.26 / 1.00 / 6.02 / 3.06 %.
INSTANTIATE_TEST_SUITE_P(Scenes, MiddleburySS, ::testing::Values(Case{"tsukuba", 3.6}, Case{"venus", 0.55}, Case{"teddy", 6.5}, Case{"cones", 4.1}),
						 [](const ::testing::TestParamInfo<Case>& i) { return std::string(i.param.scene); });

}  // namespace lsm::stereo
