// Calibration readers of lsm-import (KITTI raw / odometry, Middlebury 2014, ROS and OpenCV YAML):
// numbers checked against values worked out by hand from the files' definitions.
#include <gtest/gtest.h>

#include "ImportTestUtils.h"
#include "lsm/importer/StereoCalibrationFiles.h"

namespace lsm::importer::test
{
class CalibrationFiles : public lsm::test::TempDirTest
{
};

TEST_F(CalibrationFiles, KittiOdometryCalibTxtGreyAndColourPairs)
{
	// KITTI odometry sequence 00: P1[0,3] = -fx * 0.5372 m; P2/P3 carry the colour cameras' offsets.
	const auto f = writeText("calib.txt",
							 "P0: 718.856 0 607.1928 0 0 718.856 185.2157 0 0 0 1 0\n"
							 "P1: 718.856 0 607.1928 -386.1448 0 718.856 185.2157 0 0 0 1 0\n"
							 "P2: 718.856 0 607.1928 45.38225 0 718.856 185.2157 -0.1130887 0 0 1 0.003779761\n"
							 "P3: 718.856 0 607.1928 -337.2877 0 718.856 185.2157 2.369057 0 0 1 0.004915215\n");
	EXPECT_EQ(detectCalibrationFormat(f), "kitti");
	const auto grey = readKittiCalibration(f, 0, 1241, 376);
	EXPECT_DOUBLE_EQ(grey.leftCamera.fx(), 718.856);
	EXPECT_DOUBLE_EQ(grey.leftCamera.cx(), 607.1928);
	EXPECT_DOUBLE_EQ(grey.rightCamera.cy(), 185.2157);
	EXPECT_EQ(grey.leftCamera.ncols, 1241u);  // calib.txt has no size: the images' is used
	EXPECT_EQ(grey.rightCamera.nrows, 376u);
	EXPECT_NEAR(baselineOf(grey), 386.1448 / 718.856, 1e-12);  // 0.53716 m
	EXPECT_EQ(grey.rightCameraPose.y, 0.0);
	EXPECT_EQ(grey.rightCameraPose.qr, 1.0);
	const auto colour = readKittiCalibration(f, 2, 1241, 376);
	EXPECT_NEAR(baselineOf(colour), (45.38225 + 337.2877) / 718.856, 1e-12);  // 0.53233 m
}

TEST_F(CalibrationFiles, KittiRawCamToCamWithRectifiedSize)
{
	const auto f = writeText("calib_cam_to_cam.txt",
							 "calib_time: 09-Jan-2012 13:57:47\ncorner_dist: 9.950000e-02\n"
							 "S_rect_02: 1.242000e+03 3.750000e+02\n"
							 "P_rect_02: 7.215377e+02 0.000000e+00 6.095593e+02 4.485728e+01 0.000000e+00 7.215377e+02 1.728540e+02 2.163791e-01 0 0 1 2.745884e-03\n"
							 "S_rect_03: 1.242000e+03 3.750000e+02\n"
							 "P_rect_03: 7.215377e+02 0.000000e+00 6.095593e+02 -3.395242e+02 0.000000e+00 7.215377e+02 1.728540e+02 2.199936e+00 0 0 1 2.729905e-03\n");
	const auto c = readKittiCalibration(f, 2, 0, 0);
	EXPECT_EQ(c.leftCamera.ncols, 1242u);
	EXPECT_EQ(c.leftCamera.nrows, 375u);
	EXPECT_DOUBLE_EQ(c.leftCamera.fy(), 721.5377);
	EXPECT_NEAR(baselineOf(c), (44.85728 + 339.5242) / 721.5377, 1e-9);  // 0.5327 m
	EXPECT_THROW(readKittiCalibration(f, 0, 0, 0), std::runtime_error);	 // no P_rect_00 in this file
}

TEST_F(CalibrationFiles, MiddleburyWithDoffsKeepsTheRightPrincipalPoint)
{
	// Middlebury 2014 "Adirondack": cam1 cx = cam0 cx + doffs, baseline in mm.
	const auto f = writeText("calib.txt",
							 "cam0=[4161.221 0 1445.577; 0 4161.221 984.686; 0 0 1]\ncam1=[4161.221 0 1654.636; 0 4161.221 984.686; 0 0 1]\n"
							 "doffs=209.059\nbaseline=176.252\nwidth=2880\nheight=1988\nndisp=280\nisint=0\nvmin=33\nvmax=218\n");
	EXPECT_EQ(detectCalibrationFormat(f), "middlebury");
	const auto c = readMiddleburyCalibration(f);
	EXPECT_DOUBLE_EQ(c.leftCamera.fx(), 4161.221);
	EXPECT_DOUBLE_EQ(c.leftCamera.cx(), 1445.577);
	EXPECT_DOUBLE_EQ(c.rightCamera.cx(), 1654.636);
	EXPECT_EQ(c.leftCamera.ncols, 2880u);
	EXPECT_NEAR(baselineOf(c), 0.176252, 1e-12);
	// Without cam1 the right camera is cam0 shifted by doffs.
	const auto g = writeText("short/calib.txt", "cam0=[500 0 100; 0 500 80; 0 0 1]\ndoffs=12.5\nbaseline=120\nwidth=200\nheight=160\n");
	EXPECT_DOUBLE_EQ(readMiddleburyCalibration(g).rightCamera.cx(), 112.5);
}

TEST_F(CalibrationFiles, RosCameraInfoPairAndOpenCvYaml)
{
	auto info = [](const std::string& tx) {
		return "image_width: 640\nimage_height: 480\ncamera_name: narrow_stereo\ncamera_matrix:\n  rows: 3\n  cols: 3\n  data: [505, 0, 320.5, 0, 505, 240.25, 0, 0, 1]\n"
			   "distortion_model: plumb_bob\ndistortion_coefficients:\n  rows: 1\n  cols: 5\n  data: [0, 0, 0, 0, 0]\n"
			   "projection_matrix:\n  rows: 3\n  cols: 4\n  data: [500, 0, 320, " +
			   tx + ", 0, 500, 240, 0, 0, 0, 1, 0]\n";
	};
	const auto l = writeText("left.yaml", info("0")), r = writeText("right.yaml", info("-60"));
	EXPECT_EQ(detectCalibrationFormat(l), "ros");
	const auto c = readCameraInfoPair(l, r);
	EXPECT_DOUBLE_EQ(c.leftCamera.fx(), 500);  // the rectified projection, not camera_matrix
	EXPECT_DOUBLE_EQ(c.rightCamera.cx(), 320);
	EXPECT_EQ(c.leftCamera.nrows, 480u);
	EXPECT_NEAR(baselineOf(c), 0.12, 1e-12);  // -Tx / fx = 60 / 500
	const std::string ocv = "%YAML:1.0\n---\nimage_width: 64\nimage_height: 48\nP: !!opencv-matrix\n   rows: 3\n   cols: 4\n   dt: d\n   data: [ 50., 0., 32., ";
	const auto ol = writeText("ocv_l.yml", ocv + "0., 0., 50., 24., 0., 0., 0., 1., 0. ]\n");
	const auto orr = writeText("ocv_r.yml", ocv + "-5., 0., 50., 24., 0., 0., 0., 1., 0. ]\n");
	EXPECT_NEAR(baselineOf(readCameraInfoPair(ol, orr)), 0.1, 1e-12);
	EXPECT_EQ(readCameraInfoPair(ol, orr).leftCamera.ncols, 64u);
}

TEST_F(CalibrationFiles, BadCalibrationsNameTheFile)
{
	auto message = [](auto&& fn) {
		try
		{
			fn();
		}
		catch (const std::exception& e)
		{
			return std::string(e.what());
		}
		return std::string("(no error)");
	};
	const auto k = writeText("k.txt", "P0: 700 0 300 0 0 700 200 0 0 0 1 0\nP1: 700 0 300 70 0 700 200 0 0 0 1 0\n");  // right camera on the left
	EXPECT_NE(message([&] { readKittiCalibration(k, 0, 600, 400); }).find("baseline"), std::string::npos);
	const auto k2 = writeText("k2.txt", "P0: 700 0 300 0 0 700 200 0 0 0 1 0\nP1: 700 0 300 -70 0 700 210 0 0 0 1 0\n");	// cy differs
	EXPECT_NE(message([&] { readKittiCalibration(k2, 0, 600, 400); }).find("not a rectified pair"), std::string::npos);
	const auto k3 = writeText("k3.txt", "P0: 700 0 300 0 0 700 200 0 0 0 1 0\nP1: 700 0 300 -70 0 700 200 0 0 0 1\n");
	EXPECT_NE(message([&] { readKittiCalibration(k3, 0, 600, 400); }).find("expected 12 numbers"), std::string::npos);
	const auto m = writeText("m.txt", "cam0=[500 0 100; 0 500 80; 0 0 1]\ncam1=[500 0 130; 0 500 80; 0 0 1]\ndoffs=12.5\nbaseline=120\nwidth=200\nheight=160\n");
	EXPECT_NE(message([&] { readMiddleburyCalibration(m); }).find("inconsistent"), std::string::npos);
	const auto missing = path("nope.txt");
	EXPECT_NE(message([&] { detectCalibrationFormat(missing); }).find(missing), std::string::npos);
	const auto l = writeText("l.yaml", "image_width: 640\nimage_height: 480\nprojection_matrix:\n  rows: 3\n  cols: 4\n  data: [500, 0, 320, 0, 0, 500, 240, 0, 0, 0, 1, 0]\n");
	const auto r = writeText("r.yaml", "image_width: 320\nimage_height: 240\nprojection_matrix:\n  rows: 3\n  cols: 4\n  data: [500, 0, 320, -60, 0, 500, 240, 0, 0, 0, 1, 0]\n");
	const std::string e = message([&] { readCameraInfoPair(l, r); });
	EXPECT_NE(e.find(r), std::string::npos) << e;
	EXPECT_NE(e.find("differs"), std::string::npos) << e;
	for (const auto& f : {k, k2, k3, m}) EXPECT_NE(message([&] { f == m ? (void)readMiddleburyCalibration(f) : (void)readKittiCalibration(f, 0, 600, 400); }).find(f), std::string::npos) << f;
}

}  // namespace lsm::importer::test
