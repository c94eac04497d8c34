// lsm-import end to end on tiny generated image folders: one run per calibration kind read back
// with MRPT's own reader (calibration numbers, counts, timestamps, camera pose, external images,
// the trajectory file), and the bad inputs (each error names the file; nothing is written).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>

#include "ImportTestUtils.h"
#include "lsm/core/FileUtils.h"
#include "lsm/core/RawlogWriter.h"
#include "lsm/core/Trajectory.h"
#include "lsm/importer/ImportApp.h"

namespace lsm::importer::test
{
namespace
{
const std::string kKittiCalib = "P0: 50 0 16.5 0 0 50 8.25 0 0 0 1 0\nP1: 50 0 16.5 -25 0 50 8.25 0 0 0 1 0\n";	// baseline 0.5 m
}

class LsmImport : public lsm::test::TempDirTest
{
   protected:
	ImportOptions options(const std::string& calib) const
	{
		ImportOptions o;
		o.left = path("data/left");
		o.right = path("data/right");
		o.calib = calib;
		o.out = path("out/seq.rawlog");
		o.quiet = true;
		return o;
	}
	/** The error message of runImportApp(o) ("" when it succeeds). */
	static std::string importError(const ImportOptions& o)
	{
		std::ostringstream log;
		try
		{
			runImportApp(o, log);
		}
		catch (const std::exception& e)
		{
			return e.what();
		}
		return "";
	}
};

TEST_F(LsmImport, KittiFoldersWithTimesAndPoses)
{
	writePairs(dir_ / "data", 3, 32, 16);
	auto o = options(writeText("calib.txt", kKittiCalib));
	o.times = writeText("times.txt", "0.000000e+00\n1.036000e-01\n2.072000e-01\n");
	// KITTI poses of camera 0: forward (camera z) 1 m per frame; frame 2 also turned 90 deg left
	// (a rotation of -90 deg about the camera's y axis, which points down).
	o.poses = writeText("poses.txt", "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 0 0 1 0 0 0 0 1 1\n0 0 -1 0 0 1 0 0 1 0 0 2\n");
	o.overrides = {{"camera_z_m", "1.65"}, {"sensor_label", "CAM"}};
	std::ostringstream log;
	ASSERT_EQ(runImportApp(o, log), 0);
	const auto obs = readStereo(o.out);
	ASSERT_EQ(obs.size(), 3u);
	const double t0 = 1767225600;  // [import] start_time of the defaults: times.txt is relative
	for (size_t i = 0; i < obs.size(); ++i)
	{
		ASSERT_TRUE(obs[i]);
		EXPECT_EQ(obs[i]->sensorLabel, "CAM");
		EXPECT_TRUE(obs[i]->hasImageRight);
		EXPECT_DOUBLE_EQ(obs[i]->leftCamera.fx(), 50);
		EXPECT_DOUBLE_EQ(obs[i]->rightCamera.cy(), 8.25);
		EXPECT_EQ(obs[i]->leftCamera.ncols, 32u);
		EXPECT_NEAR(obs[i]->rightCameraPose.x(), 0.5, 1e-12);
		EXPECT_NEAR(obs[i]->cameraPose.z(), 1.65, 1e-12);
		// Camera axes on the robot: camera z (optical axis) = robot x, camera x = robot -y.
		const auto R = mrpt::poses::CPose3D(obs[i]->cameraPose).getRotationMatrix();
		EXPECT_NEAR(R(0, 2), 1, 1e-9);
		EXPECT_NEAR(R(1, 0), -1, 1e-9);
		EXPECT_NEAR(R(2, 1), -1, 1e-9);
		EXPECT_NEAR(mrpt::Clock::toDouble(obs[i]->timestamp), t0 + 0.1036 * i, 1e-5);
		ASSERT_TRUE(obs[i]->imageLeft.isExternallyStored());
		const auto img = fs::path(RawlogWriter::imagesDirFor(o.out)) / obs[i]->imageRight.getExternalStorageFile();
		const cv::Mat m = cv::imread(img.string(), cv::IMREAD_UNCHANGED);
		ASSERT_FALSE(m.empty()) << img;
		EXPECT_EQ(m.at<uint8_t>(0, 0), 100 + i);  // the right image of pair i
	}
	const auto traj = readTum(path("out/seq.tum"));
	ASSERT_EQ(traj.size(), 3u);
	EXPECT_NEAR(traj[0].t, t0, 1e-6);
	EXPECT_NEAR(traj[1].pose.x(), 1.0, 1e-9);  // camera forward = robot forward
	EXPECT_NEAR(traj[1].pose.y(), 0.0, 1e-9);
	EXPECT_NEAR(traj[1].pose.z(), 0.0, 1e-9);  // the map's ground stays at z = 0
	EXPECT_NEAR(traj[2].pose.x(), 2.0, 1e-9);
	EXPECT_NEAR(traj[2].pose.yaw(), M_PI / 2, 1e-9);
	EXPECT_FALSE(fs::exists(o.out + ".part"));
}

TEST_F(LsmImport, ImportingAgainOverAnEarlierImportLeavesNothingOfIt)
{
	// First 3 pairs with poses, then 2 pairs without, into the same rawlog: the first run's
	// seq.tum (3 poses) and pair 2's images were left beside the new rawlog, and a later build
	// with [pose] mode = file would have used the wrong trajectory. The .tum is renamed, not removed.
	writePairs(dir_ / "data", 3, 32, 16);
	auto o = options(writeText("calib.txt", kKittiCalib));
	o.poses = writeText("poses.txt", "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 0 0 1 0 0 0 0 1 1\n1 0 0 0 0 1 0 0 0 0 1 2\n");
	std::ostringstream log;
	ASSERT_EQ(runImportApp(o, log), 0);
	ASSERT_TRUE(fs::exists(path("out/seq.tum")));
	const auto images = fs::path(RawlogWriter::imagesDirFor(o.out));
	const auto count = [&] { return std::distance(fs::directory_iterator(images), fs::directory_iterator()); };
	ASSERT_EQ(count(), 6);
	fs::remove_all(dir_ / "data");
	writePairs(dir_ / "data", 2, 32, 16);
	o.poses.clear();
	std::ostringstream log2;
	ASSERT_EQ(runImportApp(o, log2), 0);
	EXPECT_FALSE(fs::exists(path("out/seq.tum"))) << log2.str();
	EXPECT_EQ(readTum(path("out/seq.tum.old")).size(), 3u);	 // kept under another name
	EXPECT_EQ(count(), 4);
	EXPECT_EQ(readStereo(o.out).size(), 2u);
	EXPECT_NE(log2.str().find("removed 2 images"), std::string::npos) << log2.str();
	EXPECT_NE(log2.str().find("renamed"), std::string::npos) << log2.str();
}

TEST_F(LsmImport, MiddleburySinglePairKeepsDoffs)
{
	fs::create_directories(dir_ / "mb");
	cv::imwrite(path("mb/im0.png"), cv::Mat(16, 20, CV_8UC3, cv::Scalar(1, 2, 3)));
	cv::imwrite(path("mb/im1.png"), cv::Mat(16, 20, CV_8UC3, cv::Scalar(4, 5, 6)));
	auto o = options(writeText("mb/calib.txt", "cam0=[40 0 10; 0 40 8; 0 0 1]\ncam1=[40 0 12.5; 0 40 8; 0 0 1]\ndoffs=2.5\nbaseline=193.001\nwidth=20\nheight=16\n"));
	o.left = path("mb/im0.png");
	o.right = path("mb/im1.png");
	o.overrides = {{"fps", "2"}};
	ASSERT_EQ(importError(o), "");
	const auto obs = readStereo(o.out);
	ASSERT_EQ(obs.size(), 1u);
	EXPECT_DOUBLE_EQ(obs[0]->rightCamera.cx() - obs[0]->leftCamera.cx(), 2.5);
	EXPECT_NEAR(obs[0]->rightCameraPose.x(), 0.193001, 1e-12);
	EXPECT_EQ(obs[0]->imageLeft.getExternalStorageFile(), "STEREO_000000_left.png");
}

TEST_F(LsmImport, RosCameraInfoPairThroughTheBinary)
{
	writePairs(dir_ / "data", 4, 24, 12, "cam_l", "cam_r");
	auto info = [](const std::string& tx) {
		return "image_width: 24\nimage_height: 12\nprojection_matrix:\n  rows: 3\n  cols: 4\n  data: [30, 0, 12, " + tx + ", 0, 30, 6, 0, 0, 0, 1, 0]\n";
	};
	const auto l = writeText("l.yaml", info("0")), r = writeText("r.yaml", info("-3.6"));
	const std::string cmd = std::string("'") + LSM_IMPORT_BIN + "' -q -l '" + path("data/cam_l") + "' -r '" + path("data/cam_r") + "' -k '" + l +
							"' --calib-right '" + r + "' -o '" + path("ros/run.rawlog") + "' --fps 5 --cam-z 0.8 --cam-pitch-deg 10 > '" + path("log") + "' 2>&1";
	const int status = std::system(cmd.c_str());
	ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << readTextFile(path("log"));
	const auto obs = readStereo(path("ros/run.rawlog"));
	ASSERT_EQ(obs.size(), 4u);
	EXPECT_NEAR(obs[0]->rightCameraPose.x(), 0.12, 1e-12);
	EXPECT_NEAR(mrpt::Clock::toDouble(obs[3]->timestamp) - mrpt::Clock::toDouble(obs[0]->timestamp), 0.6, 1e-5);  // 3 frames at 5 Hz
	EXPECT_NEAR(obs[0]->cameraPose.z(), 0.8, 1e-12);
	// pitched down 10 deg: the optical axis (camera z) points forward and down in the robot frame
	const auto R = mrpt::poses::CPose3D(obs[0]->cameraPose).getRotationMatrix();
	EXPECT_NEAR(R(0, 2), std::cos(10 * M_PI / 180), 1e-9);
	EXPECT_NEAR(R(2, 2), -std::sin(10 * M_PI / 180), 1e-9);
	EXPECT_TRUE(fs::exists(path("ros/run_Images/STEREO_000003_right.png")));
	EXPECT_NE(readTextFile(path("log")).find("4 CObservationStereoImages"), std::string::npos);
}

TEST_F(LsmImport, BadInputsNameTheFileAndWriteNothing)
{
	const auto calib = writeText("calib.txt", kKittiCalib);
	struct Case
	{
		std::string what, expect;
		std::function<void(ImportOptions&)> setup;
	};
	const std::vector<Case> cases = {
		{"left without right", "000001.png", [&](ImportOptions&) { fs::remove(dir_ / "data/right/000001.png"); }},
		{"right without left", "000002.png", [&](ImportOptions&) { fs::remove(dir_ / "data/left/000002.png"); }},
		{"different sizes", "data/right/000001.png", [&](ImportOptions&) { cv::imwrite(path("data/right/000001.png"), cv::Mat(8, 32, CV_8UC1)); }},
		{"unreadable image", "data/left/000000.png", [&](ImportOptions&) { writeText("data/left/000000.png", "not a png"); }},
		{"missing folder", "data/nowhere", [&](ImportOptions& o) { o.right = path("data/nowhere"); }},
		{"missing calibration", "nope.txt", [&](ImportOptions& o) { o.calib = path("nope.txt"); }},
		{"calibration size", "ros.yaml", [&](ImportOptions& o) {
			 o.calib = writeText("ros.yaml", "image_width: 64\nimage_height: 12\nprojection_matrix:\n  data: [30, 0, 12, 0, 0, 30, 6, 0, 0, 0, 1, 0]\n");
			 o.calib_right = writeText("ros_r.yaml", "image_width: 64\nimage_height: 12\nprojection_matrix:\n  data: [30, 0, 12, -3, 0, 30, 6, 0, 0, 0, 1, 0]\n");  // 64x12 vs the 32x16 images
		 }},
		{"inconsistent calibration", "calib_bad.txt", [&](ImportOptions& o) {
			 o.calib = writeText("calib_bad.txt", "P0: 50 0 16.5 0 0 50 8.25 0 0 0 1 0\nP1: 50 0 16.5 -25 0 51 8.25 0 0 0 1 0\n");
		 }},
		{"times count", "times.txt", [&](ImportOptions& o) { o.times = writeText("times.txt", "0\n0.1\n"); }},
		{"poses count", "poses.txt", [&](ImportOptions& o) { o.poses = writeText("poses.txt", "1 0 0 0 0 1 0 0 0 0 1 0\n"); }},
		{"unknown key", "camera_height", [&](ImportOptions& o) { o.overrides = {{"camera_height", "1"}}; }},
	};
	for (const auto& c : cases)
	{
		fs::remove_all(dir_ / "data");
		fs::remove_all(dir_ / "out");
		writePairs(dir_ / "data", 3, 32, 16);
		auto o = options(calib);
		c.setup(o);
		const std::string e = importError(o);
		EXPECT_NE(e.find(c.expect), std::string::npos) << c.what << ": " << e;
		EXPECT_FALSE(fs::exists(o.out)) << c.what;
		EXPECT_FALSE(fs::exists(path("out/seq_Images"))) << c.what;
	}
}

}  // namespace lsm::importer::test
