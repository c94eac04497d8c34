#pragma once
/** @file Trajectory.h
 * Timed poses and the TUM trajectory format (`t x y z qx qy qz qw`, one pose a line, '#' comments),
 * plus frame helpers (DESIGN §4: robot x forward, y left, z up; camera z forward, x right, y down).
 */
#include <mrpt/poses/CPose3D.h>

#include <optional>
#include <string>
#include <vector>

namespace lsm
{
struct TimedPose
{
	double t = 0;  //!< seconds (UNIX time or relative; consistent within one file)
	mrpt::poses::CPose3D pose;	//!< T_map_robot
};

using TimedPoses = std::vector<TimedPose>;

/** Writes a TUM file atomically; throws naming the file. */
void writeTum(const std::string& path, const TimedPoses& poses);
/** Reads a TUM file; throws naming the file and line on malformed or non-finite values, or when
 * timestamps do not increase. */
TimedPoses readTum(const std::string& path);

/** Pose at time t by linear interpolation of translation and SLERP of rotation; nullopt outside
 * [first.t, last.t] (no extrapolation). `poses` must be sorted by time. */
std::optional<mrpt::poses::CPose3D> interpolatePose(const TimedPoses& poses, double t);

/** T_robot_cam of a camera at (x, y, z) on the robot, looking along robot yaw `yaw_rad`, pitched
 * down by `pitch_down_rad` and rolled by `roll_rad` about its optical axis, in MRPT's camera axis
 * convention (z forward, x right, y down). */
mrpt::poses::CPose3D cameraPoseOnRobot(double x, double y, double z, double yaw_rad, double pitch_down_rad, double roll_rad = 0);

/** True if every component of the pose is finite. */
bool isFinitePose(const mrpt::poses::CPose3D& p);

}  // namespace lsm
