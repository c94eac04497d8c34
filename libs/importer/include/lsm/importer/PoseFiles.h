#pragma once
/** @file PoseFiles.h  Timestamp and pose files of stereo datasets (KITTI times.txt and poses). */
#include <mrpt/poses/CPose3D.h>

#include <string>
#include <vector>

namespace lsm::importer
{
/** One time [s] a line ('#' comments, blank lines skipped); throws naming file and line for a
 * malformed or non-finite value or times that do not increase. */
std::vector<double> readTimesFile(const std::string& path);

/** KITTI poses: per line 12 numbers, the row-major 3x4 pose of camera 0 in the first camera-0
 * frame; throws naming file and line. */
std::vector<mrpt::poses::CPose3D> readKittiPoses(const std::string& path);

/** "tum" or "kitti" from the first data line (8 or 12 numbers); throws naming the file. */
std::string detectPoseFormat(const std::string& path);

}  // namespace lsm::importer
