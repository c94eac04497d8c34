#pragma once
/** @file StereoCalibrationFiles.h
 * Calibration of a rectified stereo pair read from the files datasets ship, as an MRPT
 * mrpt::img::TStereoCamera (left and right intrinsics, no distortion; rightCameraPose = the right
 * camera in the left camera's frame, x right, y down, z forward: (baseline, 0, 0), no rotation).
 *
 * Formats:
 * - `kitti`: KITTI raw `calib_cam_to_cam.txt` (`P_rect_0N:` 12 numbers, `S_rect_0N:` width height)
 *   or the odometry benchmark's `calib.txt` (`PN:` 12 numbers, no size). Camera `left_cam` and
 *   `left_cam + 1` are the pair (0/1 greyscale, 2/3 colour); baseline = (P_L[0,3] - P_R[0,3]) / fx.
 * - `middlebury`: Middlebury 2014 `calib.txt` (`cam0=[f 0 cx; 0 f cy; 0 0 1]`, `cam1=[...]`,
 *   `doffs` [px], `baseline` [mm], `width`, `height`). cam1's principal point is cam0's plus doffs;
 *   without cam1 it is built from cam0 and doffs. doffs != 0 is kept (the right camera's cx
 *   differs), which lsm-build's rectifier handles.
 * - `ros`: a pair of ROS/OpenCV camera_info YAML files (left, right): `image_width`,
 *   `image_height`, `projection_matrix` {rows: 3, cols: 4, data: [...]}; baseline = -P_R[0,3] / fx.
 *   OpenCV FileStorage files (`%YAML:1.0`, `!!opencv-matrix`) with a 3x4 `P`/`projection_matrix`
 *   and `image_width`/`image_height` are read too.
 * Every error names the file (and line or key). Not a class: stateless, thread-safe functions.
 */
#include <mrpt/img/TStereoCamera.h>

#include <string>

namespace lsm::importer
{
/** "kitti", "middlebury" or "ros" from the file's content (first match of its keys); throws
 * naming the file when it is none of them. */
std::string detectCalibrationFormat(const std::string& path);

/** KITTI calibration; `width`/`height` (from the images) are used when the file gives no size. */
mrpt::img::TStereoCamera readKittiCalibration(const std::string& path, int left_cam, int width, int height);

mrpt::img::TStereoCamera readMiddleburyCalibration(const std::string& path);

/** ROS / OpenCV camera-info YAML pair. */
mrpt::img::TStereoCamera readCameraInfoPair(const std::string& left_path, const std::string& right_path);

/** Throws naming `source` unless fx, fy > 0, finite values, equal image sizes, equal fy and cy
 * (within 1e-6 relative / 0.01 px: the rows of a rectified pair), and baseline > 0. */
void validateRectifiedCalibration(const mrpt::img::TStereoCamera& cal, const std::string& source);

/** Baseline [m] of a calibration (x of rightCameraPose). */
inline double baselineOf(const mrpt::img::TStereoCamera& cal) { return cal.rightCameraPose.x; }

}  // namespace lsm::importer
