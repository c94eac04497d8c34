#pragma once
/** @file Route.h  The true robot motion of a scene: planar poses (x, y, yaw) as a function of time. */
#include <mrpt/poses/CPose2D.h>

#include <vector>

#include "lsm/sim/Scene.h"

namespace lsm::sim
{
class Route
{
   public:
	/** Waypoints become drive-straight segments at speed_mps with in-place turns at turn_rate_dps
	 * (the robot starts facing the first segment); timed poses are interpolated linearly. */
	explicit Route(const RouteSpec& spec);

	double duration() const { return keys_.back().t; }
	/** True planar pose T_map_robot at time t in [0, duration()] (clamped outside). */
	mrpt::poses::CPose2D poseAt(double t) const;
	/** Length of the path [m]. */
	double length() const;

   private:
	struct Key
	{
		double t, x, y, yaw;
	};
	std::vector<Key> keys_;
};

}  // namespace lsm::sim
