// LaserSimulator against analytic wall distances; OdometrySimulator drift statistics as configured.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "SimTestScenes.h"
#include "lsm/sim/SceneIndex.h"
#include "lsm/sim/SensorSimulators.h"

namespace lsm::sim
{
namespace
{
constexpr double kDeg = M_PI / 180.0;
/** Inner faces of the room's walls: x = +-kHalf, y = +-kHalf. */
constexpr double kHalf = 2.9;

/** Distance from (ox, oy) along world angle a to the inner wall faces of the room. */
double roomRange(double ox, double oy, double a)
{
	double t = std::numeric_limits<double>::infinity();
	const double c = std::cos(a), s = std::sin(a);
	if (std::abs(c) > 1e-12) t = std::min(t, ((c > 0 ? kHalf : -kHalf) - ox) / c);
	if (std::abs(s) > 1e-12) t = std::min(t, ((s > 0 ? kHalf : -kHalf) - oy) / s);
	return t;
}

double stddev(const std::vector<double>& v)
{
	const double m = std::accumulate(v.begin(), v.end(), 0.0) / v.size();
	double s2 = 0;
	for (double x : v) s2 += (x - m) * (x - m);
	return std::sqrt(s2 / (v.size() - 1));
}
}  // namespace

class LaserTest : public test::SceneFileTest
{
   protected:
	void SetUp() override
	{
		SceneFileTest::SetUp();
		// A 6 x 6 m room of 0.2 m thick walls centred on x, y = +-3: inner faces at +-2.9.
		scene_ = load(test::sceneText(R"(  - {type: ground, rect: [-4, -4, 4, 4]}
  - {type: wall, from: [-3, -3], to: [3, -3], thickness: 0.2, height: 2.5}
  - {type: wall, from: [3, -3], to: [3, 3], thickness: 0.2, height: 2.5}
  - {type: wall, from: [3, 3], to: [-3, 3], thickness: 0.2, height: 2.5}
  - {type: wall, from: [-3, 3], to: [-3, -3], thickness: 0.2, height: 2.5}
)",
									  "", "[-4, -4, 4, 4]"));
		index_ = std::make_unique<SceneIndex>(scene_);
		params_ = test::shippedParameters().laser;
		params_.aperture_deg = 180;
		params_.resolution_deg = 0.5;
		params_.x_m = 0.25;
		params_.z_m = 0.4;
	}
	Scene scene_;
	std::unique_ptr<SceneIndex> index_;
	LaserParams params_;
};

TEST_F(LaserTest, TrueRangesEqualAnalyticWallDistances)
{
	const LaserSimulator laser(*index_, params_);
	for (const auto& pose : {mrpt::poses::CPose2D(0.5, -0.3, 30 * kDeg), mrpt::poses::CPose2D(-1.2, 2.0, -135 * kDeg)})
	{
		SCOPED_TRACE(pose.asString());
		const auto r = laser.trueRanges(pose);
		ASSERT_EQ(r.size(), 361u);	// 180 / 0.5 + 1 rays, both ends included
		const double ox = pose.x() + 0.25 * std::cos(pose.phi()), oy = pose.y() + 0.25 * std::sin(pose.phi());
		for (size_t i = 0; i < r.size(); ++i)
		{
			// MRPT's angle of ray i (CObservation2DRangeScan::getScanAngle, right to left).
			const double bearing = -M_PI / 2 + i * M_PI / 360;
			EXPECT_NEAR(r[i], roomRange(ox, oy, pose.phi() + bearing), 1e-4) << "ray " << i;
		}
	}
}

TEST_F(LaserTest, ScanFieldsAndInvalidRaysBeyondMaxRange)
{
	params_.max_range_m = 3.0;	// the room's corners are farther than this
	params_.range_sigma_m = 0.01;
	const LaserSimulator laser(*index_, params_);
	const mrpt::poses::CPose2D pose(0.5, -0.3, 30 * kDeg);
	const auto t = mrpt::Clock::fromDouble(1767225601.5);
	const auto obs = laser.scan(pose, t, 42);
	EXPECT_EQ(obs->sensorLabel, params_.sensor_label);
	EXPECT_EQ(obs->timestamp, t);
	EXPECT_FLOAT_EQ(obs->aperture, static_cast<float>(M_PI));
	EXPECT_TRUE(obs->rightToLeft);
	EXPECT_FLOAT_EQ(obs->maxRange, 3.0f);
	EXPECT_FLOAT_EQ(obs->stdError, 0.01f);
	EXPECT_EQ(obs->sensorPose, mrpt::poses::CPose3D(0.25, 0, 0.4, 0, 0, 0));
	ASSERT_EQ(obs->getScanSize(), 361u);
	const auto truth = laser.trueRanges(pose);
	const double ox = pose.x() + 0.25 * std::cos(pose.phi()), oy = pose.y() + 0.25 * std::sin(pose.phi());
	std::vector<double> residuals;
	int invalid = 0;
	for (size_t i = 0; i < obs->getScanSize(); ++i)
	{
		EXPECT_NEAR(obs->getScanAngle(i), -M_PI / 2 + i * M_PI / 360, 1e-6) << "ray " << i;
		const double d = roomRange(ox, oy, pose.phi() + obs->getScanAngle(i));
		if (d > 3.0 + 1e-3)
		{
			EXPECT_FALSE(obs->getScanRangeValidity(i)) << "ray " << i << " at " << d << " m";
			EXPECT_FLOAT_EQ(truth[i], 4.0f) << "noise-free range of a miss is max_range_m + 1";
			EXPECT_FLOAT_EQ(obs->getScanRange(i), 3.0f);
			++invalid;
		}
		else if (d < 3.0 - 1e-3)
		{
			ASSERT_TRUE(obs->getScanRangeValidity(i)) << "ray " << i << " at " << d << " m";
			residuals.push_back(obs->getScanRange(i) - d);
			EXPECT_LT(std::abs(residuals.back()), 0.05) << "ray " << i;
		}
	}
	EXPECT_GT(invalid, 10);
	ASSERT_GT(residuals.size(), 100u);
	EXPECT_NEAR(stddev(residuals), 0.01, 0.0025);
	// Deterministic in the seed.
	const auto again = laser.scan(pose, t, 42), other = laser.scan(pose, t, 43);
	int same = 0, differ = 0;
	for (size_t i = 0; i < obs->getScanSize(); ++i)
	{
		same += obs->getScanRange(i) == again->getScanRange(i);
		differ += obs->getScanRange(i) != other->getScanRange(i);
	}
	EXPECT_EQ(same, 361);
	EXPECT_GT(differ, 300 - invalid);
}

namespace
{
OdometryParams onlyDrift(double sigma_xy, double sigma_yaw_deg, double scale, double bias_deg_per_m)
{
	OdometryParams p = test::shippedParameters().odometry;
	p.sigma_xy_per_sqrt_m = sigma_xy;
	p.sigma_yaw_deg_per_sqrt_m = sigma_yaw_deg;
	p.scale_error = scale;
	p.yaw_bias_deg_per_m = bias_deg_per_m;
	return p;
}

/** Odometry pose after driving 10 m straight along +x from the origin in 0.1 m steps. */
mrpt::poses::CPose2D driveTenMetres(const OdometryParams& p, uint64_t seed)
{
	OdometrySimulator odo(p, seed);
	mrpt::poses::CPose2D last;
	for (int k = 0; k <= 100; ++k) last = odo.update(mrpt::poses::CPose2D(0.1 * k, 0, 0));
	return last;
}
}  // namespace

TEST(Odometry, LateralErrorGrowsWithSqrtOfDistance)
{
	const double sigma = 0.02;
	std::vector<double> lateral, forward;
	for (uint64_t seed = 1; seed <= 300; ++seed)
	{
		const auto p = driveTenMetres(onlyDrift(sigma, 0, 0, 0), seed);
		lateral.push_back(p.y());
		forward.push_back(p.x() - 10.0);
		ASSERT_EQ(p.phi(), 0.0);  // no heading noise configured
	}
	// 100 steps of N(0, sigma^2 * 0.1) per axis: std sigma * sqrt(10) after 10 m.
	const double expected = sigma * std::sqrt(10.0);
	EXPECT_NEAR(stddev(lateral), expected, 0.15 * expected);
	EXPECT_NEAR(stddev(forward), expected, 0.15 * expected);
}

TEST(Odometry, HeadingErrorGrowsWithSqrtOfDistance)
{
	std::vector<double> heading;
	for (uint64_t seed = 1; seed <= 300; ++seed) heading.push_back(driveTenMetres(onlyDrift(0, 0.5, 0, 0), seed).phi() / kDeg);
	const double expected = 0.5 * std::sqrt(10.0);	// deg
	EXPECT_NEAR(stddev(heading), expected, 0.15 * expected);
}

TEST(Odometry, ScaleErrorIsExact)
{
	const auto p = driveTenMetres(onlyDrift(0, 0, 0.013, 0), 5);
	EXPECT_NEAR(p.x() - 10.0, 0.013 * 10.0, 1e-9);
	EXPECT_NEAR(p.y(), 0.0, 1e-12);
	EXPECT_NEAR(p.phi(), 0.0, 1e-12);
}

TEST(Odometry, YawBiasIsExact)
{
	const double bias = 0.7;  // deg per m
	const auto p = driveTenMetres(onlyDrift(0, 0, 0, bias), 5);
	EXPECT_NEAR(p.phi(), bias * kDeg * 10.0, 1e-9);
	// Each 0.1 m step is driven along the heading accumulated so far: x = sum 0.1 cos(k b 0.1).
	double x = 0, y = 0;
	for (int k = 0; k < 100; ++k) x += 0.1 * std::cos(k * bias * kDeg * 0.1), y += 0.1 * std::sin(k * bias * kDeg * 0.1);
	EXPECT_NEAR(p.x(), x, 1e-9);
	EXPECT_NEAR(p.y(), y, 1e-9);
}

TEST(Odometry, NoiseFreeOdometryFollowsTheTruthFromTheFirstPose)
{
	OdometrySimulator odo(onlyDrift(0, 0, 0, 0), 1);
	// The odometry frame is the map frame at the first call.
	const mrpt::poses::CPose2D first(2.0, 3.0, 0.5);
	EXPECT_EQ(odo.update(first), first);
	mrpt::poses::CPose2D truth, last;
	for (int k = 1; k <= 40; ++k)
	{
		const double a = 0.5 + k * 0.05;
		truth = mrpt::poses::CPose2D(2.0 + std::sin(a) - std::sin(0.5), 3.0 - std::cos(a) + std::cos(0.5), a);
		last = odo.update(truth);
	}
	EXPECT_NEAR(last.x(), truth.x(), 1e-12);
	EXPECT_NEAR(last.y(), truth.y(), 1e-12);
	EXPECT_NEAR(last.phi(), truth.phi(), 1e-12);
	const auto obs = odo.observation(mrpt::Clock::fromDouble(10.0), mrpt::math::TTwist2D(0.5, 0, 0.1));
	EXPECT_EQ(obs->sensorLabel, test::shippedParameters().odometry.sensor_label);
	EXPECT_EQ(obs->timestamp, mrpt::Clock::fromDouble(10.0));
	EXPECT_EQ(obs->odometry, last);
	EXPECT_TRUE(obs->hasVelocities);
	EXPECT_DOUBLE_EQ(obs->velocityLocal.vx, 0.5);
	EXPECT_DOUBLE_EQ(obs->velocityLocal.omega, 0.1);
}
}  // namespace lsm::sim
