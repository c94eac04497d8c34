#pragma once
/** @file DisparityToPoints.h
 * Disparity map -> 3D points, in the left camera, robot or map frame (DESIGN §4), by the
 * reprojection of StereoRig.h: points_cam from the rig, then points_target = T_target_cam (+)
 * points_cam. For the map frame T_map_cam = T_map_robot (+) rig.T_robot_cam (computeInMap).
 *
 * Pixels used: every `step_px`-th column and row (starting at `border_px`), at least `border_px`
 * from the image edges, with a valid disparity (isValidDisparity, and > 0), whose point lies
 * between `min_range_m` and `max_range_m` from the camera centre (Euclidean), and non-zero in the
 * optional 8-bit mask.
 *
 * Thread safety: compute() is const and keeps no state; safe to call from several threads.
 */
#include <mrpt/config/CLoadableOptions.h>
#include <mrpt/math/TPoint3D.h>
#include <mrpt/poses/CPose3D.h>

#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "lsm/stereo/DisparityAlgorithm.h"
#include "lsm/stereo/StereoRig.h"

namespace lsm::stereo
{
/** Points of one frame, compact for voxel-map insertion: points[i] was seen at left-image pixel
 * pixels[i] (= row * width + column), along the ray from `origin`. */
struct StereoPoints
{
	std::vector<mrpt::math::TPoint3Df> points;	//!< in the target frame [m]
	std::vector<int32_t> pixels;  //!< row * width + column of each point
	mrpt::math::TPoint3Df origin{0, 0, 0};	//!< left camera centre in the target frame (ray origin) [m]
	int width = 0;	//!< image width, to decode `pixels`

	size_t size() const { return points.size(); }
	void clear()
	{
		points.clear();
		pixels.clear();
	}
};

class DisparityToPoints
{
   public:
	/** .ini section e.g. [stereo_points]. Field name = .ini key. */
	struct Parameters : mrpt::config::CLoadableOptions
	{
		int step_px = 1;  //!< use every step-th row and column, [1, 64]
		int border_px = 0;	//!< skip this many pixels at each image edge, [0, 1000]
		double min_range_m = 0.3;  //!< nearest point kept, distance from the camera centre [m], >= 0
		double max_range_m = 10.0;	//!< farthest point kept [m], > min_range_m
		/** Precision gate: a point is dropped when the height error that a disparity error of
		 * disparity_sigma_px causes along its ray exceeds this [m] (0 = off). The height is the target
		 * frame's z (map or robot frame: up). The error is (camera height above the point) * Z /
		 * (f * baseline) * disparity_sigma_px, so far ground goes first while walls at the same range
		 * stay: the far ground waits until the robot sees it from closer. */
		double max_height_sigma_m = 0.0;
		double disparity_sigma_px = 0.25;  //!< expected disparity error of the matcher [px], > 0

		void loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section) override;
		void saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const override;
		void validate(const std::string& section = "stereo_points") const;
	};

	DisparityToPoints();
	explicit DisparityToPoints(const Parameters& p);

	/** Points of `disparity_px` (CV_32FC1, rig size, DisparityAlgorithm encoding) in the frame of
	 * `T_target_cam` (identity: camera frame; rig.T_robot_cam: robot frame). `mask`: empty or CV_8UC1
	 * of the rig size. `out` is overwritten. Throws std::invalid_argument for a wrong type or size. */
	void compute(const cv::Mat& disparity_px, const StereoRig& rig, const mrpt::poses::CPose3D& T_target_cam, StereoPoints& out,
				 const cv::Mat& mask = cv::Mat()) const;

	/** compute() in the map frame: T_map_cam = T_map_robot (+) rig.T_robot_cam. */
	void computeInMap(const cv::Mat& disparity_px, const StereoRig& rig, const mrpt::poses::CPose3D& T_map_robot, StereoPoints& out,
					  const cv::Mat& mask = cv::Mat()) const;

	/** Reprojection of one pixel into the left camera frame; nullopt for d <= 0 or invalid. */
	static std::optional<mrpt::math::TPoint3D> pixelToCamera(double col, double row, double disparity_px, const StereoRig& rig);

	const Parameters& parameters() const { return p_; }

   private:
	Parameters p_;
};

}  // namespace lsm::stereo
