// Disparity evaluation: bad pixels and KITTI D1 on hand-made images with hand-computed rates,
// the file formats, `lsm-eval disparity` in process, bad inputs, and a Middlebury regression run.
#include <gtest/gtest.h>
#include <mrpt/config/CConfigFileMemory.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "../common/TempDirTest.h"
#include "lsm/core/FileUtils.h"
#include "lsm/eval/DisparityEvaluation.h"
#include "lsm/eval/EvalApp.h"
#include "lsm/stereo/DisparityAlgorithm.h"
#include "lsm/stereo/StereoRig.h"

namespace lsm::eval
{
namespace
{
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

cv::Mat mat(int rows, int cols, std::initializer_list<float> v)
{
	cv::Mat m(rows, cols, CV_32FC1);
	std::copy(v.begin(), v.end(), m.ptr<float>());
	return m;
}

cv::Mat mask(std::initializer_list<uint8_t> v)
{
	cv::Mat m(4, 4, CV_8UC1);
	std::copy(v.begin(), v.end(), m.ptr<uint8_t>());
	return m;
}

// Ground truth (0 = unknown) and estimate (-1 / NaN = none). Per pixel |err| and verdict at 1 px:
//   row 0: .5 ok, 1.5 bad, 0 ok, missing        row 1: 0 ok, (unknown), 1.0 ok (not > 1), 1.1 bad
//   row 2: missing, 0 ok, 1.5 bad, .8 ok        row 3: 0 ok, 1 ok, (unknown), .5 ok
// All pixels: 14 evaluated, 5 bad, 2 missing, |err| sum 7.9 over 12 estimates.
const cv::Mat& handGt()
{
	static const cv::Mat m = mat(4, 4, {1, 2, 3, 4, 5, 0, 2, 2, 3, 3, 3, 3, 10, 10, 0, 8});
	return m;
}
const cv::Mat& handEstimate()
{
	static const cv::Mat m = mat(4, 4, {1.5f, 3.5f, 3, -1, 5, 7, 3, 0.9f, kNaN, 3, 4.5f, 2.2f, 10, 9, 5, 8.5f});
	return m;
}
// nonocc: rows 0-1 (7 evaluated, bad (0,1) (0,3) (1,3)); disc: column 0 white, grey 128 elsewhere
// (4 evaluated, bad (2,0)).
const cv::Mat& handNonocc()
{
	static const cv::Mat m = mask({255, 255, 255, 255, 255, 255, 255, 255, 0, 0, 0, 0, 0, 0, 0, 0});
	return m;
}
const cv::Mat& handDisc()
{
	static const cv::Mat m = mask({255, 128, 128, 128, 255, 128, 128, 128, 255, 128, 128, 128, 255, 128, 128, 128});
	return m;
}
}  // namespace

TEST(DisparityEvaluation, BadPixelsOnHandMadeImages)
{
	DisparityEvaluation e;
	const DisparityScore all = e.scoreBadPixels(handEstimate(), handGt());
	EXPECT_EQ(all.evaluated, 14u);
	EXPECT_EQ(all.bad, 5u);
	EXPECT_EQ(all.missing, 2u);
	EXPECT_NEAR(all.badPercent(), 100.0 * 5 / 14, 1e-9);
	EXPECT_NEAR(all.meanAbsErrorPx(), 7.9 / 12, 1e-6);
	EXPECT_NEAR(all.coveragePercent(), 100.0 * 12 / 14, 1e-9);
	// signed errors (estimate - truth), row by row: +.5 +1.5 0 | 0 +1 -1.1 | 0 +1.5 -.8 | 0 -1 +.5
	EXPECT_NEAR(all.meanSignedErrorPx(), 2.1 / 12, 1e-6);

	const DisparityScore nonocc = e.scoreBadPixels(handEstimate(), handGt(), handNonocc());
	EXPECT_EQ(nonocc.evaluated, 7u);
	EXPECT_EQ(nonocc.bad, 3u);
	EXPECT_EQ(nonocc.missing, 1u);
	EXPECT_NEAR(nonocc.meanAbsErrorPx(), (0.5 + 1.5 + 0 + 0 + 1.0 + 1.1) / 6, 1e-6);
	EXPECT_NEAR(nonocc.meanSignedErrorPx(), (0.5 + 1.5 + 0 + 0 + 1.0 - 1.1) / 6, 1e-6);

	const DisparityScore disc = e.scoreBadPixels(handEstimate(), handGt(), handDisc());
	EXPECT_EQ(disc.evaluated, 4u);	// grey 128 is not evaluated
	EXPECT_EQ(disc.bad, 1u);
	EXPECT_NEAR(disc.badPercent(), 25.0, 1e-9);

	e.params.bad_threshold_px = 0.5;  // now 1.0, 0.8 and the two 1-px errors are bad too; 0.5 is not
	EXPECT_EQ(e.scoreBadPixels(handEstimate(), handGt()).bad, 8u);
}

TEST(DisparityEvaluation, KittiD1NeedsBothThreePixelsAndFivePercent)
{
	// |err|: 2.9 (ok: <= 3 px), 3.5 of 10 (bad), 4 of 100 (ok: < 5 %), 6 of 100 (bad),
	//        3.5 of 40 (bad), unknown gt, missing (bad), 3.5 of 80 (ok: < 4 px = 5 %)
	const cv::Mat gt = mat(2, 4, {10, 10, 100, 100, 40, 0, 20, 80});
	const cv::Mat est = mat(2, 4, {12.9f, 13.5f, 104, 106, 43.5f, 7, -1, 76.5f});
	const DisparityEvaluation e;
	const DisparityScore d1 = e.scoreD1(est, gt);
	EXPECT_EQ(d1.evaluated, 7u);
	EXPECT_EQ(d1.bad, 4u);
	EXPECT_EQ(d1.missing, 1u);
	EXPECT_NEAR(d1.badPercent(), 100.0 * 4 / 7, 1e-9);
	// noc: the pixel with error 6 of 100 is occluded (unknown in disp_noc).
	const cv::Mat noc = mat(2, 4, {10, 10, 100, 0, 40, 0, 20, 80});
	const KittiScores k = e.scoreKitti(est, gt, noc);
	EXPECT_EQ(k.all.bad, 4u);
	EXPECT_EQ(k.noc.evaluated, 6u);
	EXPECT_EQ(k.noc.bad, 3u);
	EXPECT_EQ(e.scoreKitti(est, gt, cv::Mat()).noc.evaluated, 0u);
}

TEST(DisparityEvaluation, SizeMismatchIsAnError)
{
	const DisparityEvaluation e;
	EXPECT_THROW(e.scoreBadPixels(cv::Mat(3, 4, CV_32FC1, 1.0f), handGt()), std::invalid_argument);
	EXPECT_THROW(e.scoreBadPixels(handEstimate(), handGt(), cv::Mat(4, 3, CV_8UC1, 255)), std::invalid_argument);
	EXPECT_THROW(e.scoreD1(cv::Mat(4, 4, CV_64FC1, 1.0), handGt()), std::invalid_argument);
}

TEST(DisparityEvaluation, SceneConfigSetsTheScenesRangeAndOverrides)
{
	mrpt::config::CConfigFileMemory ini("[ss]\nnum_disparities = 64\n[cs]\nnum_disparities = 64\nx = 1\n[other]\ny = 2\n");
	const auto cfg = DisparityEvaluation::sceneConfig(ini, "ss", 19, {{"z", "5"}, {"cs/x", "7"}});
	EXPECT_EQ(cfg->read_int("ss", "num_disparities", 0), 32);  // 19 rounded up to 16s
	EXPECT_EQ(cfg->read_int("cs", "num_disparities", 0), 32);
	EXPECT_EQ(cfg->read_int("ss", "z", 0), 5);
	EXPECT_EQ(cfg->read_int("cs", "x", 0), 7);
	EXPECT_EQ(cfg->read_int("other", "y", 0), 2);
	EXPECT_FALSE(cfg->keyExists("other", "num_disparities"));
	EXPECT_EQ(DisparityEvaluation::sceneConfig(ini, "ss", 0)->read_int("ss", "num_disparities", 0), 64);
	// A misspelt section is an error (it used to be written and never read).
	try
	{
		DisparityEvaluation::sceneConfig(ini, "ss", 0, {{"cz/x", "7"}});
		FAIL() << "unknown section accepted";
	}
	catch (const std::runtime_error& e)
	{
		EXPECT_NE(std::string(e.what()).find("no section [cz]"), std::string::npos) << e.what();
	}
}

class DisparityFiles : public test::TempDirTest
{
   protected:
	/** A 4x4 Middlebury scene of the hand-made images: scale 2 (gt PNG = 2 d), all = every pixel. */
	std::string writeScene(const std::string& name, const std::string& info = "2\n16\n")
	{
		const std::string dir = path(name);
		std::filesystem::create_directories(dir);
		cv::Mat gt8;
		handGt().convertTo(gt8, CV_8U, 2.0);
		cv::imwrite(dir + "/groundtruth.png", gt8);
		cv::imwrite(dir + "/nonocc.png", handNonocc());
		cv::imwrite(dir + "/all.png", cv::Mat(4, 4, CV_8UC1, 255));
		cv::imwrite(dir + "/disc.png", handDisc());
		cv::Mat grey(4, 4, CV_8UC3, cv::Scalar(90, 90, 90));
		cv::imwrite(dir + "/imL.png", grey);
		cv::imwrite(dir + "/imR.png", grey);
		writeText(name + "/info.txt", info);
		return dir;
	}
	/** Runs `lsm-eval disparity ARGS` in process; returns the report text. */
	static std::string runEval(std::vector<std::string> args)
	{
		args.insert(args.begin(), {"lsm-eval", "disparity"});
		std::vector<const char*> argv;
		for (const auto& a : args) argv.push_back(a.c_str());
		std::ostringstream out;
		EvalApp app(out);
		if (app.initialize(static_cast<int>(argv.size()), argv.data())) app.run();
		return out.str();
	}
	static std::string errorOf(const std::vector<std::string>& args)
	{
		try
		{
			runEval(args);
		}
		catch (const std::exception& e)
		{
			return e.what();
		}
		return "";
	}
};

TEST_F(DisparityFiles, SixteenBitPngRoundTripKeepsInvalidAndZero)
{
	const cv::Mat d = mat(1, 5, {0.0f, 2.5f, -1.0f, kNaN, 100.0f + 3.0f / 256});
	DisparityEvaluation::writeDisparityPng(path("d.png"), d);
	const cv::Mat raw = cv::imread(path("d.png"), cv::IMREAD_UNCHANGED);
	ASSERT_EQ(raw.type(), CV_16UC1);
	EXPECT_EQ(raw.at<uint16_t>(0, 0), 1);  // valid 0 stays valid (1/256 px)
	EXPECT_EQ(raw.at<uint16_t>(0, 1), 640);
	EXPECT_EQ(raw.at<uint16_t>(0, 2), 0);
	EXPECT_EQ(raw.at<uint16_t>(0, 3), 0);
	EXPECT_EQ(raw.at<uint16_t>(0, 4), 25603);
	const cv::Mat back = DisparityEvaluation::readDisparity(path("d.png"));
	EXPECT_FLOAT_EQ(back.at<float>(0, 1), 2.5f);
	EXPECT_FLOAT_EQ(back.at<float>(0, 2), -1.0f);
	EXPECT_FLOAT_EQ(back.at<float>(0, 4), 100.0f + 3.0f / 256);
	// The same file is a KITTI ground truth: 0 = unknown.
	EXPECT_FLOAT_EQ(DisparityEvaluation::readKittiGroundTruth(path("d.png")).at<float>(0, 2), 0.0f);
}

TEST_F(DisparityFiles, PfmIsReadBottomUpWithInfinityInvalid)
{
	// Little-endian grey PFM, 2x2, rows stored bottom to top.
	const float rows[4] = {3.0f, std::numeric_limits<float>::infinity(), 1.0f, 2.0f};
	std::string text = "Pf\n2 2\n-1.0\n";
	text.append(reinterpret_cast<const char*>(rows), sizeof(rows));
	writeText("d.pfm", text);
	const cv::Mat d = DisparityEvaluation::readDisparity(path("d.pfm"));
	EXPECT_FLOAT_EQ(d.at<float>(0, 0), 1.0f);
	EXPECT_FLOAT_EQ(d.at<float>(0, 1), 2.0f);
	EXPECT_FLOAT_EQ(d.at<float>(1, 0), 3.0f);
	EXPECT_FLOAT_EQ(d.at<float>(1, 1), -1.0f);
}

TEST_F(DisparityFiles, MiddleburyCommandOnAHandMadeScene)
{
	const std::string scene = writeScene("hand");
	DisparityEvaluation::writeDisparityPng(path("est.png"), handEstimate());
	const std::string report = runEval({"--middlebury", scene, "--estimate", path("est.png"), "--json", path("out.json")});
	EXPECT_NE(report.find("hand"), std::string::npos) << report;
	const auto j = nlohmann::json::parse(readTextFile(path("out.json")));
	ASSERT_EQ(j["scenes"].size(), 1u);
	const auto& s = j["scenes"][0];
	EXPECT_TRUE(s["time_ms"].is_null());
	EXPECT_NEAR(s["all"]["bad_percent"].get<double>(), 100.0 * 5 / 14, 1e-9);
	EXPECT_NEAR(s["nonocc"]["bad_percent"].get<double>(), 100.0 * 3 / 7, 1e-9);
	EXPECT_NEAR(s["disc"]["bad_percent"].get<double>(), 25.0, 1e-9);
	EXPECT_NEAR(s["all"]["coverage_percent"].get<double>(), 100.0 * 12 / 14, 1e-9);
	// 0.9 and 2.2 are stored as 230/256 and 563/256: the 1/256 rounding moves the sum by < 0.01.
	EXPECT_NEAR(s["all"]["mae_px"].get<double>(), 7.9 / 12, 0.01 / 12);
	EXPECT_NEAR(s["all"]["bias_px"].get<double>(), 2.1 / 12, 0.01 / 12);
}

/** A registered method of the test: every pixel gets `value_px` of its section. */
class ConstantDisparity : public stereo::DisparityAlgorithm
{
   public:
	explicit ConstantDisparity(float v) : v_(v) {}
	void compute(const cv::Mat& left, const cv::Mat&, cv::Mat& d) override { d = cv::Mat(left.size(), CV_32FC1, v_); }
	std::string name() const override { return "test_constant"; }
	double maxDisparityPx() const override { return v_; }

   private:
	float v_;
};

TEST_F(DisparityFiles, MatcherRunOnAFolderOfScenesUsesAnyRegisteredMethod)
{
	stereo::registerDisparityAlgorithm("test_constant", [](const mrpt::config::CConfigFileBase& cfg, const std::string& section) {
		return std::make_unique<ConstantDisparity>(static_cast<float>(cfg.read_double(section, "value_px", 0)));
	});
	writeScene("scenes/a");
	writeScene("scenes/b");
	// Section by the default rule: [stereo_<method>] before [stereo_cs].
	writeText("stereo.ini", "[stereo_cs]\nmethod = bm\n[stereo_test_constant]\nvalue_px = 3\n");
	runEval({"--middlebury", path("scenes"), "--method", "test_constant", "--config", path("stereo.ini"), "--json", path("r.json"), "--save-disparity",
			 path("out"), "--repeat", "3"});
	const auto j = nlohmann::json::parse(readTextFile(path("r.json")));
	ASSERT_EQ(j["scenes"].size(), 2u);
	EXPECT_EQ(j["scenes"][0]["scene"], "a");
	EXPECT_EQ(j["section"], "stereo_test_constant");
	EXPECT_GE(j["scenes"][1]["time_ms"].get<double>(), 0.0);
	// 3 px everywhere vs the hand-made truth: |err| 2 1 0 1 / 2 - 1 1 / 0 0 0 0 / 7 7 - 5:
	// 5 of 14 bad (> 1 px), |err| sum 27; nonocc (rows 0-1): 2 of 7.
	const auto& a = j["scenes"][0];
	EXPECT_NEAR(a["all"]["bad_percent"].get<double>(), 100.0 * 5 / 14, 1e-9);
	EXPECT_NEAR(a["all"]["mae_px"].get<double>(), 27.0 / 14, 1e-9);
	EXPECT_NEAR(a["all"]["coverage_percent"].get<double>(), 100.0, 1e-9);
	EXPECT_NEAR(a["nonocc"]["bad_percent"].get<double>(), 100.0 * 2 / 7, 1e-9);
	EXPECT_NEAR(j["mean"]["nonocc_bad_percent"].get<double>(), 100.0 * 2 / 7, 1e-9);
	EXPECT_FLOAT_EQ(DisparityEvaluation::readDisparity(path("out/b.png")).at<float>(2, 2), 3.0f);
}

/** Returns, as its constant disparity, the rig's floor disparity scale fx * B / height (0 without rig). */
class RigEcho : public stereo::DisparityAlgorithm
{
   public:
	void compute(const cv::Mat& left, const cv::Mat&, cv::Mat& d) override { d = cv::Mat(left.size(), CV_32FC1, v_); }
	std::string name() const override { return "test_rig_echo"; }
	double maxDisparityPx() const override { return 64; }
	void setRig(const stereo::StereoRig& rig) override { v_ = static_cast<float>(rig.fx * rig.baseline_m / rig.T_robot_cam.z()); }

   private:
	float v_ = 0;
};

TEST_F(DisparityFiles, ASceneRigFileReachesTheMethod)
{
	stereo::registerDisparityAlgorithm("test_rig_echo", [](const mrpt::config::CConfigFileBase&, const std::string&) { return std::make_unique<RigEcho>(); });
	writeText("echo.ini", "[stereo_test_rig_echo]\n");
	const std::string plain = writeScene("plain"), rigged = writeScene("rigged");
	// fx 100 px, B 0.12 m, camera 1.2 m up (quaternion of no rotation): 100 * 0.12 / 1.2 = 10 px.
	writeText("rigged/rig.txt", "# fx fy cx cy B / x y z qw qx qy qz\n100 100 1.5 1.5 0.12\n0.1 0 1.2 1 0 0 0\n");
	const auto s = DisparityEvaluation::loadMiddleburyScene(rigged);
	ASSERT_TRUE(s.has_rig);
	EXPECT_DOUBLE_EQ(s.rig_intrinsics[0], 100.0);
	EXPECT_DOUBLE_EQ(s.rig_intrinsics[4], 0.12);
	EXPECT_DOUBLE_EQ(s.rig_pose[2], 1.2);
	EXPECT_FALSE(DisparityEvaluation::loadMiddleburyScene(plain).has_rig);
	auto estimateOf = [&](const std::string& dir) {
		runEval({"--middlebury", dir, "--method", "test_rig_echo", "--config", path("echo.ini"), "--save-disparity", path("out")});
		return DisparityEvaluation::readDisparity(path("out/" + std::filesystem::path(dir).filename().string() + ".png")).at<float>(0, 0);
	};
	EXPECT_NEAR(estimateOf(rigged), 10.0f, 1.0f / 256);
	EXPECT_LT(estimateOf(plain), 0.01f);	 // no rig: setRig() never called, 0 px
	// A malformed rig file is an error naming it.
	for (const std::string bad : {"100 100 1.5 1.5\n0 0 1 1 0 0 0\n", "100 100 1.5 1.5 0.12\n0 0 1 one 0 0 0\n", "100 100 1.5 1.5 0\n0 0 1 1 0 0 0\n"})
	{
		writeText("rigged/rig.txt", bad);
		EXPECT_NE(errorOf({"--middlebury", rigged, "--method", "test_rig_echo", "--config", path("echo.ini")}).find("rig.txt"), std::string::npos) << bad;
	}
}

TEST_F(DisparityFiles, ListMethodsNamesTheRegisteredOnes)
{
	const std::string out = runEval({"--list-methods"});
	for (const std::string& m : stereo::disparityAlgorithmNames()) EXPECT_NE(out.find(m + "\n"), std::string::npos) << out;
	EXPECT_NE(out.find("sgbm\n"), std::string::npos);
}

TEST_F(DisparityFiles, BadInputsNameTheFile)
{
	const std::string scene = writeScene("s");
	DisparityEvaluation::writeDisparityPng(path("est.png"), handEstimate());
	// Estimate of the wrong size.
	DisparityEvaluation::writeDisparityPng(path("small.png"), cv::Mat(3, 4, CV_32FC1, 1.0f));
	EXPECT_NE(errorOf({"--middlebury", scene, "--estimate", path("small.png")}).find("small.png"), std::string::npos);
	// Missing estimate file, unknown method, contradictory flags.
	EXPECT_NE(errorOf({"--middlebury", scene, "--estimate", path("none.png")}).find("none.png"), std::string::npos);
	writeText("bm.ini", "[stereo_cs]\nmethod = bm\n");
	EXPECT_NE(errorOf({"--middlebury", scene, "--method", "nosuch", "--config", path("bm.ini")}).find("nosuch"), std::string::npos);
	EXPECT_NE(errorOf({"--middlebury", scene, "--estimate", path("est.png"), "--method", "bm"}), "");
	EXPECT_NE(errorOf({"--estimate", path("est.png")}), "");
	// Bad scale line, missing mask, mask of the wrong size.
	const std::string badScale = writeScene("badscale", "two\n16\n");
	const std::string e1 = errorOf({"--middlebury", badScale, "--estimate", path("est.png")});
	EXPECT_NE(e1.find("info.txt"), std::string::npos) << e1;
	EXPECT_NE(e1.find("line 1"), std::string::npos) << e1;
	const std::string noMask = writeScene("nomask");
	std::filesystem::remove(noMask + "/disc.png");
	EXPECT_NE(errorOf({"--middlebury", noMask, "--estimate", path("est.png")}).find("disc.png"), std::string::npos);
	const std::string wrongMask = writeScene("wrongmask");
	cv::imwrite(wrongMask + "/nonocc.png", cv::Mat(5, 4, CV_8UC1, 255));
	const std::string e2 = errorOf({"--middlebury", wrongMask, "--estimate", path("est.png")});
	EXPECT_NE(e2.find("nonocc.png"), std::string::npos) << e2;
	EXPECT_NE(e2.find("4x5"), std::string::npos) << e2;
	// An 8-bit estimate outside a Middlebury scene has no scale.
	cv::imwrite(path("e8.png"), cv::Mat(4, 4, CV_8UC1, 3));
	EXPECT_THROW(DisparityEvaluation::readDisparity(path("e8.png")), std::runtime_error);
}

TEST_F(DisparityFiles, KittiCommandOnHandMadeFiles)
{
	const cv::Mat gt = mat(2, 4, {10, 10, 100, 100, 40, 0, 20, 80});
	const cv::Mat est = mat(2, 4, {12.9f, 13.5f, 104, 106, 43.5f, 7, -1, 76.5f});
	cv::Mat gt16;
	gt.convertTo(gt16, CV_16U, 256.0);
	cv::imwrite(path("gt.png"), gt16);
	DisparityEvaluation::writeDisparityPng(path("est.png"), est);
	runEval({"--kitti-gt", path("gt.png"), "--estimate", path("est.png"), "--json", path("k.json")});
	const auto j = nlohmann::json::parse(readTextFile(path("k.json")));
	EXPECT_EQ(j["images"][0]["all"]["bad"].get<int>(), 4);
	EXPECT_EQ(j["images"][0]["all"]["evaluated"].get<int>(), 7);
	EXPECT_TRUE(j["images"][0]["noc"].is_null());

	// Folder form: gt/, noc/ and est/ hold same-named files; the pooled row adds the pixels.
	const cv::Mat noc = mat(2, 4, {10, 10, 100, 0, 40, 0, 20, 80});
	cv::Mat noc16;
	noc.convertTo(noc16, CV_16U, 256.0);
	for (const char* n : {"000000_10", "000001_10"})
	{
		std::filesystem::create_directories(path("gt"));
		std::filesystem::create_directories(path("noc"));
		cv::imwrite(path(std::string("gt/") + n + ".png"), gt16);
		cv::imwrite(path(std::string("noc/") + n + ".png"), noc16);
	}
	std::filesystem::create_directories(path("est"));
	DisparityEvaluation::writeDisparityPng(path("est/000000_10.png"), est);
	DisparityEvaluation::writeDisparityPng(path("est/000001_10.png"), gt);	// perfect
	runEval({"--kitti-gt", path("gt"), "--kitti-gt-noc", path("noc"), "--estimate", path("est"), "--json", path("f.json")});
	const auto f = nlohmann::json::parse(readTextFile(path("f.json")));
	ASSERT_EQ(f["images"].size(), 2u);
	EXPECT_EQ(f["images"][1]["image"], "000001_10");
	EXPECT_EQ(f["images"][1]["all"]["bad"].get<int>(), 0);
	EXPECT_EQ(f["pooled"]["all"]["evaluated"].get<int>(), 14);
	EXPECT_EQ(f["pooled"]["all"]["bad"].get<int>(), 4);
	EXPECT_EQ(f["pooled"]["noc"]["evaluated"].get<int>(), 12);
	EXPECT_EQ(f["pooled"]["noc"]["bad"].get<int>(), 3);
	// An estimate folder without one of the images names what is missing.
	std::filesystem::remove(path("est/000001_10.png"));
	const std::string e = errorOf({"--kitti-gt", path("gt"), "--estimate", path("est")});
	EXPECT_NE(e.find("000001_10"), std::string::npos) << e;
}

// Regression: the shipped CS configuration (config/build-cs.ini [stereo_cs], SGBM) on tsukuba with
// the scene's disparity range. Measured 15.79 % nonocc (OpenCV 4.6; the min_texture filter and
// the unpadded left border leave ~13 % of the pixels without an estimate); a rise above the bound
// is a regression.
TEST(DisparityMiddlebury, ShippedSgbmOnTsukuba)
{
	const std::string dir = std::string(LSM_SHARED_DIR) + "/data/middlebury_v2/tsukuba";
	const MiddleburyScene scene = DisparityEvaluation::loadMiddleburyScene(dir);
	EXPECT_EQ(scene.ndisp, 15);
	EXPECT_DOUBLE_EQ(scene.scale, 16);
	mrpt::config::CConfigFileMemory ini(readTextFile(std::string(LSM_SOURCE_DIR) + "/config/build-cs.ini"));
	const auto cfg = DisparityEvaluation::sceneConfig(ini, "stereo_cs", scene.ndisp);
	EXPECT_EQ(cfg->read_int("stereo_cs", "num_disparities", 0), 16);
	const auto alg = stereo::createDisparityAlgorithm("sgbm", *cfg, "stereo_cs");
	const DisparityEvaluation e;
	const MiddleburyRun run = e.runMiddlebury(*alg, scene);
	std::printf("[ measured ] tsukuba sgbm (build-cs.ini): nonocc %.2f %%, all %.2f %%, disc %.2f %%, coverage %.1f %%, %.1f ms\n",
				run.scores.nonocc.badPercent(), run.scores.all.badPercent(), run.scores.disc.badPercent(), run.scores.nonocc.coveragePercent(), run.time_ms);
	EXPECT_LT(run.scores.nonocc.badPercent(), 16.5);
	EXPECT_LT(run.scores.all.badPercent(), 18.5);
	EXPECT_GT(run.scores.nonocc.coveragePercent(), 85.0);
}

}  // namespace lsm::eval
