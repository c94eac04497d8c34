#pragma once
/** @file LaserIcpSlam.h (private)
 * lsm's ICP-SLAM loop (mode `icp`): the loop of MRPT's CMetricMapBuilderICP (match each scan with
 * CICP against the map built so far from an odometry-predicted pose, insert it after enough
 * motion), written out so that (1) the result can be fused with odometry along the directions
 * where the scan is degenerate and (2) the fused pose is the state the next scan starts from.
 * CMetricMapBuilderICP keeps its pose inside a private CRobot2DPoseEstimator and offers no way
 * to correct it short of initialize(), which also resets its map.
 */
#include <mrpt/maps/CMultiMetricMap.h>
#include <mrpt/maps/CPointsMap.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/poses/CPose2D.h>

#include <optional>
#include <utility>

#include "IcpConfig.h"
#include "lsm/pose/PoseEstimator.h"

namespace lsm::pose::detail
{
struct ScanUpdate
{
	mrpt::poses::CPose2D pose;	//!< T_map_robot after the scan
	PoseEstimator::ScanRecord record;
};

class LaserIcpSlam
{
   public:
	explicit LaserIcpSlam(const PoseEstimator::Parameters& p);

	/** `predicted`: T_map_robot at the scan time from odometry (or the last pose without odometry;
	 * `has_odometry` false then disables the fusion, there being no prediction to fuse with). */
	ScanUpdate process(const mrpt::obs::CObservation2DRangeScan::Ptr& scan, const mrpt::poses::CPose2D& predicted, bool has_odometry);

	/** The fusion rule (PoseEstimator.h): heading and the strong direction from `icp`; along the
	 * weak direction e1 the odometry prediction plus w * d, where d is the point-to-line
	 * correction along e1 of the scan points whose normal is within acos(weak_min_cos) of e1,
	 * against their nearest map points, and w = I / (I + odometry_prior_points) with I the
	 * matched information sum (n.e1)^2. */
	mrpt::poses::CPose2D fuse(const mrpt::poses::CPose2D& predicted, const mrpt::poses::CPose2D& icp, const ScanGeometry::Result& g) const;

   private:
	/** Point-to-line correction along the unit map-frame direction (ex, ey) of the scan at `pose`:
	 * returns {correction [m], matched information}. */
	std::pair<double, double> lineCorrection(const mrpt::poses::CPose2D& pose, const ScanGeometry::Result& g, double ex, double ey) const;

	/** CICP of `scan` against the map from `predicted`; fills u.pose (fused) and the record. */
	void match(const mrpt::obs::CObservation2DRangeScan& scan, const mrpt::poses::CPose2D& predicted, const ScanGeometry::Result& g, bool fusing,
			   ScanUpdate& u);
	bool dueForLocalization(const mrpt::poses::CPose2D& predicted) const;
	bool dueForInsertion(const mrpt::poses::CPose2D& pose) const;
	void insert(const mrpt::obs::CObservation2DRangeScan::Ptr& scan, const mrpt::poses::CPose2D& pose, ScanUpdate& u);

	IcpConfig cfg_;
	ScanGeometry::Parameters geometry_;
	bool fuse_ = true;
	double prior_points_ = 10;
	double min_cos_ = 0.7;
	mrpt::maps::CMultiMetricMap map_;
	mrpt::maps::CMetricMap* match_with_ = nullptr;
	const mrpt::maps::CPointsMap* points_ = nullptr;  //!< for the point-to-line step (null: odometry along e1)
	std::optional<mrpt::poses::CPose2D> last_icp_, last_insertion_;
};

}  // namespace lsm::pose::detail
