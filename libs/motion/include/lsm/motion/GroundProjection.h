#pragma once
/** @file GroundProjection.h
 * Image <-> ground-plane (map z = 0) geometry of one rectified left camera, used by the motion cue
 * (2008 paper §V: "drop-offs are assumed to be on the ground plane", §IV-A transforms).
 *
 * A camera is its StereoRig intrinsics (fx, fy, cx, cy) and T_map_cam = T_map_robot + T_robot_cam
 * (MRPT camera axes: z forward, x right, y down). The ground plane induces the homography
 *   x_pixel ~ G (X, Y, 1)^T,   G = K R_map_cam^T [e1 | e2 | -t_map_cam],
 * and between two cameras H_12 = G_2 G_1^-1 maps pixels of camera 1 to camera 2 for points on z = 0.
 */
#include <mrpt/math/TPoint2D.h>
#include <mrpt/poses/CPose3D.h>

#include <opencv2/core.hpp>
#include <optional>

#include "lsm/stereo/StereoRig.h"

namespace lsm::motion
{
/** A pinhole camera at a map pose, with its ground-plane homography. */
struct GroundCamera
{
	double fx = 0, fy = 0, cx = 0, cy = 0;
	mrpt::poses::CPose3D T_map_cam;
	cv::Matx33d G;	//!< ground (X, Y, 1) -> homogeneous pixel
	cv::Matx33d G_inv;	//!< homogeneous pixel -> ground (X, Y, 1) * 1/depth

	GroundCamera() = default;
	GroundCamera(const stereo::StereoRig& rig, const mrpt::poses::CPose3D& T_map_robot);

	/** Map-frame ground point (z = 0) seen at pixel (u, v); nullopt when the ray does not meet the
	 * ground in front of the camera (at or above the horizon). */
	std::optional<mrpt::math::TPoint2D> pixelToGround(double u, double v) const;
	/** Pixel of a map-frame ground point (z = 0); nullopt when it is behind the camera. */
	std::optional<cv::Point2d> groundToPixel(double x, double y) const;
};

/** H_12 = G_2 G_1^-1: pixel of camera 1 -> pixel of camera 2 for points on the ground plane. */
cv::Matx33d groundHomography(const GroundCamera& from, const GroundCamera& to);

/** H_inf = K_2 R_2^T R_1 K_1^-1: pixel of camera 1 -> pixel of camera 2 for points at infinity (the
 * rotation alone). |H_12 x - H_inf x| is the ground's parallax at x: the image motion that the
 * translation causes, which is what tells heights apart. */
cv::Matx33d infiniteHomography(const GroundCamera& from, const GroundCamera& to);

/** Applies a homography to a pixel; nullopt when the result is at infinity or behind (w <= 0). */
std::optional<cv::Point2d> applyHomography(const cv::Matx33d& H, const cv::Point2d& p);

}  // namespace lsm::motion
