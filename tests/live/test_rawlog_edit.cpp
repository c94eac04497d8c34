// RawLogViewer readiness: MRPT's own rawlog-edit (mrpt-apps) reads every kind of rawlog lsm
// writes — lsm-sim's, lsm-import's and an lsm-live recording — and lists the observation classes,
// labels and counts we wrote, with every external image found. When xvfb-run is installed,
// RawLogViewer itself opens a rawlog under Xvfb and a screenshot is taken.
#include <gtest/gtest.h>

#include <map>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <regex>
#include <thread>

#include "LiveTestUtils.h"
#include "lsm/importer/ImportApp.h"

namespace lsm::live::test
{
namespace
{
bool haveProgram(const std::string& name) { return std::system(("command -v " + name + " > /dev/null 2>&1").c_str()) == 0; }

/** label -> count from `rawlog-edit --info` ("Sensor (Label/Occurs/Rate/Durat.) : LABEL / N / ..."). */
std::map<std::string, int> infoCounts(const std::string& info)
{
	std::map<std::string, int> out;
	const std::regex line(R"(Sensor \(Label/Occurs/Rate/Durat\.\)\s*:\s*(\S+)\s*/\s*(\d+))");
	for (auto it = std::sregex_iterator(info.begin(), info.end(), line); it != std::sregex_iterator(); ++it) out[(*it)[1]] = std::stoi((*it)[2]);
	return out;
}

/** "label class" -> count from `rawlog-edit --list-timestamps` (lines "t label class"). */
std::map<std::string, int> classCounts(const std::string& list_file)
{
	std::map<std::string, int> out;
	std::istringstream in(readTextFile(list_file));
	for (std::string t, label, cls; in >> t >> label >> cls;) ++out[label + " " + cls];
	return out;
}

/** Expected "label class" counts, from MRPT's own reader. */
std::map<std::string, int> expectedCounts(const std::string& rawlog)
{
	std::map<std::string, int> out;
	for (const auto& o : readObservations(rawlog)) ++out[o->sensorLabel + " " + o->GetRuntimeClass()->className];
	return out;
}
}  // namespace

class RawlogEdit : public SimulatedBuildTest
{
   protected:
	/** Runs rawlog-edit's --info, --list-timestamps and --list-images from the rawlog's own
	 * folder and checks them against what the file holds. */
	void checkRawlog(const std::string& raw, const std::map<std::string, int>& expect)
	{
		SCOPED_TRACE(raw);
		const std::string dir = fs::path(raw).parent_path().string(), name = fs::path(raw).filename().string();
		const auto info = runCommand("cd '" + dir + "' && rawlog-edit --info -i '" + name + "'", path("info"));
		ASSERT_EQ(info.exit_code, 0) << info.all();
		EXPECT_TRUE(contains(info.out + info.err, "Found external storage directory: " + fs::path(raw).stem().string() + "_Images")) << info.all();
		std::map<std::string, int> by_label;
		for (const auto& [k, n] : expect) by_label[k.substr(0, k.find(' '))] += n;
		EXPECT_EQ(infoCounts(info.out + info.err), by_label) << info.all();
		const auto ts = runCommand("cd '" + dir + "' && rawlog-edit --list-timestamps -i '" + name + "' --text-file-output '" + path("ts.txt") + "'", path("ts"));
		ASSERT_EQ(ts.exit_code, 0) << ts.all();
		EXPECT_EQ(classCounts(path("ts.txt")), expect);
		const auto im = runCommand("cd '" + dir + "' && rawlog-edit --list-images -i '" + name + "' --text-file-output '" + path("im.txt") + "'", path("im"));
		ASSERT_EQ(im.exit_code, 0) << im.all();
		std::istringstream files(readTextFile(path("im.txt")));
		int n = 0, stereo = 0;
		for (const auto& [k, c] : expect) stereo += contains(k, "CObservationStereoImages") ? c : 0;
		for (std::string f; std::getline(files, f);)
		{
			if (f.empty()) continue;
			++n;
			const fs::path p = fs::path(f).is_absolute() ? fs::path(f) : fs::path(RawlogWriter::imagesDirFor(raw)) / f;
			EXPECT_TRUE(fs::exists(p)) << p;
		}
		EXPECT_EQ(n, 2 * stereo);  // left and right of every stereo frame
	}
};

TEST_F(RawlogEdit, ReadsSimulatedImportedAndRecordedRawlogs)
{
	ASSERT_TRUE(haveProgram("rawlog-edit")) << "rawlog-edit (package mrpt-apps) is required";
	const auto sim = expectedCounts(rawlog());
	EXPECT_EQ(sim.at("STEREO mrpt::obs::CObservationStereoImages"), 46);
	EXPECT_EQ(sim.at("LIDAR mrpt::obs::CObservation2DRangeScan"), 31);
	EXPECT_EQ(sim.at("ODOMETRY mrpt::obs::CObservationOdometry"), 61);
	checkRawlog(rawlog(), sim);

	// lsm-import of the first 5 simulated pairs (copied out as image folders)
	const auto obs = readObservations(rawlog());
	fs::create_directories(path("pairs/l"));
	fs::create_directories(path("pairs/r"));
	int k = 0;
	for (const auto& o : obs)
		if (auto st = std::dynamic_pointer_cast<mrpt::obs::CObservationStereoImages>(o); st && k < 5)
		{
			const std::string img = RawlogWriter::imagesDirFor(rawlog()) + "/";
			fs::copy_file(img + st->imageLeft.getExternalStorageFile(), path("pairs/l/" + std::to_string(k) + ".png"));
			fs::copy_file(img + st->imageRight.getExternalStorageFile(), path("pairs/r/" + std::to_string(k) + ".png"));
			++k;
		}
	const auto& c = std::dynamic_pointer_cast<mrpt::obs::CObservationStereoImages>(obs[2]);
	ASSERT_TRUE(c);
	std::ostringstream p;
	p.precision(17);
	p << "P0: " << c->leftCamera.fx() << " 0 " << c->leftCamera.cx() << " 0 0 " << c->leftCamera.fy() << " " << c->leftCamera.cy() << " 0 0 0 1 0\nP1: " << c->leftCamera.fx()
	  << " 0 " << c->leftCamera.cx() << " " << -c->leftCamera.fx() * c->rightCameraPose.x() << " 0 " << c->leftCamera.fy() << " " << c->leftCamera.cy() << " 0 0 0 1 0\n";
	lsm::importer::ImportOptions io;
	io.left = path("pairs/l");
	io.right = path("pairs/r");
	io.calib = writeText("calib.txt", p.str());
	io.out = path("imp/imported.rawlog");
	io.quiet = true;
	std::ostringstream log;
	ASSERT_EQ(lsm::importer::runImportApp(io, log), 0);
	checkRawlog(io.out, {{"STEREO mrpt::obs::CObservationStereoImages", 5}});

	// an lsm-live recording of the replayed simulation (at 4x real time)
	LiveRunner runner(replayIni(), replayOverrides(rawlog(), rawlog(), 4.0));
	runner.setRecordPath(path("rec/live.rawlog"));
	std::atomic<bool> stop{false};
	runner.run(stop, 20.0);
	checkRawlog(path("rec/live.rawlog"), sim);
}

TEST_F(RawlogEdit, RawLogViewerOpensARawlogUnderXvfb)
{
	if (!haveProgram("xvfb-run") || !haveProgram("xwd") || !haveProgram("RawLogViewer")) GTEST_SKIP() << "xvfb-run, xwd (x11-apps) or RawLogViewer missing";
	const std::string dir = fs::path(rawlog()).parent_path().string();
	// RawLogViewer loads the rawlog given on its command line; a screenshot of the root window
	// after 4 s shows it loaded (the tree of observations).
	const std::string script = "cd '" + dir + "' && (RawLogViewer pipe.rawlog & pid=\\$!; sleep 4; xwd -root -silent > '" + path("shot.xwd") + "'; kill \\$pid)";
	const auto r = runCommand("xvfb-run -a -s '-screen 0 1280x800x24' sh -c \"" + script + "\"", path("viewer"));
	ASSERT_TRUE(fs::exists(path("shot.xwd"))) << r.all();
	EXPECT_GT(fs::file_size(path("shot.xwd")), 1280u * 800u) << r.all();
	if (haveProgram("xwdtopnm") && haveProgram("pnmtopng"))
	{
		const auto c = runCommand("(xwdtopnm '" + path("shot.xwd") + "' | pnmdepth 255 | pnmtopng > '" + path("shot.png") + "')", path("conv"));
		const cv::Mat shot = cv::imread(path("shot.png"));
		ASSERT_FALSE(shot.empty()) << c.all();
		cv::Scalar mean, sd;
		cv::meanStdDev(shot, mean, sd);
		EXPECT_GT(sd[0], 10.0) << "the screenshot is blank";	// a window was drawn, not an empty screen
	}
}

}  // namespace lsm::live::test
