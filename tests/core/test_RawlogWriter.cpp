// RawlogWriter: stereo (external images), laser and odometry observations read back with MRPT's
// own reader field by field; the external image pixels load back unchanged.
#include <gtest/gtest.h>
#include <mrpt/img/CImage.h>
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CObservationStereoImages.h>
#include <mrpt/serialization/CArchive.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <opencv2/core.hpp>

#include "TempDirTest.h"
#include "lsm/core/RawlogWriter.h"

namespace lsm
{
namespace
{
using mrpt::obs::CObservation2DRangeScan;
using mrpt::obs::CObservationOdometry;
using mrpt::obs::CObservationStereoImages;

mrpt::img::TCamera handCamera(double fx, double cx)
{
	mrpt::img::TCamera c;
	c.ncols = 320;
	c.nrows = 240;
	c.fx(fx);
	c.fy(fx + 1.5);
	c.cx(cx);
	c.cy(119.5);
	c.dist = {0.01, -0.002, 0.0003, 0.0004, 0.005, 0, 0, 0};
	c.focalLengthMeters = 0.004;
	return c;
}

/** A BGR test pattern: every pixel different in every channel. */
cv::Mat pattern(int rows, int cols, int salt)
{
	cv::Mat m(rows, cols, CV_8UC3);
	for (int r = 0; r < rows; ++r)
		for (int c = 0; c < cols; ++c) m.at<cv::Vec3b>(r, c) = cv::Vec3b((r * 7 + c + salt) & 255, (c * 3 + salt) & 255, (r * 5 + 2 * c) & 255);
	return m;
}

std::vector<mrpt::serialization::CSerializable::Ptr> readAll(const std::string& file)
{
	mrpt::io::CFileGZInputStream f(file);
	auto arch = mrpt::serialization::archiveFrom(f);
	std::vector<mrpt::serialization::CSerializable::Ptr> out;
	while (true)
	{
		try
		{
			out.push_back(arch.ReadObject());
		}
		catch (const mrpt::serialization::CExceptionEOF&)
		{
			break;
		}
	}
	return out;
}

void expectPoseEq(const mrpt::poses::CPose3DQuat& a, const mrpt::poses::CPose3DQuat& b)
{
	for (int i = 0; i < 7; ++i) EXPECT_DOUBLE_EQ(a[i], b[i]) << "component " << i;
}
}  // namespace

class RawlogRoundTrip : public test::TempDirTest
{
};

TEST_F(RawlogRoundTrip, EveryFieldOfStereoLaserOdometry)
{
	const std::string file = path("out/seq.rawlog");
	const cv::Mat left = pattern(24, 32, 1), right = pattern(24, 32, 99);
	const auto t0 = mrpt::Clock::fromDouble(1767225600.25);
	{
		RawlogWriter w(file);
		EXPECT_EQ(w.imagesDir(), path("out/seq_Images"));
		EXPECT_EQ(RawlogWriter::imagesDirFor(file), path("out/seq_Images"));
		auto st = CObservationStereoImages::Create();
		st->sensorLabel = "STEREO";
		st->timestamp = t0;
		st->leftCamera = handCamera(277.0, 159.5);
		st->rightCamera = handCamera(278.0, 160.5);
		st->cameraPose = mrpt::poses::CPose3DQuat(mrpt::poses::CPose3D(0.1, 0.06, 1.2, -1.5, 0.1, -1.9));
		st->rightCameraPose = mrpt::poses::CPose3DQuat(mrpt::poses::CPose3D(0.12, 0, 0, 0, 0, 0));
		st->hasImageRight = true;
		RawlogWriter::saveExternalImage(left, w.imagesDir(), "S_000000_left.png", 0, st->imageLeft);
		RawlogWriter::saveExternalImage(right, w.imagesDir(), "S_000000_right.png", 0, st->imageRight);
		w.write(*st);

		auto scan = CObservation2DRangeScan::Create();
		scan->sensorLabel = "LIDAR";
		scan->timestamp = mrpt::Clock::fromDouble(1767225600.3);
		scan->aperture = static_cast<float>(M_PI);
		scan->rightToLeft = true;
		scan->maxRange = 30.0f;
		scan->stdError = 0.01f;
		scan->sensorPose = mrpt::poses::CPose3D(0.25, 0, 0.4, 0, 0, 0);
		scan->resizeScan(5);
		const float ranges[5] = {1.5f, 2.25f, 30.0f, 0.75f, 12.125f};
		for (size_t i = 0; i < 5; ++i) scan->setScanRange(i, ranges[i]), scan->setScanRangeValidity(i, i != 2);
		w.write(*scan);

		auto odo = CObservationOdometry::Create();
		odo->sensorLabel = "ODOMETRY";
		odo->timestamp = mrpt::Clock::fromDouble(1767225600.35);
		odo->odometry = mrpt::poses::CPose2D(1.25, -0.5, 0.3);
		odo->hasVelocities = true;
		odo->velocityLocal = mrpt::math::TTwist2D(0.5, 0.01, -0.1);
		w.write(*odo);
		EXPECT_EQ(w.objectsWritten(), 3u);
		// Written under a temporary name until close().
		EXPECT_FALSE(std::filesystem::exists(file));
		w.close();
	}
	ASSERT_TRUE(std::filesystem::exists(file));
	EXPECT_FALSE(std::filesystem::exists(file + ".part"));

	const auto objs = readAll(file);
	ASSERT_EQ(objs.size(), 3u);
	const auto st = std::dynamic_pointer_cast<CObservationStereoImages>(objs[0]);
	const auto scan = std::dynamic_pointer_cast<CObservation2DRangeScan>(objs[1]);
	const auto odo = std::dynamic_pointer_cast<CObservationOdometry>(objs[2]);
	ASSERT_TRUE(st && scan && odo);

	EXPECT_EQ(st->sensorLabel, "STEREO");
	EXPECT_EQ(st->timestamp, t0);
	EXPECT_EQ(st->leftCamera, handCamera(277.0, 159.5));
	EXPECT_EQ(st->rightCamera, handCamera(278.0, 160.5));
	EXPECT_DOUBLE_EQ(st->leftCamera.fy(), 278.5);
	EXPECT_DOUBLE_EQ(st->rightCamera.cx(), 160.5);
	expectPoseEq(st->cameraPose, mrpt::poses::CPose3DQuat(mrpt::poses::CPose3D(0.1, 0.06, 1.2, -1.5, 0.1, -1.9)));
	expectPoseEq(st->rightCameraPose, mrpt::poses::CPose3DQuat(mrpt::poses::CPose3D(0.12, 0, 0, 0, 0, 0)));
	EXPECT_TRUE(st->hasImageRight);
	EXPECT_FALSE(st->hasImageDisparity);
	ASSERT_TRUE(st->imageLeft.isExternallyStored());
	ASSERT_TRUE(st->imageRight.isExternallyStored());
	EXPECT_EQ(st->imageLeft.getExternalStorageFile(), "S_000000_left.png");
	EXPECT_EQ(st->imageRight.getExternalStorageFile(), "S_000000_right.png");
	// Pixels, loaded the way RawLogViewer does: relative names under the images path base.
	const std::string oldBase = mrpt::img::CImage::getImagesPathBase();
	mrpt::img::CImage::setImagesPathBase(path("out/seq_Images"));
	EXPECT_EQ(st->imageLeft.getExternalStorageFileAbsolutePath(), path("out/seq_Images/S_000000_left.png"));
	const cv::Mat l = st->imageLeft.asCvMat<cv::Mat>(mrpt::img::DEEP_COPY), r = st->imageRight.asCvMat<cv::Mat>(mrpt::img::DEEP_COPY);
	mrpt::img::CImage::setImagesPathBase(oldBase);
	ASSERT_EQ(l.size(), left.size());
	ASSERT_EQ(l.type(), CV_8UC3);
	ASSERT_EQ(r.size(), right.size());
	EXPECT_EQ(cv::norm(l, left, cv::NORM_INF), 0.0);
	EXPECT_EQ(cv::norm(r, right, cv::NORM_INF), 0.0);

	EXPECT_EQ(scan->sensorLabel, "LIDAR");
	EXPECT_EQ(scan->timestamp, mrpt::Clock::fromDouble(1767225600.3));
	EXPECT_FLOAT_EQ(scan->aperture, static_cast<float>(M_PI));
	EXPECT_TRUE(scan->rightToLeft);
	EXPECT_FLOAT_EQ(scan->maxRange, 30.0f);
	EXPECT_FLOAT_EQ(scan->stdError, 0.01f);
	EXPECT_EQ(scan->sensorPose, mrpt::poses::CPose3D(0.25, 0, 0.4, 0, 0, 0));
	ASSERT_EQ(scan->getScanSize(), 5u);
	const float ranges[5] = {1.5f, 2.25f, 30.0f, 0.75f, 12.125f};
	for (size_t i = 0; i < 5; ++i)
	{
		EXPECT_FLOAT_EQ(scan->getScanRange(i), ranges[i]) << i;
		EXPECT_EQ(scan->getScanRangeValidity(i), i != 2) << i;
	}

	EXPECT_EQ(odo->sensorLabel, "ODOMETRY");
	EXPECT_EQ(odo->timestamp, mrpt::Clock::fromDouble(1767225600.35));
	EXPECT_DOUBLE_EQ(odo->odometry.x(), 1.25);
	EXPECT_DOUBLE_EQ(odo->odometry.y(), -0.5);
	EXPECT_DOUBLE_EQ(odo->odometry.phi(), 0.3);
	EXPECT_TRUE(odo->hasVelocities);
	EXPECT_DOUBLE_EQ(odo->velocityLocal.vx, 0.5);
	EXPECT_DOUBLE_EQ(odo->velocityLocal.vy, 0.01);
	EXPECT_DOUBLE_EQ(odo->velocityLocal.omega, -0.1);
	EXPECT_FALSE(odo->hasEncodersInfo);
}

TEST_F(RawlogRoundTrip, JpegImagesAreWrittenAsJpeg)
{
	const cv::Mat img = pattern(16, 16, 3);
	mrpt::img::CImage out;
	RawlogWriter::saveExternalImage(img, path(""), "x.jpg", 90, out);
	EXPECT_EQ(out.getExternalStorageFile(), "x.jpg");
	std::ifstream f(path("x.jpg"), std::ios::binary);
	unsigned char magic[2] = {0, 0};
	f.read(reinterpret_cast<char*>(magic), 2);
	EXPECT_EQ(magic[0], 0xFF);	// JPEG SOI marker
	EXPECT_EQ(magic[1], 0xD8);
}

TEST_F(RawlogRoundTrip, UnclosedWriterLeavesNoRawlog)
{
	const std::string file = path("seq.rawlog");
	{
		RawlogWriter w(file);
		auto odo = CObservationOdometry::Create();
		w.write(*odo);
	}
	EXPECT_FALSE(std::filesystem::exists(file));
	EXPECT_FALSE(std::filesystem::exists(file + ".part"));
}

TEST_F(RawlogRoundTrip, RewritingARawlogRemovesTheImagesOfTheEarlierOne)
{
	// 5 stereo frames, then 3 under the same name: frames 3 and 4's images (4 files) were left
	// beside the new rawlog. Files not named as lsm names its images stay.
	const std::string file = path("seq.rawlog");
	const cv::Mat img = pattern(8, 8, 1);
	auto writeFrames = [&](int n) {
		RawlogWriter w(file);
		for (int i = 0; i < n; ++i)
		{
			auto st = CObservationStereoImages::Create();
			char b[32];
			std::snprintf(b, sizeof(b), "STEREO_%06d", i);
			RawlogWriter::saveExternalImage(img, w.imagesDir(), std::string(b) + "_left.png", 0, st->imageLeft);
			RawlogWriter::saveExternalImage(img, w.imagesDir(), std::string(b) + "_right.png", 0, st->imageRight);
			st->hasImageRight = true;
			w.write(*st);
		}
		w.close();
		return w.staleImagesRemoved();
	};
	EXPECT_EQ(writeFrames(5), 0u);
	const std::string dir = RawlogWriter::imagesDirFor(file);
	writeText("seq_Images/notes.txt", "kept");
	writeText("seq_Images/holiday.png", "not named as lsm names its images: kept");
	EXPECT_EQ(writeFrames(3), 4u);
	std::set<std::string> left;
	for (const auto& e : std::filesystem::directory_iterator(dir)) left.insert(e.path().filename().string());
	EXPECT_EQ(left, (std::set<std::string>{"STEREO_000000_left.png", "STEREO_000000_right.png", "STEREO_000001_left.png", "STEREO_000001_right.png",
										   "STEREO_000002_left.png", "STEREO_000002_right.png", "notes.txt", "holiday.png"}));
	// A linked images folder may be shared: nothing is removed through it.
	const std::string shared = path("shared");
	std::filesystem::create_directories(shared);
	std::filesystem::copy(dir, shared, std::filesystem::copy_options::recursive);
	std::filesystem::remove_all(dir);
	std::filesystem::create_directory_symlink(shared, dir);
	EXPECT_EQ(writeFrames(1), 0u);
	EXPECT_TRUE(std::filesystem::exists(shared + "/STEREO_000002_left.png"));
}

TEST_F(RawlogRoundTrip, UncreatableFolderNamesThePath)
{
	writeText("afile", "x");
	try
	{
		RawlogWriter w(path("afile/sub/seq.rawlog"));
		FAIL() << "expected an exception";
	}
	catch (const std::runtime_error& e)
	{
		EXPECT_NE(std::string(e.what()).find(path("afile/sub")), std::string::npos) << e.what();
	}
}
}  // namespace lsm
