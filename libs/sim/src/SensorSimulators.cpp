#include "lsm/sim/SensorSimulators.h"

#include <cmath>

namespace lsm::sim
{
LaserSimulator::LaserSimulator(const SceneIndex& index, const LaserParams& params) : index_(index), p_(params) {}

double LaserSimulator::bearing(int i) const
{
	const double ap = p_.aperture_deg * M_PI / 180;
	const int n = p_.rayCount();
	return -0.5 * ap + i * (n > 1 ? ap / (n - 1) : 0.0);
}

std::vector<float> LaserSimulator::trueRanges(const mrpt::poses::CPose2D& T) const
{
	const int n = p_.rayCount();
	std::vector<float> out(n);
	const double c = std::cos(T.phi()), s = std::sin(T.phi());
	const Eigen::Vector3d o(T.x() + c * p_.x_m, T.y() + s * p_.x_m, p_.z_m);
	for (int i = 0; i < n; ++i)
	{
		const double a = T.phi() + bearing(i);
		SurfaceHit h;
		const bool hit = index_.cast(o, Eigen::Vector3d(std::cos(a), std::sin(a), 0.0), p_.max_range_m, h);
		out[i] = hit ? static_cast<float>(h.t) : static_cast<float>(p_.max_range_m + 1.0);
	}
	return out;
}

mrpt::obs::CObservation2DRangeScan::Ptr LaserSimulator::scan(const mrpt::poses::CPose2D& T, mrpt::Clock::time_point t, uint64_t seed) const
{
	auto obs = mrpt::obs::CObservation2DRangeScan::Create();
	obs->sensorLabel = p_.sensor_label;
	obs->timestamp = t;
	obs->aperture = static_cast<float>(p_.aperture_deg * M_PI / 180);
	obs->rightToLeft = true;
	obs->maxRange = static_cast<float>(p_.max_range_m);
	obs->stdError = static_cast<float>(p_.range_sigma_m);
	obs->sensorPose = mrpt::poses::CPose3D(p_.x_m, 0, p_.z_m, 0, 0, 0);
	const auto ranges = trueRanges(T);
	obs->resizeScan(ranges.size());
	std::mt19937_64 rng(seed);
	std::normal_distribution<float> noise(0.0f, static_cast<float>(p_.range_sigma_m));
	for (size_t i = 0; i < ranges.size(); ++i)
	{
		const bool valid = ranges[i] <= p_.max_range_m;
		const float r = valid ? std::max(0.0f, ranges[i] + noise(rng)) : static_cast<float>(p_.max_range_m);
		obs->setScanRange(i, r);
		obs->setScanRangeValidity(i, valid);
	}
	return obs;
}

OdometrySimulator::OdometrySimulator(const OdometryParams& params, uint64_t seed) : p_(params), rng_(seed) {}

mrpt::poses::CPose2D OdometrySimulator::update(const mrpt::poses::CPose2D& true_pose)
{
	if (first_)
	{
		first_ = false;
		last_true_ = odo_ = true_pose;
		return odo_;
	}
	const mrpt::poses::CPose2D inc = true_pose - last_true_;
	last_true_ = true_pose;
	const double ds = std::hypot(inc.x(), inc.y());
	std::normal_distribution<double> n01(0.0, 1.0);
	const double sxy = p_.sigma_xy_per_sqrt_m * std::sqrt(ds), syaw = p_.sigma_yaw_deg_per_sqrt_m * M_PI / 180 * std::sqrt(ds);
	const mrpt::poses::CPose2D noisy(inc.x() * (1 + p_.scale_error) + sxy * n01(rng_), inc.y() * (1 + p_.scale_error) + sxy * n01(rng_),
									 inc.phi() + p_.yaw_bias_deg_per_m * M_PI / 180 * ds + syaw * n01(rng_));
	odo_ = odo_ + noisy;
	return odo_;
}

mrpt::obs::CObservationOdometry::Ptr OdometrySimulator::observation(mrpt::Clock::time_point t, const mrpt::math::TTwist2D& v) const
{
	auto obs = mrpt::obs::CObservationOdometry::Create();
	obs->sensorLabel = p_.sensor_label;
	obs->timestamp = t;
	obs->odometry = odo_;
	obs->hasVelocities = true;
	obs->velocityLocal = v;
	return obs;
}
}  // namespace lsm::sim
