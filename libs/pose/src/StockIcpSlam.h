#pragma once
/** @file StockIcpSlam.h (private)
 * Mode `icp_stock`: MRPT's CMetricMapBuilderICP as the icp-slam app runs it, fed observation by
 * observation (processObservation), for comparison with lsm's loop.
 *
 * MRPT 2.5.8 workaround: odometry is passed with hasVelocities = false. With velocities, the
 * builder's CRobot2DPoseEstimator::extrapolateRobotPose() divides vx by omega when vy is ~0
 * ("Ackermann arc"), which for straight driving (omega exactly 0) turns the pose into NaN.
 */
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/slam/CMetricMapBuilderICP.h>

#include "LaserIcpSlam.h"
#include "lsm/pose/PoseEstimator.h"

namespace lsm::pose::detail
{
class StockIcpSlam
{
   public:
	StockIcpSlam(const PoseEstimator::Parameters& p, mrpt::system::VerbosityLevel level);

	/** `odometry_builder`: the odometry pose in the builder's frame; returns the builder's pose. */
	mrpt::poses::CPose2D processOdometry(const mrpt::poses::CPose2D& odometry_builder, mrpt::Clock::time_point t);
	ScanUpdate processScan(const mrpt::obs::CObservation2DRangeScan::Ptr& scan);

   private:
	mrpt::poses::CPose2D current() const;

	mrpt::slam::CMetricMapBuilderICP builder_;
	ScanGeometry::Parameters geometry_;
};

}  // namespace lsm::pose::detail
