#pragma once
/** @file SegmentationStereo.h
 * Segmentation stereo (SS, 2008 paper §IV-B-1) behind the DisparityAlgorithm interface ("ss"):
 *  1. Felzenszwalb-Huttenlocher colour segmentation of the left image (GraphSegmenter; runs in a
 *     second thread while step 2 runs);
 *  2. initial disparity from a correlation-stereo method built by the factory
 *     (`initial_method` configured from `initial_section`, e.g. sgbm from [stereo_cs]);
 *  3. per segment, a robust weighted least-squares fit (RANSAC + IRLS, PlaneModels.h) to the
 *     segment's valid pixels: plane_model = world: a horizontal (z + q3 = 0) and a vertical
 *     (q1 x + q2 y + q3 = 0) plane in the robot frame, the better one kept; plane_model =
 *     disparity: a general plane d = a c + b r + e (the paper's "planes at all orientations";
 *     no rig needed, e.g. Middlebury);
 *  4. pre-computed planes added: world: horizontal planes horizontal_min_m .. horizontal_max_m every
 *     horizontal_step_m; disparity: fronto-parallel planes every fronto_step_px;
 *  5. support of every candidate = number of (sampled) pixels with |I_L - I_R(c - d)| (RGB summed)
 *     below support_threshold; then leader clustering of similar planes in order of decreasing
 *     support (world: height, or orientation + distance from the origin; disparity: disparity at
 *     the planes' segment centroids + slope): each cluster keeps its leader, its best plane;
 *  6. one plane per segment minimising E(f) = sum_S C(S, f(S)) + sum_{S,S'} L_SS' [f(S) != f(S')],
 *     C(S, P) = sum over S of min(|I_L(r,c) - I_R(r,c-d)|, cost_truncation) (right image linearly
 *     interpolated; c - d outside the right image costs outside_cost, d < 0 or d > the initial
 *     method's maximum disparity costs cost_truncation), plus (not in the paper; initial_weight = 0
 *     gives the paper's C) initial_weight * min(|d - d_initial|, initial_truncation_px) on pixels
 *     with a valid initial disparity (measured on Middlebury: AD alone picks planes 1-2 px off on
 *     smooth texture, 11 % bad on venus vs 0.5 % with the term), L = smoothness_weight * shared
 *     boundary length [px], by alpha-expansion (AlphaExpansion.h, libmaxflow) from the per-segment
 *     argmin. C(S, P) may be computed on every cost_sample_step-th pixel of S (scaled to |S|).
 *     For speed the labels of a segment may be pruned (label_rings > 0) to the planes that won
 *     the clusters of its own and nearby segments' fits plus the label_top_support best-supported
 *     planes; other planes cost |S| * cost_truncation there and are not tried in its moves.
 *
 * Output: disparity of the chosen plane at each pixel (CV_32F, DisparityAlgorithm encoding;
 * kInvalidDisparity where the plane's disparity is outside [0, maxDisparityPx()]), plus, for the
 * last frame, segment labels, each segment's plane and a plane-kind mask.
 * Defined results for bad input: when no segment has a fitted plane (blank, textureless or
 * unmatched images) or no candidate plane survives, every pixel is invalid and every segment has
 * kind None; a segment without valid initial disparity gets its plane from the energy
 * minimisation (its neighbours; or, with min_valid_fraction > 0, no estimate when too few of its
 * pixels had one: e.g. sky, which otherwise takes a far plane); degenerate fits are dropped; one
 * candidate plane labels all.
 *
 * Thread safety: compute() is not re-entrant (scratch buffers, last-frame outputs); one instance
 * per thread. World mode needs setRig() before compute() (std::invalid_argument otherwise).
 */
#include <mrpt/config/CLoadableOptions.h>

#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "lsm/stereo/DisparityAlgorithm.h"
#include "lsm/stereo/PlaneModels.h"
#include "lsm/stereo/StereoRig.h"

namespace lsm::stereo
{
class SegmentationStereo : public DisparityAlgorithm
{
   public:
	/** .ini section [stereo_ss]; field name = .ini key. The key `method` is accepted and ignored. */
	struct Parameters : mrpt::config::CLoadableOptions
	{
		/** @name Steps 1-2 @{ */
		std::string initial_method = "sgbm";  //!< CS method of the initial disparity (bm | sgbm; not ss)
		std::string initial_section = "stereo_cs";	//!< .ini section configuring initial_method
		std::string plane_model = "world";	//!< world (robot-frame horizontal/vertical planes) | disparity (general planes)
		std::string segmenter = "own";	//!< own | ximgproc (same algorithm; own is faster)
		double seg_sigma = 0.5;	 //!< pre-smoothing of the segmentation [px], (0, 10]
		double seg_k = 200;	 //!< FH threshold scale [colour units], (0, 1e5]; larger -> larger segments
		int seg_min_size = 40;	//!< smallest segment [px], [1, 1e6]
		/** @} */
		/** @name Step 3: robust plane fit @{ */
		double fit_inlier_px = 1.0;	 //!< inlier residual and IRLS scale [px], (0, 20]
		int fit_ransac_iterations = 16;	 //!< RANSAC hypotheses per fit, [0, 1000]
		int fit_irls_iterations = 6;  //!< IRLS iterations, [0, 100]
		int fit_min_pixels = 20;  //!< fewer valid pixels -> no fit for the segment, [3, 1e6]
		double fit_min_inlier_fraction = 0.4;  //!< fewer inliers -> no fit, [0, 1]
		int fit_max_samples = 200;	//!< valid pixels used per fit (evenly subsampled), [10, 1e6]
		/** World mode, not in the paper: a free vertical fit meeting the mean line of sight of the
		 * segment's samples at less than this angle is replaced by the one-parameter vertical plane
		 * facing the camera, unless the free fit's robust cost is lower by more than
		 * fit_inlier_px^2 ln(samples) (the extra parameter's price). A thin segment (a pole) fixes
		 * its depth but not its plane's orientation; the free fit then tilts towards the line of
		 * sight, and the pixels that later take that plane land along the ray. 0 = off, [0, 90] */
		double fit_facing_graze_deg = 0;
		/** @} */
		/** @name Step 4: added planes @{ */
		double horizontal_min_m = -2.0;	 //!< lowest added horizontal plane (world) [m], [-100, 100]
		double horizontal_max_m = 2.0;	//!< highest [m], >= horizontal_min_m
		double horizontal_step_m = 0.1;	 //!< spacing [m], [0, 100]; 0 = none added
		double fronto_step_px = 1.0;  //!< spacing of added fronto-parallel planes (disparity) [px], [0, 256]; 0 = none
		/** @} */
		/** @name Step 5: clustering and support @{ */
		double cluster_height_m = 0.05;	 //!< horizontal planes closer in height are similar [m], [0, 10]
		double cluster_angle_deg = 5.0;	 //!< vertical planes closer in orientation are similar [deg], [0, 90]
		double cluster_distance_m = 0.1;  //!< ... and in distance from the robot origin [m], [0, 10]
		double cluster_disparity_px = 0.5;	//!< general planes closer in disparity at both centroids [px], [0, 64]
		double cluster_slope = 0.01;  //!< ... and in slope |da|, |db| [px/px], [0, 10]
		double support_threshold = 30;	//!< |I_L - I_R| (RGB summed) below which a pixel supports a plane, (0, 765]
		int support_step_px = 12;  //!< support counted on every n-th row and column, [1, 64]
		/** @} */
		/** @name Step 6: energy @{ */
		double cost_truncation = 90;  //!< per-pixel matching cost cap (RGB summed), (0, 765]
		double outside_cost = 45;  //!< cost of a pixel whose match c - d leaves the right image, [0, 765]
		double initial_weight = 100;	 //!< weight of the initial-disparity term (not in the paper; 0 = the paper's C) [cost units/px], [0, 1e4]
		double initial_truncation_px = 2;  //!< cap of |d - d_initial| in that term [px], (0, 256]
		int cost_sample_step = 2;  //!< C(S,P) from every n-th pixel of S (scaled to |S|), [1, 64]
		double smoothness_weight = 8;  //!< L per shared boundary pixel [cost units], [0, 1e6]
		int max_expansion_cycles = 2;  //!< alpha-expansion passes over all planes, [1, 100]
		int label_rings = 1;  //!< label pruning: a segment may take the planes of segments within this many adjacency steps (+ label_top_support); 0 = every plane (paper), [0, 10]
		int label_top_support = 8;	 //!< ... and the planes of largest support, [0, 10000]
		/** World mode: a segment whose vertical plane meets the line of sight to the segment's centroid
		 * at less than this angle gets no estimate (0 = off, the paper). Such grazing planes put the
		 * segment's pixels along the rays, over metres of depth: streaks of phantom wall. [0, 90] */
		double min_view_angle_deg = 0;
		double min_valid_fraction = 0;	//!< segments with a smaller fraction of valid initial disparities get no estimate (0 = every segment gets its plane, the paper), [0, 1]
		/** @} */
		/** @name Step 7 (not in the paper): boundary refinement @{
		 * A segment that straddles a depth edge gives its pixels on the far side the near plane
		 * (foreground fattening), or the other way round. Each pixel within refine_band_px of another
		 * segment takes, among the output planes of the segments within that distance, the one of
		 * least window cost: sum over the (2 refine_radius_px + 1)^2 window (every refine_step_px-th
		 * row and column) of w(q) (CostModel
		 * pixel cost + the initial-disparity term), w(q) = exp(-|I_L(q) - I_L(p)| / refine_colour_sigma)
		 * (adaptive support weights, Yoon & Kweon 2006: the window counts pixels of p's colour,
		 * so of p's surface). */
		int refine_band_px = 0;	 //!< [0, 16]; 0 = off
		int refine_radius_px = 6;  //!< [1, 10]
		int refine_step_px = 2;	 //!< [1, refine_radius_px]
		double refine_colour_sigma = 40;  //!< [1, 765]
		/** @} */

		void loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section) override;
		void saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const override;
		/** Throws lsm::ConfigError naming [section] key for any value out of range. */
		void validate(const std::string& section = "stereo_ss") const;
		bool worldModel() const { return plane_model == "world"; }
	};

	/** A segment's chosen plane (kind None: no estimate). `world` is set in world mode. */
	struct SegmentPlane
	{
		PlaneKind kind = PlaneKind::None;
		DisparityPlane disparity;
		std::optional<WorldPlane> world;
	};

	/** A candidate plane of step 4-5. */
	struct Candidate
	{
		PlaneKind kind = PlaneKind::None;
		DisparityPlane disparity;
		std::optional<WorldPlane> world;
		double centroid_c = 0, centroid_r = 0;	//!< centroid of the source segment (image centre for added planes) [px]
		int inliers = 0;  //!< fit inliers (0 for added planes)
		int support = -1;  //!< support [sampled pixels] (-1: not computed)
	};

	/** Wall-clock times of the last compute() [ms]. Segmentation overlaps the initial disparity. */
	struct StepTimes
	{
		double segmentation_ms = 0, initial_disparity_ms = 0, segments_ms = 0, plane_fit_ms = 0, clustering_support_ms = 0, cost_ms = 0,
			   graph_cut_ms = 0, refine_ms = 0, output_ms = 0, total_ms = 0;
		int segments = 0, fitted = 0, candidates = 0, planes = 0, expansion_moves = 0;
	};

	/** Validates `p` and takes the initial-disparity method (not null). */
	SegmentationStereo(const Parameters& p, std::unique_ptr<DisparityAlgorithm> initial);
	~SegmentationStereo() override;

	void compute(const cv::Mat& left_bgr, const cv::Mat& right_bgr, cv::Mat& disparity_px) override;
	std::string name() const override { return "ss"; }
	double maxDisparityPx() const override { return initial_->maxDisparityPx(); }
	/** Rectified geometry for world planes (kept; also passed on to the initial method). */
	void setRig(const StereoRig& rig) override;

	/** @name Last frame @{ */
	const cv::Mat& segmentLabels() const { return labels_; }	//!< CV_32SC1, segment index per pixel
	const std::vector<SegmentPlane>& segmentPlanes() const { return segment_planes_; }	//!< per segment index
	const cv::Mat& planeKindMask() const { return kind_mask_; }	 //!< CV_8UC1: PlaneKind of each pixel (0 where invalid)
	const cv::Mat& initialDisparity() const { return initial_disp_; }  //!< step 2 output
	const std::vector<Candidate>& planeSet() const { return planes_; }	//!< planes after step 5 (labels of step 6)
	const StepTimes& lastTimes() const { return times_; }
	/** @} */

	const Parameters& parameters() const { return p_; }

   private:
	struct Impl;
	void checkInput(const cv::Mat& left, const cv::Mat& right) const;
	/** Steps (iii)-(v) into planes_; returns, per segment, the plane that won its fit's cluster (-1: none). */
	std::vector<int> buildPlaneSet(const cv::Mat& left, const cv::Mat& right);
	/** Step (vi): the plane index of each segment (-1 for all when planes_ is empty). */
	std::vector<int> labelSegments(const cv::Mat& left, const cv::Mat& right, const std::vector<int>& plane_of_segment);
	/** Disparity, kind mask and segment planes of a labelling (with step 7's boundary refinement). */
	void writeOutputs(const std::vector<int>& label_of, const cv::Mat& left, const cv::Mat& right, cv::Mat& disparity_px);

	Parameters p_;
	std::unique_ptr<DisparityAlgorithm> initial_;
	std::optional<StereoRig> rig_;
	std::unique_ptr<Impl> impl_;
	cv::Mat labels_, kind_mask_, initial_disp_, source_;
	std::vector<SegmentPlane> segment_planes_;
	std::vector<Candidate> planes_;
	StepTimes times_;
};

/** Factory entry for "ss": loads [section] and builds its initial method from [initial_section]. */
std::unique_ptr<DisparityAlgorithm> createSegmentationStereo(const mrpt::config::CConfigFileBase& cfg, const std::string& section);

}  // namespace lsm::stereo
