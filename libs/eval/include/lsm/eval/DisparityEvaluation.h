#pragma once
/** @file DisparityEvaluation.h
 * Disparity images vs ground truth, in the two benchmark forms `lsm-eval disparity` reads:
 *
 * - Middlebury v2 (one folder per scene): `groundtruth.png` (8-bit, disparity_px = value / scale,
 *   0 = unknown), the masks `nonocc.png`, `all.png`, `disc.png` (only white = 255 is evaluated; disc
 *   has grey 128 elsewhere), `info.txt` (line 1 scale, line 2 ndisp), `imL.png`, `imR.png`.
 *   Metric: bad-pixel rate, |d_est - d_gt| > threshold (1 px), per mask. An optional `rig.txt`
 *   (MiddleburyScene::has_rig) gives the method the pair's rig.
 * - KITTI: 16-bit PNG ground truth, disparity_px = value / 256, 0 = invalid; `disp_occ` (all
 *   pixels) and optionally `disp_noc` (non-occluded). Metric: D1, |err| > 3 px and > 5 % of d_gt.
 *
 * In both a ground-truth pixel with an estimate missing (negative or NaN, lsm's kInvalidDisparity)
 * counts as bad; the mean absolute error is over the pixels that have an estimate; coverage is the
 * percentage of evaluated pixels that have one.
 *
 * Estimate files (readDisparity): 16-bit PNG = value / 256, 0 = invalid (what writeDisparityPng
 * writes); 8-bit PNG = value / scale (Middlebury's own form, needs the scene's scale), 0 = invalid;
 * `.pfm` (Middlebury v3; non-finite = invalid); `.exr` (through OpenCV's OpenEXR reader).
 * Stateless apart from its parameters; thread-compatible.
 */
#include <opencv2/core.hpp>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace mrpt::config
{
class CConfigFileBase;
class CConfigFileMemory;
}  // namespace mrpt::config

namespace lsm::stereo
{
class DisparityAlgorithm;
}

namespace lsm::eval
{
/** Counts over one evaluation region (a mask, or all ground-truth pixels). */
struct DisparityScore
{
	size_t evaluated = 0;  //!< pixels with known ground truth in the region
	size_t bad = 0;	 //!< of those: wrong or missing
	size_t missing = 0;	 //!< of those: no estimate
	double abs_error_sum_px = 0;  //!< sum of |d_est - d_gt| over the pixels with an estimate
	double signed_error_sum_px = 0;	 //!< sum of d_est - d_gt over the pixels with an estimate

	/** 100 * bad / evaluated (0 when nothing was evaluated). */
	double badPercent() const { return evaluated ? 100.0 * static_cast<double>(bad) / static_cast<double>(evaluated) : 0.0; }
	/** Mean |d_est - d_gt| over the evaluated pixels with an estimate [px] (0 when there is none). */
	double meanAbsErrorPx() const { return evaluated > missing ? abs_error_sum_px / static_cast<double>(evaluated - missing) : 0.0; }
	/** Mean d_est - d_gt over the evaluated pixels with an estimate [px]: a matcher's bias (negative:
	 * too far). */
	double meanSignedErrorPx() const { return evaluated > missing ? signed_error_sum_px / static_cast<double>(evaluated - missing) : 0.0; }
	/** 100 * (evaluated - missing) / evaluated. */
	double coveragePercent() const { return evaluated ? 100.0 * static_cast<double>(evaluated - missing) / static_cast<double>(evaluated) : 0.0; }
	/** Pools another region's counts into this one. */
	void add(const DisparityScore& o);
};

/** One Middlebury v2 scene folder, read. */
struct MiddleburyScene
{
	std::string name;  //!< folder name
	std::string dir;
	double scale = 1;  //!< ground-truth PNG value per pixel of disparity
	int ndisp = 0;	//!< disparities searched by the benchmark: 0 .. ndisp-1
	cv::Mat gt_px;	//!< CV_32FC1 disparity [px], 0 = unknown
	cv::Mat nonocc, all, disc;	//!< CV_8UC1, 255 = evaluated
	cv::Mat left, right;  //!< 8-bit BGR (empty unless read with images)
	/** The pair's rig, from the scene's optional `rig.txt` (lsm-sim writes one; Middlebury has
	 * none): line 1 fx fy cx cy baseline_m, line 2 the left camera on the robot, x y z qw qx qy qz
	 * (lines starting with # are comments). With it the method gets setRig() before compute(), as
	 * in lsm-build (the floor's disparity for ground_shift, world planes for SS). */
	bool has_rig = false;
	double rig_intrinsics[5] = {0, 0, 0, 0, 0};	 //!< fx fy cx cy baseline_m
	double rig_pose[7] = {0, 0, 0, 1, 0, 0, 0};	 //!< x y z qw qx qy qz
};

struct MiddleburyScores
{
	DisparityScore nonocc, all, disc;
};

struct KittiScores
{
	DisparityScore all;	 //!< against disp_occ (every ground-truth pixel)
	DisparityScore noc;	 //!< against disp_noc (non-occluded); evaluated = 0 when not given
};

/** One matcher run on one Middlebury scene. */
struct MiddleburyRun
{
	std::string scene;
	int width = 0, height = 0, ndisp = 0;
	double time_ms = 0;	 //!< median wall time of compute() over the repetitions [ms]
	MiddleburyScores scores;
};

class DisparityEvaluation
{
   public:
	struct Parameters
	{
		double bad_threshold_px = 1.0;	//!< Middlebury: bad if |err| > this [px], > 0
		double d1_abs_px = 3.0;	 //!< KITTI D1: bad if |err| > this [px] ...
		double d1_rel = 0.05;  //!< ... and |err| > this fraction of d_gt
	} params;

	/** @name Scoring (estimate: CV_32FC1, invalid < 0 or NaN; ground truth CV_32FC1, <= 0 unknown;
	 * mask CV_8UC1, 255 = evaluated, empty = everywhere). Throw std::invalid_argument on a size or
	 * type mismatch. @{ */
	DisparityScore scoreBadPixels(const cv::Mat& est_px, const cv::Mat& gt_px, const cv::Mat& mask = cv::Mat()) const;
	DisparityScore scoreD1(const cv::Mat& est_px, const cv::Mat& gt_px) const;
	MiddleburyScores scoreMiddlebury(const cv::Mat& est_px, const MiddleburyScene& scene) const;
	/** `gt_noc_px` may be empty. */
	KittiScores scoreKitti(const cv::Mat& est_px, const cv::Mat& gt_occ_px, const cv::Mat& gt_noc_px) const;
	/** @} */

	/** Runs `alg` on the scene `repeat` times (>= 1), timing compute(); scores the last result,
	 * which is left in `disparity_px` when given. */
	MiddleburyRun runMiddlebury(stereo::DisparityAlgorithm& alg, const MiddleburyScene& scene, int repeat = 1,
								cv::Mat* disparity_px = nullptr) const;

	/** @name Files; errors name the file (missing, unreadable, wrong size, bad info.txt line). @{ */
	/** Reads a scene folder; images only when `with_images`. */
	static MiddleburyScene loadMiddleburyScene(const std::string& dir, bool with_images = true);
	/** `dir` itself if it is a scene (has groundtruth.png), else its sub-folders that are, sorted;
	 * throws if there is none. */
	static std::vector<std::string> middleburySceneDirs(const std::string& dir);
	/** KITTI ground truth: 16-bit PNG / 256, 0 = unknown -> CV_32FC1 (0 = unknown). */
	static cv::Mat readKittiGroundTruth(const std::string& path);
	/** An estimate file (formats in the file comment) -> CV_32FC1, invalid = -1. `png8_scale`
	 * divides 8-bit PNGs (0: an 8-bit PNG is an error). */
	static cv::Mat readDisparity(const std::string& path, double png8_scale = 0);
	/** Writes CV_32FC1 disparity as a 16-bit PNG, value = round(d * 256) (max 65535), invalid -> 0,
	 * a valid d below 1/256 px -> 1 (stays valid); atomically. */
	static void writeDisparityPng(const std::string& path, const cv::Mat& disparity_px);
	/** @} */

	/** A copy of `cfg` for running a matcher on a benchmark scene: in every section that has a key
	 * `num_disparities` (the matcher's, and e.g. the initial matcher's section SS reads), it becomes
	 * ndisp rounded up to a multiple of 16 (ndisp <= 0: kept); then each (key, value) of `overrides`
	 * is written into `section`, or into section S for a key written "S/key". */
	static std::unique_ptr<mrpt::config::CConfigFileMemory> sceneConfig(const mrpt::config::CConfigFileBase& cfg, const std::string& section,
																		 int ndisp, const std::vector<std::pair<std::string, std::string>>& overrides = {});
};

}  // namespace lsm::eval
