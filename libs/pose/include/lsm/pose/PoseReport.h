#pragma once
/** @file PoseReport.h
 * The "pose" block of report.json (DESIGN §2): mode, statistics, per-scan timing, warnings and,
 * when ground truth is given, the ATE after first-pose and after rigid alignment.
 *
 * Layout: {"mode", "effective_mode", "poses", "odometry_readings", "scans", "scans_matched",
 * "scans_rejected", "scans_corridor", "scans_open", "map_insertions", "out_of_order",
 * "scan_ms": {"median", "p95", "max"}, "warnings": [...],
 * "ate": {"first_pose_aligned": {"rmse_m", "mean_m", "max_m", "n"}, "rigid_aligned": {...}}}
 * ("ate" only with truth; planar errors).
 */
#include <nlohmann/json.hpp>

#include "lsm/core/Trajectory.h"
#include "lsm/pose/PoseEstimator.h"
#include "lsm/pose/TrajectoryError.h"

namespace lsm::pose
{
/** {"rmse_m", "mean_m", "max_m", "n"}. */
nlohmann::json toJson(const AteResult& a);

/** The report block of `est`; `truth` may be null. */
nlohmann::json poseReport(const PoseEstimator& est, const TimedPoses* truth = nullptr);

}  // namespace lsm::pose
