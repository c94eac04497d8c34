// RawlogSource: observations-only and action/sensory-frame rawlogs read as one stream in file
// order (odometry synthesized from the actions with the pose accumulated by hand), truncated
// files stop at the last whole object and say so, missing files throw naming them.
#include <gtest/gtest.h>
#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/io/CFileOutputStream.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/serialization/CArchive.h>

#include <cmath>
#include <filesystem>

#include "PipelineTestUtils.h"
#include "TempDirTest.h"
#include "lsm/core/RawlogWriter.h"
#include "lsm/pipeline/RawlogSource.h"

namespace lsm::pipeline
{
namespace
{
namespace fs = std::filesystem;
using mrpt::obs::CObservation2DRangeScan;
using mrpt::obs::CObservationOdometry;
using mrpt::poses::CPose2D;
using test::copyPrefix;
using test::readObservations;

constexpr double kT0 = 1767225600.0;

mrpt::Clock::time_point at(double t) { return mrpt::Clock::fromDouble(kT0 + t); }

CObservation2DRangeScan::Ptr scanAt(double t, const std::string& label, float range = 2.0f)
{
	auto s = CObservation2DRangeScan::Create();
	s->sensorLabel = label;
	s->timestamp = at(t);
	s->aperture = static_cast<float>(M_PI);
	s->maxRange = 30.0f;
	s->resizeScan(181);
	for (size_t i = 0; i < 181; ++i) s->setScanRange(i, range + 0.01f * i), s->setScanRangeValidity(i, true);
	return s;
}

CObservationOdometry::Ptr odometryAt(double t, const CPose2D& p)
{
	auto o = CObservationOdometry::Create();
	o->sensorLabel = "ODOMETRY";
	o->timestamp = at(t);
	o->odometry = p;
	return o;
}

/** Everything a source returns until it ends. */
std::vector<mrpt::obs::CObservation::Ptr> drain(RawlogSource& src)
{
	std::vector<mrpt::obs::CObservation::Ptr> out;
	while (auto o = src.next()) out.push_back(o);
	return out;
}

double seconds(const mrpt::obs::CObservation::Ptr& o) { return mrpt::Clock::toDouble(o->timestamp) - kT0; }
}  // namespace

class RawlogSourceTest : public lsm::test::TempDirTest
{
   protected:
	/** Observations-only rawlog written with lsm::RawlogWriter: odometry at even indices, scans
	 * (labels LIDAR_i) at odd ones, 0.1 s apart. */
	std::string writeObservationsOnly(const std::string& name, int n)
	{
		RawlogWriter w(path(name));
		for (int i = 0; i < n; ++i)
		{
			if (i % 2 == 0)
				w.write(*odometryAt(0.1 * i, CPose2D(0.05 * i, 0, 0)));
			else
				w.write(*scanAt(0.1 * i, "LIDAR_" + std::to_string(i)));
		}
		w.close();
		return path(name);
	}
};

TEST_F(RawlogSourceTest, ObservationsOnlyInFileOrder)
{
	const std::string file = writeObservationsOnly("obs.rawlog", 7);
	RawlogSource src(file);
	EXPECT_EQ(src.imagesDir(), path("obs_Images"));
	const auto obs = drain(src);
	ASSERT_EQ(obs.size(), 7u);
	for (int i = 0; i < 7; ++i)
	{
		SCOPED_TRACE(i);
		EXPECT_NEAR(seconds(obs[i]), 0.1 * i, 1e-6);
		if (i % 2 == 0)
		{
			const auto o = std::dynamic_pointer_cast<CObservationOdometry>(obs[i]);
			ASSERT_TRUE(o);
			EXPECT_NEAR(o->odometry.x(), 0.05 * i, 1e-12);
		}
		else
		{
			ASSERT_TRUE(IS_CLASS(*obs[i], CObservation2DRangeScan));
			EXPECT_EQ(obs[i]->sensorLabel, "LIDAR_" + std::to_string(i));
		}
	}
	EXPECT_EQ(src.objectsRead(), 7u);
	EXPECT_FALSE(src.truncated());
	EXPECT_TRUE(src.problem().empty()) << src.problem();
	EXPECT_EQ(src.next(), nullptr);	 // stays at the end
	EXPECT_EQ(src.objectsRead(), 7u);
}

TEST_F(RawlogSourceTest, ActionSensoryFramePairsGiveOdometryWithTheAccumulatedPose)
{
	// Increments (robot frame): forward 1 m then turn left 90 deg; forward 1 m; forward 0.5 m
	// then turn right 90 deg. By hand: (1, 0, 90) -> (1, 1, 90) -> (1, 1.5, 0).
	const std::vector<CPose2D> inc = {CPose2D(1, 0, M_PI / 2), CPose2D(1, 0, 0), CPose2D(0.5, 0, -M_PI / 2)};
	const std::vector<CPose2D> expected = {CPose2D(1, 0, M_PI / 2), CPose2D(1, 1, M_PI / 2), CPose2D(1, 1.5, 0)};
	const std::string file = path("af.rawlog");
	{
		mrpt::io::CFileGZOutputStream out(file);
		auto arch = mrpt::serialization::archiveFrom(out);
		for (size_t k = 0; k < inc.size(); ++k)
		{
			mrpt::obs::CActionRobotMovement2D mv;
			mv.computeFromOdometry(inc[k], mrpt::obs::CActionRobotMovement2D::TMotionModelOptions());
			mv.timestamp = at(1.0 * k);
			mrpt::obs::CActionCollection acts;
			acts.insert(mv);
			mrpt::obs::CSensoryFrame sf;
			sf.insert(scanAt(1.0 * k + 0.01, "LIDAR"));
			if (k == 1) sf.insert(scanAt(1.0 * k + 0.02, "LIDAR_B"));  // two observations in one frame
			arch << acts << sf;
		}
	}
	RawlogSource src(file);
	const auto obs = drain(src);
	// odometry, scan | odometry, scan, scan | odometry, scan
	ASSERT_EQ(obs.size(), 7u);
	const std::vector<std::string> labels = {"ODOMETRY", "LIDAR", "ODOMETRY", "LIDAR", "LIDAR_B", "ODOMETRY", "LIDAR"};
	for (size_t i = 0; i < obs.size(); ++i) EXPECT_EQ(obs[i]->sensorLabel, labels[i]) << i;
	const size_t odoAt[3] = {0, 2, 5};
	for (size_t k = 0; k < 3; ++k)
	{
		SCOPED_TRACE(k);
		const auto o = std::dynamic_pointer_cast<CObservationOdometry>(obs[odoAt[k]]);
		ASSERT_TRUE(o);
		EXPECT_NEAR(o->odometry.x(), expected[k].x(), 1e-9);
		EXPECT_NEAR(o->odometry.y(), expected[k].y(), 1e-9);
		EXPECT_NEAR(std::remainder(o->odometry.phi() - expected[k].phi(), 2 * M_PI), 0.0, 1e-9);
		EXPECT_NEAR(seconds(o), 1.0 * k, 1e-6);	 // the action's timestamp
	}
	EXPECT_NEAR(seconds(obs[4]), 1.02, 1e-6);
	EXPECT_EQ(src.objectsRead(), 6u);  // 3 action collections + 3 sensory frames
	EXPECT_FALSE(src.truncated());
}

TEST_F(RawlogSourceTest, CutInsideAnObjectReturnsTheWholeObjectsBeforeIt)
{
	// An uncompressed stream (zlib reads it transparently) so the byte offset of every object is
	// known: cut in the middle of object 3 (0-based) -> exactly objects 0..2 come back.
	const std::string full = path("plain.rawlog");
	std::vector<uint64_t> end;	// byte offset after each object
	{
		mrpt::io::CFileOutputStream out(full);
		auto arch = mrpt::serialization::archiveFrom(out);
		for (int i = 0; i < 6; ++i)
		{
			arch << *scanAt(0.1 * i, "LIDAR_" + std::to_string(i));
			end.push_back(out.getPosition());
		}
	}
	ASSERT_EQ(fs::file_size(full), end.back());
	{
		RawlogSource src(full);
		EXPECT_EQ(drain(src).size(), 6u);
		EXPECT_FALSE(src.truncated());
	}
	const std::string cut = path("cut.rawlog");
	copyPrefix(full, cut, (end[2] + end[3]) / 2);
	RawlogSource src(cut);
	const auto obs = drain(src);
	ASSERT_EQ(obs.size(), 3u);
	for (int i = 0; i < 3; ++i) EXPECT_EQ(obs[i]->sensorLabel, "LIDAR_" + std::to_string(i));
	EXPECT_TRUE(src.truncated());
	EXPECT_NE(src.problem().find(cut), std::string::npos) << src.problem();
	EXPECT_NE(src.problem().find("truncated"), std::string::npos) << src.problem();
	EXPECT_EQ(src.objectsRead(), 3u);
	EXPECT_EQ(src.next(), nullptr);
}

TEST_F(RawlogSourceTest, CutBetweenObjectsIsACleanEnd)
{
	const std::string full = path("plain.rawlog");
	std::vector<uint64_t> end;
	{
		mrpt::io::CFileOutputStream out(full);
		auto arch = mrpt::serialization::archiveFrom(out);
		for (int i = 0; i < 4; ++i)
		{
			arch << *scanAt(0.1 * i, "LIDAR");
			end.push_back(out.getPosition());
		}
	}
	const std::string cut = path("cut.rawlog");
	copyPrefix(full, cut, end[1]);
	RawlogSource src(cut);
	EXPECT_EQ(drain(src).size(), 2u);
	EXPECT_FALSE(src.truncated());
	EXPECT_TRUE(src.problem().empty()) << src.problem();
}

TEST_F(RawlogSourceTest, TruncatedCompressedRawlogReturnsAPrefix)
{
	const int n = 60;
	const std::string full = writeObservationsOnly("full.rawlog", n);
	const auto all = readObservations(full);
	ASSERT_EQ(all.size(), static_cast<size_t>(n));
	const std::string cut = path("cut.rawlog");
	copyPrefix(full, cut, fs::file_size(full) * 6 / 10);
	RawlogSource src(cut);
	const auto obs = drain(src);
	EXPECT_TRUE(src.truncated());
	EXPECT_NE(src.problem().find(cut), std::string::npos) << src.problem();
	EXPECT_GT(obs.size(), 0u);
	EXPECT_LT(obs.size(), all.size());
	for (size_t i = 0; i < obs.size(); ++i)
	{
		EXPECT_EQ(obs[i]->sensorLabel, all[i]->sensorLabel) << i;
		EXPECT_EQ(obs[i]->timestamp, all[i]->timestamp) << i;
	}
}

TEST_F(RawlogSourceTest, MissingFileThrowsNamingIt)
{
	const std::string missing = path("nope/missing.rawlog");
	try
	{
		RawlogSource src(missing);
		FAIL() << "no exception";
	}
	catch (const std::runtime_error& e)
	{
		EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
	}
}

TEST_F(RawlogSourceTest, ATextFileIsNotARawlogAndThrowsNamingIt)
{
	const std::string file = writeText("notes.rawlog", "this is not a rawlog\njust some text that is long enough to be read\n");
	try
	{
		RawlogSource src(file);
		FAIL() << "no exception";
	}
	catch (const std::runtime_error& e)
	{
		EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
		EXPECT_NE(std::string(e.what()).find("not an MRPT rawlog"), std::string::npos) << e.what();
	}
}

TEST_F(RawlogSourceTest, AnEmptyFileIsAnEmptyRawlog)
{
	const std::string file = writeText("empty.rawlog", "");
	RawlogSource src(file);
	EXPECT_EQ(src.next(), nullptr);
	EXPECT_FALSE(src.truncated());
	EXPECT_EQ(src.objectsRead(), 0u);
}

}  // namespace lsm::pipeline
