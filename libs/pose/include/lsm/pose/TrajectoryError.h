#pragma once
/** @file TrajectoryError.h
 * Absolute trajectory error (ATE) of an estimated trajectory against ground truth, and the two
 * alignments it is reported after (DESIGN §2 report.json): the first pose (both trajectories
 * start at the same pose, what a map built from the estimate sees) and the least-squares rigid
 * transform (Umeyama without scale: the error shape, independent of the start).
 *
 * Matching: every truth pose whose time lies within the estimate's time span is compared with
 * the estimate interpolated at that time (lsm::interpolatePose); translation only.
 * Pure functions; thread-safe.
 */
#include <cstddef>

#include "lsm/core/Trajectory.h"

namespace lsm::pose
{
struct AteResult
{
	double rmse_m = 0;	//!< root mean square of the position errors [m]
	double mean_m = 0;	//!< mean position error [m]
	double max_m = 0;  //!< largest position error [m]
	size_t n = 0;  //!< matched poses (0: nothing overlaps in time; the other fields are then 0)
};

/** ATE of `est` against `truth`; `planar` compares x, y only, else x, y, z. */
AteResult ate(const TimedPoses& est, const TimedPoses& truth, bool planar = true);

/** `est` moved rigidly so that it equals `truth` at the first truth time it covers. Returns `est`
 * unchanged when the two do not overlap in time. */
TimedPoses alignToFirstPose(const TimedPoses& est, const TimedPoses& truth);

/** `est` moved by the rigid transform that minimises the squared position errors against
 * `truth` at the matched times (planar: x, y and yaw only; else full 3D). Needs >= 2 matches
 * (planar) or 3 (3D), else returns `est` unchanged. */
TimedPoses alignRigid(const TimedPoses& est, const TimedPoses& truth, bool planar = true);

}  // namespace lsm::pose
