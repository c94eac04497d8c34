#pragma once
/** @file MotionDropOffDetector.h
 * Motion-cue drop-off detection (MD): Algorithm 1 of the 2008 paper (§V) on the rectified left
 * images of a video stream, I1 = the current frame and I2 = the frame `frame_gap` frames earlier.
 *
 *  1. edges: OpenCV FastLineDetector (Canny + line fitting) on the grey image blurred by
 *     blur_sigma_px (measured against Canny + HoughLinesP in bench_motion: as fast, sub-pixel ends);
 *  2. keep segments of slope <= max_edge_slope_deg whose ground projection (z = 0, the frame's
 *     calibration and pose) is within max_range_m of the robot;
 *  3. match segments of I1 with segments of I2: each I1 segment is predicted into I2 from the known
 *     robot motion as if it lay on the ground, candidates near the prediction are confirmed by the
 *     NCC of a strip along the edge; the best one above min_edge_ncc wins;
 *  4-8. features above and below each matched edge (within band_px; computed once per frame, in the
 *     bands of that frame's own segments, and kept in the history), matched across I1, I2 per side
 *     near their ground-predicted position:
 *     - feature_type = gftt: Shi-Tomasi corners of I1 tracked by pyramidal Lucas-Kanade
 *       into I2 warped by the ground homography (ground points stand still and keep their shape),
 *       with a forward-backward check. Measured on lsm-sim's band-limited textures: FAST/ORB finds
 *       almost no repeatable corners there (1-8 per 30 px band at threshold 5 on the far surface);
 *     - feature_type = orb: ORB keypoints and descriptors in both frames, best Hamming match within
 *       feature_search_px of the prediction, refined by one Lucas-Kanade step;
 *     - feature_type = dense (default): no features; each side's band (sampled every dense_step_px) is aligned
 *       as a whole with I2 warped by the ground homography, along the plane-plus-parallax direction
 *       through the epipole (MotionDense.cpp). For surfaces too smooth for corners: on lsm-sim's
 *       scenes the fence and plants lips had 0-2 corners per band and were never measured. A side
 *       is measured when its aligned band's NCC is >= dense_min_ncc; its residual is the one a
 *       feature at the band centre would have (below);
 *     then the signed distances to the edge, their histogram modes (histogramMode), and:
 *     - ground_compensation = false (the paper): delta_a = |da1m - da2m|, delta_b = |db1m - db2m|;
 *     - ground_compensation = true (default): each matched feature's residual r = n . (H12 x1 - x2),
 *       along the edge normal n (up in the image): where the ground would put it in I2 minus where it
 *       is. delta_a = s * mode(r above), delta_b = s * mode(r below), s = +1 approaching the edge,
 *       -1 receding. Ground features give r = 0, the lower surface beyond a drop-off r > 0 (it lags
 *       the ground: regions come into view), the vertical face above an obstacle's base r < 0; an
 *       error common to the whole image (pose, calibration) cancels in delta_a - delta_b;
 *  9-13. delta_ab = delta_a - delta_b > delta_ab_threshold_px and > delta_ab_parallax_ratio x the
 *     ground's parallax at the edge (ground_parallax_px) -> occluding edge (a potential drop-off),
 *     projected to the ground in the map frame; edges whose parallax is below
 *     min_ground_parallax_px are not decided. With ground compensation the side below must also
 *     move like the frame's ground: |delta_b - ground offset| <= max_below_offset_px and <=
 *     below_parallax_ratio x the parallax. The ground offset is the median residual of all tracked
 *     features (gftt, orb) or of the below sides when there are at least 3 (dense; else 0). A
 *     drop-off's near side is ground, the face below the top of a low wall is not (measured on the
 *     ramp scene: -0.65 px there, +-0.2 px below the true lip).
 *  With long_frame_gap > frame_gap, I1 segments the frame_gap pair matched but could not decide are
 *  measured again against the frame long_frame_gap earlier (only when the frame_gap pair itself
 *  was processed: a frame that returns early, e.g. NoMotion, does not try the long pair).
 *
 * Defined empty results (FrameStatus says why) for: fewer than frame_gap earlier frames, a robot
 * translation over the gap below min_translation_m (standing still; PureRotation when it turned),
 * frames without candidate edges. Throws std::invalid_argument naming the frame for an empty
 * image, an image whose size differs from the rig's, or a non-finite pose.
 * Thread safety: none (the frame history is state); one instance per stream.
 */
#include <mrpt/config/CLoadableOptions.h>
#include <mrpt/math/TSegment2D.h>
#include <mrpt/poses/CPose3D.h>

#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "lsm/stereo/StereoRig.h"

namespace lsm::motion
{
/** Why a frame produced what it did. */
enum class FrameStatus
{
	Ok,	 //!< edges were matched and measured (occluding_edges may still be empty)
	NoPredecessor,	//!< fewer than frame_gap earlier frames
	NoMotion,  //!< the robot did not move over the gap
	PureRotation,  //!< the robot only turned over the gap (no translation, no occlusion cue)
	NoEdges,  //!< no candidate edge in I1 or I2 after step 2
	NoMatchedEdges	//!< candidate edges, but none matched across I1, I2
};
const char* statusName(FrameStatus s);

/** One matched edge with its measurements (image coordinates of I1 unless noted). */
struct EdgeObservation
{
	cv::Point2f image_a, image_b;  //!< the segment in I1, a.x <= b.x [px]
	cv::Point2f image2_a, image2_b;	 //!< the matched segment in I2 [px]
	mrpt::math::TSegment2D ground_map;	//!< I1 segment projected on z = 0, map frame [m]
	double edge_ncc = 0;  //!< strip NCC that confirmed the match (step 3)
	int matches_above = 0, matches_below = 0;  //!< matched features per side (step 6); dense: band samples of a measured side
	bool measured = false;	//!< both sides measured: >= min_feature_matches matches (gftt, orb), or NCC >= dense_min_ncc (dense)
	double delta_a_px = 0, delta_b_px = 0, delta_ab_px = 0;	 //!< steps 8-9 (file doc) [px]
	double ground_parallax_px = 0;	//!< the ground's parallax at the edge's midpoint over the gap, |H12 m - H_inf m| (GroundProjection.h) [px]
	double below_offset_px = 0;	 //!< ground compensation: mode(r below) - the frame's ground offset [px]
	int segment = -1;  //!< index of the I1 segment (after step 2) this observation measures
	bool long_gap = false;	//!< measured against the frame long_frame_gap earlier (not frame_gap)
	bool occluding = false;	 //!< step 13 decided: occluding edge (thresholds and gates of Parameters)
};

/** Wall time of each step of one frame [ms]. */
struct StepTimings
{
	double edges_ms = 0;  //!< step 1: grey conversion, blur, line detection
	double filter_ms = 0;  //!< step 2: slope and range filter (ground projection)
	double features_ms = 0;	 //!< steps 4-5: ORB in the bands of this frame's edges (once per frame)
	double edge_match_ms = 0;  //!< step 3
	double feature_match_ms = 0;  //!< steps 6-13: matching, sub-pixel refinement, modes, deltas
	double total_ms = 0;
};

struct FrameResult
{
	FrameStatus status = FrameStatus::NoPredecessor;
	int frame = -1;	 //!< index of I1 (count of processFrame calls - 1)
	int frame2 = -1;  //!< index of I2, -1 without predecessor
	int candidate_edges = 0;  //!< I1 segments after step 2
	double ground_offset_px = 0;  //!< median ground residual of all tracked features (pose/calibration error) [px]
	std::vector<EdgeObservation> edges;	 //!< every matched edge (step 3), measured or not
	StepTimings timings;

	/** The occluding edges' ground segments (map frame), for CMotionDropOffGrid::insertEdges. */
	std::vector<mrpt::math::TSegment2D> occludingGroundSegments() const;
	size_t occludingCount() const;
};

class MotionDropOffDetector
{
   public:
	/** The [motion] section. Field name = .ini key. */
	struct Parameters : mrpt::config::CLoadableOptions
	{
		/** @name Algorithm 1 (paper defaults) @{ */
		int frame_gap = 5;	//!< N: I2 is the frame N earlier, [1, 60]
		/** > frame_gap: edges the frame_gap pair could not decide (ground parallax below
		 * min_ground_parallax_px, a side not measured) are measured again against the frame this
		 * many earlier (far edges get 3x the parallax at 15 vs 5); 0 = off, [0, 120] */
		int long_frame_gap = 0;
		double max_edge_slope_deg = 30.0;  //!< step 2 (i), [0, 90]
		double max_range_m = 20.0;	//!< step 2 (ii): ground distance from the robot [m], > 0
		double delta_ab_threshold_px = 0.35;	 //!< step 9; low = aggressive (high recall) [px], [-50, 50]
		/** Step 9 also needs delta_ab > this * ground_parallax_px, [0, 1] (0 = off). A drop of height h
		 * seen from a camera at height H lags the ground by about h / (H + h) of the parallax (0.077
		 * for 0.10 m at 1.2 m); a relative pose error leaves an error proportional to it too. */
		double delta_ab_parallax_ratio = 0.05;
		/** Compensated: the side below must also move as the ground within this * ground_parallax_px
		 * (a surface within ~6 cm of the ground plane at 1.2 m), [0, 1] (0 = off). */
		double below_parallax_ratio = 0.05;
		/** Edges whose ground parallax over the gap is below this are not decided: the translation is
		 * too small (far edges, slow motion, turning) to tell heights apart [px], >= 0. */
		double min_ground_parallax_px = 2.0;
		bool ground_compensation = true;  //!< compare with the ground-predicted motion (see file doc)
		double max_below_offset_px = 0.4;  //!< compensated: the side below must move as the frame's ground, +- this [px], > 0
		/** @} */
		/** @name Step 1: edges @{ */
		double blur_sigma_px = 1.0;	 //!< Gaussian blur before line detection [px], [0, 5]; 0 = off
		double canny_low = 30.0;  //!< FastLineDetector Canny thresholds, [0, 1000]
		double canny_high = 60.0;
		double line_fit_tolerance_px = 1.414;  //!< FastLineDetector distance_threshold [px], (0, 10]
		int min_edge_length_px = 25;  //!< shorter segments are ignored [px], [5, 2000]
		/** @} */
		/** @name Step 3: edge matching @{ */
		double edge_match_tol_px = 6.0;	 //!< largest distance from the ground prediction [px], (0, 100]
		double edge_match_max_angle_deg = 8.0;	//!< largest direction difference [deg], (0, 45]
		double min_edge_overlap = 0.5;	//!< overlap / shorter segment length, (0, 1]
		int strip_half_width_px = 3;  //!< NCC strip: +-this many px across the edge, [1, 20]
		double min_edge_ncc = 0.6;	//!< [-1, 1]
		/** @} */
		/** @name Steps 4-8: features @{ */
		std::string feature_type = "dense";	//!< gftt (Shi-Tomasi + KLT tracking) | orb (ORB + Hamming matching) | dense (band alignment)
		int band_px = 30;  //!< feature band on each side of an edge [px], [5, 200]
		int edge_margin_px = 6;	 //!< features (and dense samples) closer than this to the edge are ignored: the edge's own step moves with the ground [px], [0, 50]
		int max_features = 3000;  //!< features per frame, [10, 100000]
		int max_features_per_side = 60;	 //!< features used per edge side (evenly subsampled), [1, 10000]
		double feature_search_px = 10.0;  //!< largest distance of a match from its ground-predicted position [px], (0, 100]
		double gftt_quality = 0.001;  //!< gftt: corner quality relative to the best corner, (0, 1)
		double gftt_min_distance_px = 4.0;	//!< gftt: smallest distance between corners [px], [0, 100]
		int klt_window_px = 15;	 //!< Lucas-Kanade window (gftt tracking, orb refinement) [px], odd, [5, 51]
		int klt_levels = 1;	 //!< gftt: pyramid levels above full resolution, [0, 5]
		double max_fb_error_px = 0.5;  //!< gftt: largest forward-backward tracking error [px], (0, 10]
		int orb_fast_threshold = 5;	 //!< orb: FAST threshold, [1, 100]
		int max_hamming = 60;  //!< orb: largest descriptor distance of a match, [0, 256]
		bool subpixel_refine = true;  //!< orb: one Lucas-Kanade step on each match
		double histogram_bin_px = 0.5;	//!< step 7 bin width [px], (0, 20]
		int min_feature_matches = 6;  //!< per side, for an edge to be measured, [1, 1000]
		double dense_search_px = 4.0;  //!< dense: largest shift of a band searched [px], [1, 20]
		double dense_step_px = 2.0;	 //!< dense: sample spacing along and across the band [px], [1, 10]
		double dense_min_ncc = 0.5;	 //!< dense: a side is measured if its aligned band correlates this well, [-1, 1]
		/** @} */
		/** @name Bad input @{ */
		double min_translation_m = 0.03;  //!< robot translation over the gap below which there is no cue [m], >= 0
		/** @} */

		void loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section) override;
		void saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const override;
		/** Throws lsm::ConfigError naming [section] key for a value out of range. */
		void validate(const std::string& section = "motion") const;
	};

	/** Validates `p` (section "motion" in messages). */
	explicit MotionDropOffDetector(const Parameters& p);
	/** With the default parameters. */
	MotionDropOffDetector();
	~MotionDropOffDetector();
	MotionDropOffDetector(const MotionDropOffDetector&) = delete;
	MotionDropOffDetector& operator=(const MotionDropOffDetector&) = delete;

	/** Processes the next frame: rectified left image (BGR or grey, 8-bit), its rig and the robot
	 * pose; keeps it in the history (the last frame_gap + 1 frames). */
	FrameResult processFrame(const cv::Mat& left_bgr, const stereo::StereoRig& rig, const mrpt::poses::CPose3D& T_map_robot);
	/** Forgets the history (frame indices restart at 0). */
	void reset();
	const Parameters& parameters() const { return p_; }

   private:
	struct Impl;
	Parameters p_;
	std::unique_ptr<Impl> impl_;
};

}  // namespace lsm::motion
