#include "lsm/sim/Route.h"

#include <mrpt/math/wrap2pi.h>

#include <algorithm>
#include <cmath>

namespace lsm::sim
{
Route::Route(const RouteSpec& spec)
{
	if (!spec.poses.empty())
	{
		const double t0 = spec.poses.front()[0];
		for (const auto& p : spec.poses) keys_.push_back({p[0] - t0, p[1], p[2], p[3] * M_PI / 180});
		return;
	}
	const auto& w = spec.waypoints;
	const double turn_rate = spec.turn_rate_dps * M_PI / 180;
	double t = 0, yaw = std::atan2(w[1].y() - w[0].y(), w[1].x() - w[0].x());
	keys_.push_back({0, w[0].x(), w[0].y(), yaw});
	for (size_t i = 1; i < w.size(); ++i)
	{
		const Eigen::Vector2d d = w[i] - w[i - 1];
		const double heading = std::atan2(d.y(), d.x());
		const double turn = mrpt::math::wrapToPi(heading - yaw);
		if (std::abs(turn) > 1e-6)
		{
			t += std::abs(turn) / turn_rate;
			yaw += turn;
			keys_.push_back({t, w[i - 1].x(), w[i - 1].y(), yaw});
		}
		t += d.norm() / spec.speed_mps;
		keys_.push_back({t, w[i].x(), w[i].y(), yaw});
	}
}

mrpt::poses::CPose2D Route::poseAt(double t) const
{
	t = std::clamp(t, 0.0, duration());
	const auto it = std::upper_bound(keys_.begin(), keys_.end(), t, [](double v, const Key& k) { return v < k.t; });
	if (it == keys_.begin()) return {keys_.front().x, keys_.front().y, keys_.front().yaw};
	if (it == keys_.end()) return {keys_.back().x, keys_.back().y, keys_.back().yaw};
	const Key& a = *(it - 1);
	const Key& b = *it;
	const double w = (b.t - a.t) > 1e-12 ? (t - a.t) / (b.t - a.t) : 0.0;
	const double dyaw = b.yaw - a.yaw;	// keys store unwrapped yaw for waypoints
	const double yaw = a.yaw + w * (std::abs(dyaw) > M_PI ? mrpt::math::wrapToPi(dyaw) : dyaw);
	return {a.x + w * (b.x - a.x), a.y + w * (b.y - a.y), mrpt::math::wrapToPi(yaw)};
}

double Route::length() const
{
	double L = 0;
	for (size_t i = 1; i < keys_.size(); ++i) L += std::hypot(keys_[i].x - keys_[i - 1].x, keys_[i].y - keys_[i - 1].y);
	return L;
}
}  // namespace lsm::sim
