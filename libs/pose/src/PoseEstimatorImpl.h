#pragma once
/** @file PoseEstimatorImpl.h (private)  State of PoseEstimator, shared by its .cpp files. */
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/poses/CPose2D.h>

#include <memory>
#include <optional>

#include "LaserIcpSlam.h"
#include "StockIcpSlam.h"
#include "lsm/pose/PoseEstimator.h"

namespace lsm::pose
{
struct OdometrySample
{
	double t = 0;
	mrpt::poses::CPose2D odo;  //!< raw odometry (the odometry frame)
};

struct PoseEstimator::Impl
{
	Impl(PoseEstimator& owner, const Parameters& p);

	/** @name Feeding (PoseEstimator.cpp) @{ */
	bool process(const std::shared_ptr<mrpt::obs::CObservation>& obs);
	void onOdometry(double t, const mrpt::obs::CObservationOdometry& obs);
	void onScan(double t, const mrpt::obs::CObservation2DRangeScan::Ptr& scan);
	/** Raw odometry at time t: the last reading, extrapolated at constant velocity up to max_extrapolation_s. */
	mrpt::poses::CPose2D odometryAt(double t) const;
	void appendPose(double t, const mrpt::poses::CPose2D& T_map_robot);
	void record(const PoseEstimator::ScanRecord& r);
	/** @} */

	/** @name Sources (PoseEstimatorSources.cpp) @{ */
	/** Called for every observation after the seen-flags are updated: fallbacks and the error. */
	/** The fallbacks once observations span source_wait_s, or at the end of the observations. */
	void checkSources(double t, bool end_of_observations = false);
	void warn(const std::string& msg);
	void useFile(const std::string& why);
	/** @} */

	PoseEstimator& owner;
	Parameters p;
	PoseMode mode;
	PoseMode effective;
	mrpt::poses::CPose2D initial;  //!< T_map_robot at the first reading
	TimedPoses traj;
	Statistics stats;
	std::vector<std::string> warnings;

	std::optional<double> t_first, t_last;
	bool seen_laser = false, seen_odometry = false, warned_no_laser = false;

	std::optional<OdometrySample> odo_last, odo_prev;
	std::optional<mrpt::poses::CPose2D> odo_first;
	mrpt::poses::CPose2D T_map_odom;  //!< re-anchored at every scan (icp)
	mrpt::poses::CPose2D action_odometry;  //!< accumulated CActionRobotMovement2D increments

	std::unique_ptr<detail::LaserIcpSlam> ours;
	std::unique_ptr<detail::StockIcpSlam> stock;
};

}  // namespace lsm::pose
