#include "lsm/pose/PoseEstimator.h"

#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>

#include <cmath>
#include <stdexcept>

#include "PoseEstimatorImpl.h"

namespace lsm::pose
{
using mrpt::poses::CPose2D;

PoseEstimator::Impl::Impl(PoseEstimator& o, const Parameters& params)
	: owner(o), p(params), mode(params.poseMode()), effective(mode), initial(params.initial_x_m, params.initial_y_m, params.initial_yaw_deg * M_PI / 180)
{
	if (mode == PoseMode::FILE) useFile("");
	if (mode == PoseMode::ICP) ours = std::make_unique<detail::LaserIcpSlam>(p);
	if (mode == PoseMode::ICP_STOCK) stock = std::make_unique<detail::StockIcpSlam>(p, mrpt::system::LVL_ERROR);
}

bool PoseEstimator::Impl::process(const std::shared_ptr<mrpt::obs::CObservation>& obs)
{
	if (!obs) return false;
	const auto odo = std::dynamic_pointer_cast<mrpt::obs::CObservationOdometry>(obs);
	const auto scan = std::dynamic_pointer_cast<mrpt::obs::CObservation2DRangeScan>(obs);
	const bool isOdo = odo && p.usesOdometryLabel(odo->sensorLabel);
	const bool isScan = scan && p.usesLaserLabel(scan->sensorLabel);
	if ((isOdo || isScan) && obs->timestamp == INVALID_TIMESTAMP)
		throw std::runtime_error("pose: " + std::string(isOdo ? "odometry" : "laser scan") + " observation '" + obs->sensorLabel + "' has no timestamp");
	const double t = mrpt::Clock::toDouble(obs->timestamp);
	if (obs->timestamp == INVALID_TIMESTAMP) return false;  // not ours, and not datable
	seen_odometry |= isOdo;
	seen_laser |= isScan;
	if (!t_first) t_first = t;
	checkSources(t);
	if (effective == PoseMode::FILE || !(isOdo || isScan)) return false;
	if (isScan && mode == PoseMode::ODOMETRY) return false;
	if (t_last && t < *t_last - 1e-6)
	{
		++stats.out_of_order;
		return false;
	}
	t_last = t;
	if (isOdo) onOdometry(t, *odo);
	else onScan(t, scan);
	return true;
}

void PoseEstimator::Impl::onOdometry(double t, const mrpt::obs::CObservationOdometry& obs)
{
	++stats.odometry_readings;
	if (!odo_first)
	{
		odo_first = obs.odometry;
		// Align the odometry frame with the map at the first reading, or with the pose laser-only
		// ICP has reached when odometry starts late.
		const CPose2D start = traj.empty() ? initial : CPose2D(traj.back().pose);
		T_map_odom = start + (CPose2D() - obs.odometry);
	}
	odo_prev = odo_last;
	odo_last = OdometrySample{t, obs.odometry};
	if (stock)
	{
		const CPose2D inBuilder = CPose2D() - *odo_first + obs.odometry;  // identity at the first reading
		appendPose(t, initial + stock->processOdometry(inBuilder, obs.timestamp));
		return;
	}
	appendPose(t, T_map_odom + obs.odometry);
}

void PoseEstimator::Impl::onScan(double t, const mrpt::obs::CObservation2DRangeScan::Ptr& scan)
{
	++stats.scans;
	detail::ScanUpdate u;
	if (stock)
	{
		u = stock->processScan(scan);
		u.pose = initial + u.pose;
	}
	else
	{
		const bool hasOdo = odo_last.has_value();
		const CPose2D odoNow = hasOdo ? odometryAt(t) : CPose2D();
		const CPose2D predicted = hasOdo ? T_map_odom + odoNow : (traj.empty() ? initial : CPose2D(traj.back().pose));
		u = ours->process(scan, predicted, hasOdo);
		if (hasOdo) T_map_odom = u.pose + (CPose2D() - odoNow);  // ICP continues from the fused pose
	}
	appendPose(t, u.pose);
	record(u.record);
}

CPose2D PoseEstimator::Impl::odometryAt(double t) const
{
	const double dt = std::min(t - odo_last->t, p.max_extrapolation_s);
	if (dt <= 0 || !odo_prev || odo_last->t - odo_prev->t <= 1e-9) return odo_last->odo;
	const CPose2D inc = odo_last->odo - odo_prev->odo;
	const double k = dt / (odo_last->t - odo_prev->t);
	return odo_last->odo + CPose2D(inc.x() * k, inc.y() * k, inc.phi() * k);
}

void PoseEstimator::Impl::appendPose(double t, const CPose2D& T_map_robot)
{
	const mrpt::poses::CPose3D pose(T_map_robot);
	if (!traj.empty() && std::abs(traj.back().t - t) < 1e-9) traj.back().pose = pose;
	else traj.push_back({t, pose});
}

void PoseEstimator::Impl::record(const PoseEstimator::ScanRecord& r)
{
	stats.scans_matched += r.matched;
	stats.scans_rejected += r.matched && !r.accepted;
	stats.scans_corridor += r.category == ScanGeometry::Category::CORRIDOR;
	stats.scans_open += r.category == ScanGeometry::Category::OPEN;
	stats.map_insertions += r.inserted;
	stats.scan_log.push_back(r);
}

PoseEstimator::PoseEstimator() : PoseEstimator(Parameters()) {}

PoseEstimator::PoseEstimator(const Parameters& params) : mrpt::system::COutputLogger("lsm::pose::PoseEstimator")
{
	impl_ = std::make_unique<Impl>(*this, params);
}

PoseEstimator::~PoseEstimator() = default;

bool PoseEstimator::process(const std::shared_ptr<mrpt::obs::CObservation>& obs) { return impl_->process(obs); }

bool PoseEstimator::processAction(const mrpt::obs::CActionCollection& acts)
{
	const auto mv = acts.getBestMovementEstimation();
	if (!mv || !mv->poseChange) return false;
	impl_->action_odometry = impl_->action_odometry + mv->poseChange->getMeanVal();
	auto obs = mrpt::obs::CObservationOdometry::Create();
	obs->timestamp = mv->timestamp;
	obs->sensorLabel = impl_->p.odometry_label;
	obs->odometry = impl_->action_odometry;
	return impl_->process(obs);
}
}  // namespace lsm::pose
