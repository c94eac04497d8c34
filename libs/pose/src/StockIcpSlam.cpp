#include "StockIcpSlam.h"

#include <mrpt/poses/CPose3DPDF.h>

#include <chrono>

namespace lsm::pose::detail
{
StockIcpSlam::StockIcpSlam(const PoseEstimator::Parameters& p, mrpt::system::VerbosityLevel level) : geometry_(p.degeneracy)
{
	builder_.setMinLoggingLevel(level);
	configureStockBuilder(p, builder_);
	builder_.initialize();
}

mrpt::poses::CPose2D StockIcpSlam::current() const { return mrpt::poses::CPose2D(builder_.getCurrentPoseEstimation()->getMeanVal()); }

mrpt::poses::CPose2D StockIcpSlam::processOdometry(const mrpt::poses::CPose2D& odometry_builder, mrpt::Clock::time_point t)
{
	auto obs = mrpt::obs::CObservationOdometry::Create();
	obs->timestamp = t;
	obs->odometry = odometry_builder;
	obs->hasVelocities = false;	 // see the header: MRPT 2.5.8 NaN with straight-line velocities
	builder_.processObservation(obs);
	return current();
}

ScanUpdate StockIcpSlam::processScan(const mrpt::obs::CObservation2DRangeScan::Ptr& scan)
{
	ScanUpdate u;
	const ScanGeometry::Result g = ScanGeometry::analyze(*scan, geometry_);	 // diagnostics only, not timed
	const auto t0 = std::chrono::steady_clock::now();
	const size_t before = builder_.getCurrentlyBuiltMapSize();
	builder_.processObservation(scan);
	u.pose = current();
	u.record.t = mrpt::Clock::toDouble(scan->timestamp);
	u.record.category = g.category;
	u.record.eig_min = g.eig_min;
	u.record.eig_max = g.eig_max;
	u.record.inserted = builder_.getCurrentlyBuiltMapSize() > before;
	u.record.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
	return u;
}
}  // namespace lsm::pose::detail
