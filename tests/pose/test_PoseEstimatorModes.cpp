// PoseEstimator: odometry and file modes, queries, and the source fallbacks (issue 3 §9).
#include <gtest/gtest.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CObservationStereoImages.h>

#include <cmath>

#include "PoseTestUtils.h"
#include "TempDirTest.h"
#include "lsm/pose/PoseReport.h"

namespace
{
using lsm::pose::PoseEstimator;
using lsm::pose::PoseMode;
using mrpt::poses::CPose2D;

constexpr double kT0 = 1767225600.0;

mrpt::obs::CObservation::Ptr odometry(double t, double x, double y, double yaw_deg, const std::string& label = "ODOMETRY")
{
	auto o = mrpt::obs::CObservationOdometry::Create();
	o->timestamp = mrpt::Clock::fromDouble(kT0 + t);
	o->sensorLabel = label;
	o->odometry = CPose2D(x, y, yaw_deg * M_PI / 180);
	return o;
}

mrpt::obs::CObservation::Ptr stereo(double t)
{
	auto o = mrpt::obs::CObservationStereoImages::Create();
	o->timestamp = mrpt::Clock::fromDouble(kT0 + t);
	o->sensorLabel = "STEREO";
	return o;
}

mrpt::obs::CObservation::Ptr scan(double t)
{
	auto o = mrpt::obs::CObservation2DRangeScan::Create();
	o->timestamp = mrpt::Clock::fromDouble(kT0 + t);
	o->sensorLabel = "LIDAR";
	o->aperture = static_cast<float>(M_PI);
	o->resizeScan(181);
	for (int i = 0; i < 181; ++i)
	{
		o->setScanRange(i, 2.0f);
		o->setScanRangeValidity(i, true);
	}
	return o;
}

PoseEstimator::Parameters params(const std::string& mode)
{
	auto cfg = lsm::test::shippedPoseIni();
	cfg.write("pose", "mode", mode);
	return lsm::test::loadParams(cfg);
}

TEST(PoseEstimatorOdometry, ReproducesTheOdometryInTheMapFrameOfTheFirstReading)
{
	// Odometry starts at (5, 3) facing +y; the robot drives 1 m forward, then turns left 90 deg
	// and drives 1 m. In the map frame (first reading = identity): (1, 0, 0), then (1, 1, 90).
	PoseEstimator est(params("odometry"));
	EXPECT_TRUE(est.process(odometry(0.0, 5, 3, 90)));
	EXPECT_TRUE(est.process(odometry(1.0, 5, 4, 90)));
	EXPECT_TRUE(est.process(odometry(2.0, 4, 4, 180)));
	EXPECT_FALSE(est.process(scan(2.0)));  // odometry mode ignores scans
	EXPECT_FALSE(est.process(stereo(2.0)));
	const auto& tr = est.trajectory();
	ASSERT_EQ(tr.size(), 3u);
	EXPECT_NEAR(tr[0].t, kT0, 1e-6);
	EXPECT_NEAR(tr[1].pose.x(), 1.0, 1e-9);
	EXPECT_NEAR(tr[1].pose.y(), 0.0, 1e-9);
	EXPECT_NEAR(tr[2].pose.x(), 1.0, 1e-9);
	EXPECT_NEAR(tr[2].pose.y(), 1.0, 1e-9);
	EXPECT_NEAR(tr[2].pose.yaw(), M_PI / 2, 1e-9);
	EXPECT_EQ(est.statistics().odometry_readings, 3u);
}

TEST(PoseEstimatorOdometry, InitialPoseOffsetsTheMapFrame)
{
	auto p = params("odometry");
	p.initial_x_m = 2;
	p.initial_y_m = -1;
	p.initial_yaw_deg = 90;
	PoseEstimator est(p);
	est.process(odometry(0.0, 0, 0, 0));
	est.process(odometry(1.0, 1, 0, 0));  // 1 m forward = +y in the map
	const auto q = est.poseAt(kT0 + 1.0);
	ASSERT_TRUE(q);
	EXPECT_NEAR(q->x(), 2.0, 1e-9);
	EXPECT_NEAR(q->y(), 0.0, 1e-9);
}

TEST(PoseEstimatorOdometry, PoseAtInterpolatesAndExtrapolatesOnlyALittle)
{
	PoseEstimator est(params("odometry"));
	est.process(odometry(0.0, 0, 0, 0));
	est.process(odometry(1.0, 1, 0, 20));
	const auto mid = est.poseAt(kT0 + 0.25);
	ASSERT_TRUE(mid);
	EXPECT_NEAR(mid->x(), 0.25, 1e-9);
	EXPECT_NEAR(mid->yaw(), 5 * M_PI / 180, 1e-9);
	// 0.1 s past the last pose: constant velocity (1 m/s, 20 deg/s).
	const auto ahead = est.poseAt(kT0 + 1.1);
	ASSERT_TRUE(ahead);
	// (UNIX times in double resolve 0.24 us, hence 1e-6.)
	EXPECT_NEAR(ahead->x(), 1.1, 1e-6);
	EXPECT_NEAR(ahead->yaw(), 22 * M_PI / 180, 1e-6);
	EXPECT_FALSE(est.poseAt(kT0 + 1.3));  // beyond max_extrapolation_s = 0.2
	EXPECT_TRUE(est.poseAt(kT0 - 0.1));	 // before the first pose: held within the tolerance
	EXPECT_FALSE(est.poseAt(kT0 - 0.5));
}

TEST(PoseEstimatorOdometry, OutOfOrderAndOtherLabelsAreIgnored)
{
	auto p = params("odometry");
	p.odometry_label = "ODOMETRY";
	PoseEstimator est(p);
	EXPECT_TRUE(est.process(odometry(1.0, 0, 0, 0)));
	EXPECT_FALSE(est.process(odometry(0.5, 9, 9, 0)));
	EXPECT_FALSE(est.process(odometry(2.0, 9, 9, 0, "WHEELS2")));
	EXPECT_EQ(est.trajectory().size(), 1u);
	EXPECT_EQ(est.statistics().out_of_order, 1u);
	EXPECT_FALSE(est.process(nullptr));
}

class PoseEstimatorFile : public lsm::test::TempDirTest
{
};

TEST_F(PoseEstimatorFile, ReadsATumFileAndInterpolates)
{
	const std::string f = writeText("traj.tum",
									"# t x y z qx qy qz qw\n"
									"100.0 0 0 0 0 0 0 1\n"
									"102.0 2 4 0.2 0 0 0.7071067811865476 0.7071067811865476\n");
	auto p = params("icp");
	p.mode = "file";
	p.trajectory_file = f;
	PoseEstimator est(p);
	EXPECT_EQ(est.mode(), PoseMode::FILE);
	EXPECT_FALSE(est.process(odometry(0.0, 1, 1, 0)));	// poses come from the file only
	const auto q = est.poseAt(101.0);
	ASSERT_TRUE(q);
	EXPECT_NEAR(q->x(), 1.0, 1e-6);
	EXPECT_NEAR(q->y(), 2.0, 1e-6);
	EXPECT_NEAR(q->z(), 0.1, 1e-6);
	EXPECT_NEAR(q->yaw(), M_PI / 4, 1e-6);	// SLERP half-way to 90 deg
	EXPECT_FALSE(est.poseAt(103.0));
	EXPECT_EQ(est.trajectory().size(), 2u);
}

TEST(PoseEstimatorSources, StereoWithoutLaserFallsBackToOdometryWithAWarning)
{
	PoseEstimator est(params("icp"));
	est.setMinLoggingLevel(mrpt::system::LVL_ERROR);
	for (int i = 0; i <= 30; ++i)
	{
		est.process(odometry(0.1 * i, 0.05 * i, 0, 0));
		est.process(stereo(0.1 * i + 0.01));
	}
	EXPECT_EQ(est.mode(), PoseMode::ICP);
	EXPECT_EQ(est.effectiveMode(), PoseMode::ODOMETRY);
	ASSERT_EQ(est.warnings().size(), 1u);
	EXPECT_NE(est.warnings()[0].find("no 2D laser scans"), std::string::npos);
	const auto q = est.poseAt(kT0 + 3.0);
	ASSERT_TRUE(q);
	EXPECT_NEAR(q->x(), 1.5, 1e-9);
	EXPECT_EQ(lsm::pose::poseReport(est)["warnings"].size(), 1u);
}

TEST(PoseEstimatorSources, NeitherLaserNorOdometryIsAnError)
{
	PoseEstimator est(params("icp"));
	EXPECT_FALSE(est.process(stereo(0.0)));
	EXPECT_FALSE(est.process(stereo(1.0)));
	try
	{
		est.process(stereo(2.5));
		FAIL() << "expected an error after source_wait_s";
	}
	catch (const std::runtime_error& e)
	{
		EXPECT_NE(std::string(e.what()).find("trajectory_file"), std::string::npos) << e.what();
	}
}

TEST(PoseEstimatorSources, AShortRunDecidesAtTheEndOfItsObservations)
{
	// 1 s of stereo only, under source_wait_s = 2 s: process() never decided; the end does.
	PoseEstimator est(params("icp"));
	EXPECT_FALSE(est.process(stereo(0.0)));
	EXPECT_FALSE(est.process(stereo(1.0)));
	try
	{
		est.endOfObservations();
		FAIL() << "expected an error at the end of the observations";
	}
	catch (const std::runtime_error& e)
	{
		EXPECT_NE(std::string(e.what()).find("in any observation"), std::string::npos) << e.what();
	}
	// With odometry the short run is fine: no error, and the no-laser fallback is reported.
	PoseEstimator odo(params("icp"));
	odo.setMinLoggingLevel(mrpt::system::LVL_ERROR);
	odo.process(odometry(0.0, 0, 0, 0));
	odo.process(stereo(0.5));
	EXPECT_NO_THROW(odo.endOfObservations());
	EXPECT_EQ(odo.effectiveMode(), PoseMode::ODOMETRY);
	EXPECT_EQ(odo.warnings().size(), 1u);
	// Nothing at all observed: the same error.
	PoseEstimator none(params("icp"));
	EXPECT_THROW(none.endOfObservations(), std::runtime_error);
}

TEST_F(PoseEstimatorFile, NeitherLaserNorOdometryUsesTheTrajectoryFileIfGiven)
{
	auto p = params("icp");
	p.trajectory_file = writeText("gt.tum", "1767225600.0 0 0 0 0 0 0 1\n1767225610.0 5 0 0 0 0 0 1\n");
	PoseEstimator est(p);
	est.setMinLoggingLevel(mrpt::system::LVL_ERROR);
	est.process(stereo(0.0));
	est.process(stereo(2.5));
	EXPECT_EQ(est.effectiveMode(), PoseMode::FILE);
	EXPECT_EQ(est.warnings().size(), 1u);
	EXPECT_NEAR(est.poseAt(kT0 + 4.0)->x(), 2.0, 1e-6);
}

TEST(PoseEstimatorSources, ResolveSourcesDecidesUpFront)
{
	auto p = params("icp");
	std::string w;
	EXPECT_EQ(PoseEstimator::resolveSources(p, true, true, &w), PoseMode::ICP);
	EXPECT_TRUE(w.empty());
	EXPECT_EQ(PoseEstimator::resolveSources(p, false, true, &w), PoseMode::ODOMETRY);
	EXPECT_NE(w.find("no 2D laser scans"), std::string::npos);
	EXPECT_THROW(PoseEstimator::resolveSources(p, false, false), std::runtime_error);
	EXPECT_THROW(PoseEstimator::resolveSources(params("odometry"), true, false), std::runtime_error);
	p.trajectory_file = "gt.tum";
	EXPECT_EQ(PoseEstimator::resolveSources(p, false, false, &w), PoseMode::FILE);
}

}  // namespace
