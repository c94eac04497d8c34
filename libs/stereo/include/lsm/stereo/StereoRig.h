#pragma once
/** @file StereoRig.h
 * The geometry of one rectified stereo pair, as needed to turn disparity into 3D: intrinsics of the
 * rectified left camera, baseline, and where the left camera sits on the robot. Always built from the
 * observation's own calibration (StereoRectifier::prepare), never hard-coded.
 *
 * Reprojection (left camera frame, MRPT camera axes: z forward, x right, y down), for a pixel at
 * column u, row v with disparity d > 0:
 *   Z = fx * baseline_m / d,   X = (u - cx) * Z / fx,   Y = (v - cy) * Z / fy.
 */
#include <mrpt/poses/CPose3D.h>

namespace lsm::stereo
{
struct StereoRig
{
	int width = 0;	//!< image size [px]
	int height = 0;
	double fx = 0, fy = 0;	//!< focal lengths of the rectified left camera [px]
	double cx = 0, cy = 0;	//!< principal point of the rectified left camera [px]
	double baseline_m = 0;	//!< distance between the camera centres [m]
	mrpt::poses::CPose3D T_robot_cam;  //!< rectified left camera on the robot (cameraPose)

	/** Depth Z [m] of disparity d [px] (> 0). */
	double depthFromDisparity(double d) const { return fx * baseline_m / d; }
	/** Disparity [px] of depth Z [m] (> 0). */
	double disparityFromDepth(double z) const { return fx * baseline_m / z; }
	/** The same cameras with the images resized to `w` x `h` by the factors sx, sy (pixel centres:
	 * x' + 0.5 = (x + 0.5) sx): intrinsics scaled, baseline and mounting kept. */
	StereoRig resized(int w, int h, double sx, double sy) const
	{
		StereoRig g = *this;
		g.fx *= sx, g.cx = (cx + 0.5) * sx - 0.5;
		g.fy *= sy, g.cy = (cy + 0.5) * sy - 0.5;
		g.width = w, g.height = h;
		return g;
	}
};

}  // namespace lsm::stereo
