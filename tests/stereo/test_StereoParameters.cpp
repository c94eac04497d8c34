// CorrelationStereo::Parameters and the disparity-algorithm factory: .ini loading, errors naming
// section and key, save/load round trip.
#include "../common/ConfigErrorOf.h"
#include <gtest/gtest.h>
#include <mrpt/config/CConfigFileMemory.h>

#include <algorithm>

#include "lsm/core/Params.h"
#include "lsm/stereo/CorrelationStereo.h"
#include "lsm/stereo/DisparityAlgorithm.h"

namespace lsm::stereo
{
namespace
{
mrpt::config::CConfigFileMemory ini(const std::string& text) { return mrpt::config::CConfigFileMemory(text); }

using lsm::test::configErrorOf;
using lsm::test::contains;

void load(const std::string& text)
{
	CorrelationStereo::Parameters p;
	p.loadFromConfigFile(ini(text), "stereo_cs");
}
}  // namespace

TEST(CorrelationStereoParameters, LoadsKeysAndKeepsDefaultsOfAbsentOnes)
{
	CorrelationStereo::Parameters p;
	p.loadFromConfigFile(ini("[stereo_cs]\nmethod = sgbm\nnum_disparities = 96\nmin_depth_m = 1.5\nlr_check = fast\nsgbm_mode = sgbm\nmultiscale = true\n"), "stereo_cs");
	EXPECT_EQ(p.num_disparities, 96);
	EXPECT_DOUBLE_EQ(p.min_depth_m, 1.5);
	EXPECT_EQ(p.lr_check, "fast");
	EXPECT_EQ(p.sgbm_mode, "sgbm");
	EXPECT_TRUE(p.multiscale);
	EXPECT_EQ(p.sgbm_block_size, CorrelationStereo::Parameters().sgbm_block_size);
}

TEST(CorrelationStereoParameters, BadValuesNameSectionAndKey)
{
	EXPECT_TRUE(contains(configErrorOf([] { load("[stereo_cs]\nnum_disparites = 64\n"); }), "[stereo_cs] num_disparites: unknown key"));
	EXPECT_TRUE(contains(configErrorOf([] { load("[stereo_cs]\nnum_disparities = 50\n"); }), "[stereo_cs] num_disparities: value 50 must be a multiple of 16"));
	EXPECT_TRUE(contains(configErrorOf([] { load("[stereo_cs]\nnum_disparities = 512\n"); }), "[stereo_cs] num_disparities"));
	EXPECT_TRUE(contains(configErrorOf([] { load("[stereo_cs]\nsgbm_block_size = 4\n"); }), "[stereo_cs] sgbm_block_size: value 4 must be odd"));
	EXPECT_TRUE(contains(configErrorOf([] { load("[stereo_cs]\nlr_check = maybe\n"); }), "[stereo_cs] lr_check: 'maybe' is not one of none | fast | full"));
	EXPECT_TRUE(contains(configErrorOf([] { load("[stereo_cs]\nsgbm_mode = 5way\n"); }), "[stereo_cs] sgbm_mode"));
	EXPECT_TRUE(contains(configErrorOf([] { load("[stereo_cs]\nsgbm_p1 = 2000\nsgbm_p2 = 1000\n"); }), "[stereo_cs] sgbm_p2"));
	EXPECT_TRUE(contains(configErrorOf([] { load("[stereo_cs]\nmin_texture = -1\n"); }), "[stereo_cs] min_texture"));
	EXPECT_TRUE(contains(configErrorOf([] { load("[stereo_cs]\nmin_depth_m = -0.5\n"); }), "[stereo_cs] min_depth_m"));
	EXPECT_TRUE(contains(configErrorOf([] { load("[stereo_cs]\nmultiscale = sometimes\n"); }), "[stereo_cs] multiscale"));
}

TEST(CorrelationStereoParameters, SaveLoadRoundTrip)
{
	CorrelationStereo::Parameters p;
	p.num_disparities = 128;
	p.lr_max_diff_px = 2.5;
	p.sgbm_mode = "hh";
	p.sgbm_use_color = true;
	p.bm_block_size = 15;
	mrpt::config::CConfigFileMemory saved;
	p.saveToConfigFile(saved, "stereo_cs");
	// Through the text, as a saved .ini file is read back (MRPT pads key names in memory).
	const mrpt::config::CConfigFileMemory cfg(saved.getContent());
	CorrelationStereo::Parameters q;
	q.loadFromConfigFile(cfg, "stereo_cs");	 // also proves every saved key is a known key
	EXPECT_EQ(q.num_disparities, 128);
	EXPECT_DOUBLE_EQ(q.lr_max_diff_px, 2.5);
	EXPECT_EQ(q.sgbm_mode, "hh");
	EXPECT_TRUE(q.sgbm_use_color);
	EXPECT_EQ(q.bm_block_size, 15);
}

TEST(CorrelationStereoParameters, HalfResolutionLevel)
{
	CorrelationStereo::Parameters p;
	p.num_disparities = 80;
	p.min_disparity = 6;
	p.multiscale = true;
	const auto h = p.halfResolution();
	EXPECT_EQ(h.num_disparities, 48);  // 40 rounded up to a multiple of 16
	EXPECT_EQ(h.min_disparity, 3);
	EXPECT_FALSE(h.multiscale);
	EXPECT_EQ(h.sgbm_block_size, p.sgbm_block_size);
}

TEST(DisparityAlgorithmFactory, CreatesBuiltInMethods)
{
	const auto cfg = ini("[stereo_cs]\nnum_disparities = 32\n");
	const auto bm = createDisparityAlgorithm("bm", cfg, "stereo_cs");
	const auto sgbm = createDisparityAlgorithm("sgbm", cfg, "stereo_cs");
	EXPECT_EQ(bm->name(), "bm");
	EXPECT_EQ(sgbm->name(), "sgbm");
	EXPECT_DOUBLE_EQ(sgbm->maxDisparityPx(), 31.0);
	const auto names = disparityAlgorithmNames();
	EXPECT_NE(std::find(names.begin(), names.end(), "bm"), names.end());
	EXPECT_NE(std::find(names.begin(), names.end(), "sgbm"), names.end());
	// The method named by the section's own key.
	EXPECT_EQ(createDisparityAlgorithm(ini("[s]\nmethod = bm\n"), "s")->name(), "bm");
}

TEST(DisparityAlgorithmFactory, UnknownOrConflictingMethodNamesTheKey)
{
	const auto cfg = ini("[stereo_cs]\nnum_disparities = 32\n");
	const std::string unknown = configErrorOf([&] { createDisparityAlgorithm("census", cfg, "stereo_cs"); });
	EXPECT_TRUE(contains(unknown, "[stereo_cs] method: unknown disparity method 'census' (known: ")) << unknown;
	EXPECT_TRUE(contains(unknown, "bm") && contains(unknown, "sgbm")) << unknown;
	EXPECT_TRUE(contains(configErrorOf([] { createDisparityAlgorithm(ini("[s]\nmethod = bm\n"), "s2"); }), "[s2] method: missing"));
	EXPECT_TRUE(contains(configErrorOf([] { createDisparityAlgorithm("sgbm", ini("[s]\nmethod = bm\n"), "s"); }), "[s] method"));
	// The method's own keys are validated too.
	EXPECT_TRUE(contains(configErrorOf([] { createDisparityAlgorithm("bm", ini("[s]\nbm_block_size = 4\n"), "s"); }), "[s] bm_block_size"));
}

TEST(DisparityAlgorithmFactory, RegisteredMethodIsCreated)
{
	struct Constant : DisparityAlgorithm
	{
		void compute(const cv::Mat& l, const cv::Mat&, cv::Mat& d) override { d = cv::Mat(l.size(), CV_32FC1, cv::Scalar(3.f)); }
		std::string name() const override { return "constant"; }
		double maxDisparityPx() const override { return 3; }
	};
	registerDisparityAlgorithm("constant", [](const auto&, const auto&) { return std::make_unique<Constant>(); });
	auto algo = createDisparityAlgorithm("constant", ini(""), "any");
	cv::Mat d;
	algo->compute(cv::Mat(4, 4, CV_8UC3), cv::Mat(4, 4, CV_8UC3), d);
	EXPECT_FLOAT_EQ(d.at<float>(2, 2), 3.f);
}

}  // namespace lsm::stereo
