#pragma once
/** @file SensorSimulators.h  The 2D laser and the wheel odometry of lsm-sim. */
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/poses/CPose2D.h>

#include <random>
#include <vector>

#include "lsm/sim/SceneIndex.h"
#include "lsm/sim/SimParameters.h"

namespace lsm::sim
{
/** A horizontal scanner at LaserParams::z_m, rays ordered right to left (MRPT convention). */
class LaserSimulator
{
   public:
	LaserSimulator(const SceneIndex& index, const LaserParams& params);
	/** Noise-free ranges at T_map_robot; max_range_m + 1 where nothing is hit. */
	std::vector<float> trueRanges(const mrpt::poses::CPose2D& T_map_robot) const;
	/** A full observation with range noise (deterministic in `seed`). */
	mrpt::obs::CObservation2DRangeScan::Ptr scan(const mrpt::poses::CPose2D& T_map_robot, mrpt::Clock::time_point t, uint64_t seed) const;
	/** Bearing of ray i in the sensor frame [rad]. */
	double bearing(int i) const;

   private:
	const SceneIndex& index_;
	LaserParams p_;
};

/** Dead reckoning from noisy increments of the true motion: per step of length ds, translation
 * noise N(0, sigma_xy^2 ds) per axis, heading noise N(0, sigma_yaw^2 ds) plus yaw_bias * ds, and
 * the forward increment scaled by (1 + scale_error). The odometry frame equals the map frame at
 * the first call. */
class OdometrySimulator
{
   public:
	OdometrySimulator(const OdometryParams& params, uint64_t seed);
	/** Advances to the new true pose and returns the odometry pose. */
	mrpt::poses::CPose2D update(const mrpt::poses::CPose2D& true_pose);
	mrpt::obs::CObservationOdometry::Ptr observation(mrpt::Clock::time_point t, const mrpt::math::TTwist2D& true_velocity_local) const;

   private:
	OdometryParams p_;
	std::mt19937_64 rng_;
	bool first_ = true;
	mrpt::poses::CPose2D last_true_, odo_;
};

}  // namespace lsm::sim
