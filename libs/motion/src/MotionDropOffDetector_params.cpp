// MotionDropOffDetector::Parameters: .ini loading, saving and validation ([motion]).
#include <mrpt/config/CConfigFileBase.h>

#include "lsm/core/Params.h"
#include "lsm/motion/MotionDropOffDetector.h"

namespace lsm::motion
{
void MotionDropOffDetector::Parameters::loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section)
{
	requireKnownKeys(cfg, section,
					 {"frame_gap", "long_frame_gap", "max_edge_slope_deg", "max_range_m", "delta_ab_threshold_px", "delta_ab_parallax_ratio", "below_parallax_ratio", "min_ground_parallax_px", "ground_compensation", "max_below_offset_px", "blur_sigma_px", "canny_low",
					  "canny_high", "line_fit_tolerance_px", "min_edge_length_px", "edge_match_tol_px", "edge_match_max_angle_deg", "min_edge_overlap",
					  "strip_half_width_px", "min_edge_ncc", "feature_type", "gftt_quality", "gftt_min_distance_px", "klt_window_px", "klt_levels",
					  "max_fb_error_px", "band_px", "edge_margin_px", "orb_fast_threshold", "max_features", "max_features_per_side", "feature_search_px",
					  "max_hamming", "subpixel_refine", "histogram_bin_px", "min_feature_matches", "dense_search_px", "dense_step_px", "dense_min_ncc", "min_translation_m"});
	LSM_LOAD_PARAM(frame_gap);
	LSM_LOAD_PARAM(long_frame_gap);
	LSM_LOAD_PARAM(max_edge_slope_deg);
	LSM_LOAD_PARAM(max_range_m);
	LSM_LOAD_PARAM(delta_ab_threshold_px);
	LSM_LOAD_PARAM(delta_ab_parallax_ratio);
	LSM_LOAD_PARAM(below_parallax_ratio);
	LSM_LOAD_PARAM(min_ground_parallax_px);
	LSM_LOAD_PARAM(ground_compensation);
	LSM_LOAD_PARAM(max_below_offset_px);
	LSM_LOAD_PARAM(blur_sigma_px);
	LSM_LOAD_PARAM(canny_low);
	LSM_LOAD_PARAM(canny_high);
	LSM_LOAD_PARAM(line_fit_tolerance_px);
	LSM_LOAD_PARAM(min_edge_length_px);
	LSM_LOAD_PARAM(edge_match_tol_px);
	LSM_LOAD_PARAM(edge_match_max_angle_deg);
	LSM_LOAD_PARAM(min_edge_overlap);
	LSM_LOAD_PARAM(strip_half_width_px);
	LSM_LOAD_PARAM(min_edge_ncc);
	LSM_LOAD_PARAM(feature_type);
	LSM_LOAD_PARAM(gftt_quality);
	LSM_LOAD_PARAM(gftt_min_distance_px);
	LSM_LOAD_PARAM(klt_window_px);
	LSM_LOAD_PARAM(klt_levels);
	LSM_LOAD_PARAM(max_fb_error_px);
	LSM_LOAD_PARAM(band_px);
	LSM_LOAD_PARAM(edge_margin_px);
	LSM_LOAD_PARAM(orb_fast_threshold);
	LSM_LOAD_PARAM(max_features);
	LSM_LOAD_PARAM(max_features_per_side);
	LSM_LOAD_PARAM(feature_search_px);
	LSM_LOAD_PARAM(max_hamming);
	LSM_LOAD_PARAM(subpixel_refine);
	LSM_LOAD_PARAM(histogram_bin_px);
	LSM_LOAD_PARAM(min_feature_matches);
	LSM_LOAD_PARAM(dense_search_px);
	LSM_LOAD_PARAM(dense_step_px);
	LSM_LOAD_PARAM(dense_min_ncc);
	LSM_LOAD_PARAM(min_translation_m);
	validate(section);
}

void MotionDropOffDetector::Parameters::validate(const std::string& section) const
{
	requireInRange(section, "frame_gap", frame_gap, 1, 60);
	requireInRange(section, "long_frame_gap", long_frame_gap, 0, 120);
	if (long_frame_gap != 0 && long_frame_gap <= frame_gap) throwConfigError(section, "long_frame_gap", "must be 0 (off) or > frame_gap");
	requireInRange(section, "max_edge_slope_deg", max_edge_slope_deg, 0, 90);
	requirePositive(section, "max_range_m", max_range_m);
	requireInRange(section, "delta_ab_threshold_px", delta_ab_threshold_px, -50, 50);
	requirePositive(section, "max_below_offset_px", max_below_offset_px);
	requireInRange(section, "delta_ab_parallax_ratio", delta_ab_parallax_ratio, 0, 1);
	requireInRange(section, "below_parallax_ratio", below_parallax_ratio, 0, 1);
	requireInRange(section, "min_ground_parallax_px", min_ground_parallax_px, 0, 1000);
	requireInRange(section, "blur_sigma_px", blur_sigma_px, 0, 5);
	requireInRange(section, "canny_low", canny_low, 0, 1000);
	requireInRange(section, "canny_high", canny_high, 0, 1000);
	if (canny_high < canny_low) throwConfigError(section, "canny_high", "must be >= canny_low");
	requireInRange(section, "line_fit_tolerance_px", line_fit_tolerance_px, 1e-3, 10);
	requireInRange(section, "min_edge_length_px", min_edge_length_px, 5, 2000);
	requireInRange(section, "edge_match_tol_px", edge_match_tol_px, 1e-3, 100);
	requireInRange(section, "edge_match_max_angle_deg", edge_match_max_angle_deg, 1e-3, 45);
	requireInRange(section, "min_edge_overlap", min_edge_overlap, 1e-3, 1);
	requireInRange(section, "strip_half_width_px", strip_half_width_px, 1, 20);
	requireInRange(section, "min_edge_ncc", min_edge_ncc, -1, 1);
	if (feature_type != "gftt" && feature_type != "orb" && feature_type != "dense")
		throwConfigError(section, "feature_type", "'" + feature_type + "' is not one of gftt | orb | dense");
	if (feature_type == "dense" && !ground_compensation)
		throwConfigError(section, "feature_type", "dense measures residuals against the ground prediction: it needs ground_compensation = true");
	requireInRange(section, "gftt_quality", gftt_quality, 1e-6, 0.999);
	requireInRange(section, "gftt_min_distance_px", gftt_min_distance_px, 0, 100);
	requireInRange(section, "klt_window_px", klt_window_px, 5, 51);
	if (klt_window_px % 2 == 0) throwConfigError(section, "klt_window_px", "value " + std::to_string(klt_window_px) + " must be odd");
	requireInRange(section, "klt_levels", klt_levels, 0, 5);
	requireInRange(section, "max_fb_error_px", max_fb_error_px, 1e-3, 10);
	requireInRange(section, "band_px", band_px, 5, 200);
	requireInRange(section, "edge_margin_px", edge_margin_px, 0, 50);
	if (edge_margin_px >= band_px) throwConfigError(section, "edge_margin_px", "must be < band_px");
	requireInRange(section, "orb_fast_threshold", orb_fast_threshold, 1, 100);
	requireInRange(section, "max_features", max_features, 10, 100000);
	requireInRange(section, "max_features_per_side", max_features_per_side, 1, 10000);
	requireInRange(section, "feature_search_px", feature_search_px, 1e-3, 100);
	requireInRange(section, "max_hamming", max_hamming, 0, 256);
	requireInRange(section, "histogram_bin_px", histogram_bin_px, 1e-3, 20);
	requireInRange(section, "min_feature_matches", min_feature_matches, 1, 1000);
	requireInRange(section, "dense_search_px", dense_search_px, 1, 20);
	requireInRange(section, "dense_step_px", dense_step_px, 1, 10);
	requireInRange(section, "dense_min_ncc", dense_min_ncc, -1, 1);
	requireInRange(section, "min_translation_m", min_translation_m, 0, 100);
}

void MotionDropOffDetector::Parameters::saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const
{
	MRPT_SAVE_CONFIG_VAR_COMMENT(frame_gap, "N: I2 is the frame N earlier, [1, 60]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(long_frame_gap, "edges the N pair cannot decide are measured against the frame this many earlier (0 = off)");
	MRPT_SAVE_CONFIG_VAR_COMMENT(max_edge_slope_deg, "keep edges with image slope <= this [deg]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(max_range_m, "keep edges whose ground projection is within this of the robot [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(delta_ab_threshold_px, "delta_ab above this = occluding edge [px]; low = aggressive");
	MRPT_SAVE_CONFIG_VAR_COMMENT(delta_ab_parallax_ratio, "occluding also needs delta_ab > this * the ground's parallax at the edge (0 = off)");
	MRPT_SAVE_CONFIG_VAR_COMMENT(below_parallax_ratio, "compensated: the side below moves as the ground within this * the parallax (0 = off)");
	MRPT_SAVE_CONFIG_VAR_COMMENT(min_ground_parallax_px, "edges whose ground parallax over the gap is below this are not decided [px]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(ground_compensation, "compare feature motion with the ground-predicted motion (false = paper's formula)");
	MRPT_SAVE_CONFIG_VAR_COMMENT(max_below_offset_px, "compensated: the side below an occluding edge moves as the frame's ground +- this [px]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(blur_sigma_px, "Gaussian blur before line detection [px]; 0 = off");
	MRPT_SAVE_CONFIG_VAR_COMMENT(canny_low, "FastLineDetector Canny low threshold");
	MRPT_SAVE_CONFIG_VAR_COMMENT(canny_high, "FastLineDetector Canny high threshold");
	MRPT_SAVE_CONFIG_VAR_COMMENT(line_fit_tolerance_px, "FastLineDetector line fit distance threshold [px]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(min_edge_length_px, "shortest segment kept [px]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(edge_match_tol_px, "largest distance of a match from its ground prediction [px]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(edge_match_max_angle_deg, "largest direction difference of a match [deg]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(min_edge_overlap, "overlap / shorter segment length of a match");
	MRPT_SAVE_CONFIG_VAR_COMMENT(strip_half_width_px, "NCC strip half width across the edge [px]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(min_edge_ncc, "strip NCC that confirms an edge match");
	MRPT_SAVE_CONFIG_VAR_COMMENT(feature_type, "gftt (Shi-Tomasi corners tracked by KLT) | orb (ORB matched by Hamming distance) | dense (band alignment)");
	MRPT_SAVE_CONFIG_VAR_COMMENT(gftt_quality, "gftt: corner quality relative to the best corner");
	MRPT_SAVE_CONFIG_VAR_COMMENT(gftt_min_distance_px, "gftt: smallest distance between corners [px]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(klt_window_px, "Lucas-Kanade window [px], odd");
	MRPT_SAVE_CONFIG_VAR_COMMENT(klt_levels, "gftt: Lucas-Kanade pyramid levels");
	MRPT_SAVE_CONFIG_VAR_COMMENT(max_fb_error_px, "gftt: largest forward-backward tracking error [px]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(band_px, "feature band height on each side of an edge [px]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(edge_margin_px, "features closer than this to the edge are ignored [px]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(orb_fast_threshold, "ORB FAST threshold");
	MRPT_SAVE_CONFIG_VAR_COMMENT(max_features, "features per frame");
	MRPT_SAVE_CONFIG_VAR_COMMENT(max_features_per_side, "features used per edge side (evenly subsampled)");
	MRPT_SAVE_CONFIG_VAR_COMMENT(feature_search_px, "feature match radius around the ground prediction [px]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(max_hamming, "largest ORB descriptor distance of a match");
	MRPT_SAVE_CONFIG_VAR_COMMENT(subpixel_refine, "refine matches with one Lucas-Kanade step");
	MRPT_SAVE_CONFIG_VAR_COMMENT(histogram_bin_px, "histogram bin width of the distance modes [px]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(min_feature_matches, "matches needed on each side of an edge");
	MRPT_SAVE_CONFIG_VAR_COMMENT(dense_search_px, "dense: largest band shift searched [px]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(dense_step_px, "dense: sample spacing in the bands [px]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(dense_min_ncc, "dense: NCC of the aligned band needed to measure a side");
	MRPT_SAVE_CONFIG_VAR_COMMENT(min_translation_m, "robot translation over the gap below which nothing is detected [m]");
}
}  // namespace lsm::motion
