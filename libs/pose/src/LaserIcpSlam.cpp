#include "LaserIcpSlam.h"

#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/maps/CPointsMap.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/poses/CPosePDF.h>
#include <mrpt/slam/CICP.h>

#include <chrono>
#include <cmath>
#include <stdexcept>

namespace lsm::pose::detail
{
LaserIcpSlam::LaserIcpSlam(const PoseEstimator::Parameters& p)
	: cfg_(makeIcpConfig(p)), geometry_(p.degeneracy), fuse_(p.fuse_degenerate), prior_points_(p.odometry_prior_points), min_cos_(p.weak_min_cos)
{
	map_.setListOfMaps(cfg_.maps);
	for (const auto& m : map_.maps)
	{
		const bool wanted = cfg_.matchAgainstTheGrid ? IS_CLASS(*m, mrpt::maps::COccupancyGridMap2D) : IS_DERIVED(*m, mrpt::maps::CPointsMap);
		if (wanted && !match_with_) match_with_ = m.get();
		if (!points_ && IS_DERIVED(*m, mrpt::maps::CPointsMap)) points_ = dynamic_cast<const mrpt::maps::CPointsMap*>(m.get());
	}
	if (!match_with_) throw std::runtime_error("[" + p.icp_slam_section + "]: the map definitions create no map to match scans against");
}

bool LaserIcpSlam::dueForLocalization(const mrpt::poses::CPose2D& predicted) const
{
	if (!last_icp_) return true;
	const mrpt::poses::CPose2D d = predicted - *last_icp_;
	return d.norm() >= cfg_.localizationLinDistance || std::abs(d.phi()) >= cfg_.localizationAngDistance;
}

bool LaserIcpSlam::dueForInsertion(const mrpt::poses::CPose2D& pose) const
{
	if (!last_insertion_) return true;
	const mrpt::poses::CPose2D d = pose - *last_insertion_;
	return d.norm() >= cfg_.insertionLinDistance || std::abs(d.phi()) >= cfg_.insertionAngDistance;
}

void LaserIcpSlam::insert(const mrpt::obs::CObservation2DRangeScan::Ptr& scan, const mrpt::poses::CPose2D& pose, ScanUpdate& u)
{
	const mrpt::poses::CPose3D pose3(pose);
	map_.insertObservationPtr(scan, pose3);
	last_insertion_ = pose;
	u.record.inserted = true;
}

std::pair<double, double> LaserIcpSlam::lineCorrection(const mrpt::poses::CPose2D& pose, const ScanGeometry::Result& g, double ex,
														 double ey) const
{
	if (!points_ || points_->empty()) return {0.0, 0.0};
	const double c = std::cos(pose.phi()), s = std::sin(pose.phi());
	double delta = 0, info = 0;
	// Gauss-Newton on the along-e1 offset, the pairing gate shrinking like CICP's (thresholdDist * ALFA^k).
	const double shrink = std::max(cfg_.icp.ALFA, 0.5);
	for (double gate = cfg_.icp.thresholdDist; gate >= cfg_.icp.smallestThresholdDist * 0.999; gate *= shrink)
	{
		double num = 0;
		info = 0;
		for (size_t i = 0; i < g.normals.size(); ++i)
		{
			const double nx = c * g.normals[i].x - s * g.normals[i].y, ny = s * g.normals[i].x + c * g.normals[i].y;
			const double a = nx * ex + ny * ey;
			if (std::abs(a) < min_cos_) continue;  // wall points across e1 would bring back ICP's slide
			const float px = static_cast<float>(pose.x() + c * g.normal_points[i].x - s * g.normal_points[i].y + delta * ex);
			const float py = static_cast<float>(pose.y() + s * g.normal_points[i].x + c * g.normal_points[i].y + delta * ey);
			float mx = 0, my = 0, d2 = 0;
			points_->kdTreeClosestPoint2D(px, py, mx, my, d2);
			if (d2 > gate * gate) continue;
			num += a * (nx * (mx - px) + ny * (my - py));
			info += a * a;
		}
		if (info > 1e-9) delta += num / info;
	}
	return {delta, info};
}

mrpt::poses::CPose2D LaserIcpSlam::fuse(const mrpt::poses::CPose2D& predicted, const mrpt::poses::CPose2D& icp, const ScanGeometry::Result& g) const
{
	// Eigen-directions of the scan's translation information, rotated into the map frame.
	const double a = g.weak_dir_rad + icp.phi();
	const double e1x = std::cos(a), e1y = std::sin(a), e2x = -e1y, e2y = e1x;
	const double dx = icp.x() - predicted.x(), dy = icp.y() - predicted.y();
	const double c2 = dx * e2x + dy * e2y;
	const mrpt::poses::CPose2D base(predicted.x() + c2 * e2x, predicted.y() + c2 * e2y, icp.phi());
	const auto [d1, info] = lineCorrection(base, g, e1x, e1y);
	const double w1 = info + prior_points_ > 0 ? info / (info + prior_points_) : 1.0;
	return {base.x() + w1 * d1 * e1x, base.y() + w1 * d1 * e1y, icp.phi()};
}

void LaserIcpSlam::match(const mrpt::obs::CObservation2DRangeScan& scan, const mrpt::poses::CPose2D& predicted, const ScanGeometry::Result& g,
						 bool fusing, ScanUpdate& u)
{
	mrpt::maps::CSimplePointsMap sensed;  // robot frame, as CMetricMapBuilderICP builds it
	sensed.insertionOptions.minDistBetweenLaserPoints = 0.02f;
	sensed.insertionOptions.also_interpolate = false;
	sensed.insertObservation(scan);
	if (sensed.empty()) return;
	mrpt::slam::CICP icp(cfg_.icp);
	mrpt::slam::CICP::TReturnInfo info;
	const auto pdf = icp.Align(match_with_, &sensed, predicted, info);
	u.record.matched = true;
	u.record.goodness = info.goodness;
	u.record.accepted = info.goodness > cfg_.minICPgoodnessToAccept;
	if (!u.record.accepted) return;
	const mrpt::poses::CPose2D est = pdf->getMeanVal();
	u.pose = fusing ? fuse(predicted, est, g) : est;
	last_icp_ = u.pose;
}

ScanUpdate LaserIcpSlam::process(const mrpt::obs::CObservation2DRangeScan::Ptr& scan, const mrpt::poses::CPose2D& predicted, bool has_odometry)
{
	const auto t0 = std::chrono::steady_clock::now();
	ScanUpdate u;
	u.pose = predicted;
	u.record.t = mrpt::Clock::toDouble(scan->timestamp);
	const ScanGeometry::Result g = ScanGeometry::analyze(*scan, geometry_);
	u.record.category = g.category;
	u.record.eig_min = g.eig_min;
	u.record.eig_max = g.eig_max;
	const bool fusing = fuse_ && has_odometry;
	const bool skip = match_with_->isEmpty() || !dueForLocalization(predicted) || (fusing && g.category == ScanGeometry::Category::OPEN);
	if (!skip) match(*scan, predicted, g, fusing, u);
	// Insert like CMetricMapBuilderICP: into an empty map always, else after enough motion unless
	// the match was rejected.
	const bool rejected = u.record.matched && !u.record.accepted;
	if (match_with_->isEmpty() || (!rejected && dueForInsertion(u.pose))) insert(scan, u.pose, u);
	u.record.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
	return u;
}
}  // namespace lsm::pose::detail
