// SegmentationStereo::Parameters: .ini loading, saving and validation; the "ss" factory entry.
#include <mrpt/config/CConfigFileBase.h>

#include "lsm/core/Params.h"
#include "lsm/stereo/SegmentationStereo.h"

namespace lsm::stereo
{
void SegmentationStereo::Parameters::loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section)
{
	requireKnownKeys(cfg, section,
					 {"method", "initial_method", "initial_section", "plane_model", "segmenter", "seg_sigma", "seg_k", "seg_min_size", "fit_inlier_px",
					  "fit_ransac_iterations", "fit_irls_iterations", "fit_min_pixels", "fit_min_inlier_fraction", "fit_max_samples", "fit_facing_graze_deg", "horizontal_min_m",
					  "horizontal_max_m", "horizontal_step_m", "fronto_step_px", "cluster_height_m", "cluster_angle_deg", "cluster_distance_m",
					  "cluster_disparity_px", "cluster_slope", "support_threshold", "support_step_px", "cost_truncation", "outside_cost", "initial_weight", "initial_truncation_px",
					  "cost_sample_step", "smoothness_weight", "max_expansion_cycles", "label_rings", "label_top_support", "min_valid_fraction", "min_view_angle_deg",
					  "refine_band_px", "refine_radius_px", "refine_step_px", "refine_colour_sigma"});
	LSM_LOAD_PARAM(initial_method);
	LSM_LOAD_PARAM(initial_section);
	LSM_LOAD_PARAM(plane_model);
	LSM_LOAD_PARAM(segmenter);
	LSM_LOAD_PARAM(seg_sigma);
	LSM_LOAD_PARAM(seg_k);
	LSM_LOAD_PARAM(seg_min_size);
	LSM_LOAD_PARAM(fit_inlier_px);
	LSM_LOAD_PARAM(fit_ransac_iterations);
	LSM_LOAD_PARAM(fit_irls_iterations);
	LSM_LOAD_PARAM(fit_min_pixels);
	LSM_LOAD_PARAM(fit_min_inlier_fraction);
	LSM_LOAD_PARAM(fit_max_samples);
	LSM_LOAD_PARAM(fit_facing_graze_deg);
	LSM_LOAD_PARAM(horizontal_min_m);
	LSM_LOAD_PARAM(horizontal_max_m);
	LSM_LOAD_PARAM(horizontal_step_m);
	LSM_LOAD_PARAM(fronto_step_px);
	LSM_LOAD_PARAM(cluster_height_m);
	LSM_LOAD_PARAM(cluster_angle_deg);
	LSM_LOAD_PARAM(cluster_distance_m);
	LSM_LOAD_PARAM(cluster_disparity_px);
	LSM_LOAD_PARAM(cluster_slope);
	LSM_LOAD_PARAM(support_threshold);
	LSM_LOAD_PARAM(support_step_px);
	LSM_LOAD_PARAM(cost_truncation);
	LSM_LOAD_PARAM(outside_cost);
	LSM_LOAD_PARAM(initial_weight);
	LSM_LOAD_PARAM(initial_truncation_px);
	LSM_LOAD_PARAM(cost_sample_step);
	LSM_LOAD_PARAM(smoothness_weight);
	LSM_LOAD_PARAM(max_expansion_cycles);
	LSM_LOAD_PARAM(label_rings);
	LSM_LOAD_PARAM(label_top_support);
	LSM_LOAD_PARAM(min_valid_fraction);
	LSM_LOAD_PARAM(min_view_angle_deg);
	LSM_LOAD_PARAM(refine_band_px);
	LSM_LOAD_PARAM(refine_radius_px);
	LSM_LOAD_PARAM(refine_step_px);
	LSM_LOAD_PARAM(refine_colour_sigma);
	validate(section);
}

void SegmentationStereo::Parameters::validate(const std::string& section) const
{
	requireOneOf(section, "initial_method", initial_method, {"bm", "sgbm"});
	if (initial_section.empty()) throwConfigError(section, "initial_section", "must name the section of initial_method");
	if (initial_section == section) throwConfigError(section, "initial_section", "must differ from the SS section itself");
	requireOneOf(section, "plane_model", plane_model, {"world", "disparity"});
	requireOneOf(section, "segmenter", segmenter, {"own", "ximgproc"});
	requireInRange(section, "seg_sigma", seg_sigma, 1e-3, 10);
	requireInRange(section, "seg_k", seg_k, 1e-3, 1e5);
	requireInRange(section, "seg_min_size", seg_min_size, 1, 1e6);
	requireInRange(section, "fit_inlier_px", fit_inlier_px, 1e-3, 20);
	requireInRange(section, "fit_ransac_iterations", fit_ransac_iterations, 0, 1000);
	requireInRange(section, "fit_irls_iterations", fit_irls_iterations, 0, 100);
	requireInRange(section, "fit_min_pixels", fit_min_pixels, 3, 1e6);
	requireInRange(section, "fit_min_inlier_fraction", fit_min_inlier_fraction, 0, 1);
	requireInRange(section, "fit_max_samples", fit_max_samples, 10, 1e6);
	requireInRange(section, "fit_facing_graze_deg", fit_facing_graze_deg, 0, 90);
	requireInRange(section, "horizontal_min_m", horizontal_min_m, -100, 100);
	requireInRange(section, "horizontal_max_m", horizontal_max_m, horizontal_min_m, 100);
	requireInRange(section, "horizontal_step_m", horizontal_step_m, 0, 100);
	if (horizontal_step_m > 0 && (horizontal_max_m - horizontal_min_m) / horizontal_step_m > 10000)
		throwConfigError(section, "horizontal_step_m", "gives more than 10000 planes");
	requireInRange(section, "fronto_step_px", fronto_step_px, 0, 256);
	if (fronto_step_px > 0 && fronto_step_px < 0.05) throwConfigError(section, "fronto_step_px", "must be 0 or >= 0.05");
	requireInRange(section, "cluster_height_m", cluster_height_m, 0, 10);
	requireInRange(section, "cluster_angle_deg", cluster_angle_deg, 0, 90);
	requireInRange(section, "cluster_distance_m", cluster_distance_m, 0, 10);
	requireInRange(section, "cluster_disparity_px", cluster_disparity_px, 0, 64);
	requireInRange(section, "cluster_slope", cluster_slope, 0, 10);
	requireInRange(section, "support_threshold", support_threshold, 1e-3, 765);
	requireInRange(section, "support_step_px", support_step_px, 1, 64);
	requireInRange(section, "cost_truncation", cost_truncation, 1e-3, 765);
	requireInRange(section, "outside_cost", outside_cost, 0, 765);
	requireInRange(section, "initial_weight", initial_weight, 0, 1e4);
	requireInRange(section, "initial_truncation_px", initial_truncation_px, 1e-3, 256);
	requireInRange(section, "cost_sample_step", cost_sample_step, 1, 64);
	requireInRange(section, "smoothness_weight", smoothness_weight, 0, 1e6);
	requireInRange(section, "max_expansion_cycles", max_expansion_cycles, 1, 100);
	requireInRange(section, "label_rings", label_rings, 0, 10);
	requireInRange(section, "label_top_support", label_top_support, 0, 10000);
	requireInRange(section, "min_valid_fraction", min_valid_fraction, 0, 1);
	requireInRange(section, "min_view_angle_deg", min_view_angle_deg, 0, 90);
	requireInRange(section, "refine_band_px", refine_band_px, 0, 16);
	requireInRange(section, "refine_radius_px", refine_radius_px, 1, 10);
	requireInRange(section, "refine_step_px", refine_step_px, 1, refine_radius_px);
	requireInRange(section, "refine_colour_sigma", refine_colour_sigma, 1, 765);
}

void SegmentationStereo::Parameters::saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const
{
	MRPT_SAVE_CONFIG_VAR_COMMENT(initial_method, "CS method of the initial disparity: bm | sgbm");
	MRPT_SAVE_CONFIG_VAR_COMMENT(initial_section, "section configuring initial_method");
	MRPT_SAVE_CONFIG_VAR_COMMENT(plane_model, "world (robot-frame horizontal/vertical) | disparity (general planes)");
	MRPT_SAVE_CONFIG_VAR_COMMENT(segmenter, "own | ximgproc");
	MRPT_SAVE_CONFIG_VAR_COMMENT(seg_sigma, "segmentation pre-smoothing [px]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(seg_k, "FH threshold scale; larger -> larger segments");
	MRPT_SAVE_CONFIG_VAR_COMMENT(seg_min_size, "smallest segment [px]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(fit_inlier_px, "plane-fit inlier residual [px]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(fit_ransac_iterations, "RANSAC hypotheses per fit");
	MRPT_SAVE_CONFIG_VAR_COMMENT(fit_irls_iterations, "IRLS iterations per fit");
	MRPT_SAVE_CONFIG_VAR_COMMENT(fit_min_pixels, "min valid pixels for a fit");
	MRPT_SAVE_CONFIG_VAR_COMMENT(fit_min_inlier_fraction, "min inlier fraction of a fit");
	MRPT_SAVE_CONFIG_VAR_COMMENT(fit_max_samples, "valid pixels used per fit");
	MRPT_SAVE_CONFIG_VAR_COMMENT(fit_facing_graze_deg, "world: vertical fits closer than this to the line of sight become camera-facing unless clearly worse; 0 = off");
	MRPT_SAVE_CONFIG_VAR_COMMENT(horizontal_min_m, "lowest added horizontal plane [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(horizontal_max_m, "highest added horizontal plane [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(horizontal_step_m, "spacing of added horizontal planes [m]; 0 = none");
	MRPT_SAVE_CONFIG_VAR_COMMENT(fronto_step_px, "spacing of added fronto-parallel planes (disparity model) [px]; 0 = none");
	MRPT_SAVE_CONFIG_VAR_COMMENT(cluster_height_m, "horizontal planes closer in height cluster [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(cluster_angle_deg, "vertical planes closer in orientation cluster [deg]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(cluster_distance_m, "... and in distance from the origin [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(cluster_disparity_px, "general planes closer in disparity at both centroids cluster [px]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(cluster_slope, "... and in slope [px/px]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(support_threshold, "|I_L - I_R| (RGB sum) below which a pixel supports a plane");
	MRPT_SAVE_CONFIG_VAR_COMMENT(support_step_px, "support counted on every n-th row/column");
	MRPT_SAVE_CONFIG_VAR_COMMENT(cost_truncation, "per-pixel matching cost cap (RGB sum)");
	MRPT_SAVE_CONFIG_VAR_COMMENT(outside_cost, "cost of a pixel matched outside the right image");
	MRPT_SAVE_CONFIG_VAR_COMMENT(initial_weight, "weight of min(|d - d_initial|, initial_truncation_px) in C(S,P); 0 = paper");
	MRPT_SAVE_CONFIG_VAR_COMMENT(initial_truncation_px, "cap of |d - d_initial| [px]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(cost_sample_step, "C(S,P) from every n-th pixel of a segment");
	MRPT_SAVE_CONFIG_VAR_COMMENT(smoothness_weight, "Potts penalty per shared boundary pixel");
	MRPT_SAVE_CONFIG_VAR_COMMENT(max_expansion_cycles, "alpha-expansion passes over all planes");
	MRPT_SAVE_CONFIG_VAR_COMMENT(label_rings, "label pruning: planes of segments within this many adjacency steps; 0 = all planes");
	MRPT_SAVE_CONFIG_VAR_COMMENT(label_top_support, "... plus this many best-supported planes");
	MRPT_SAVE_CONFIG_VAR_COMMENT(min_view_angle_deg, "world: vertical planes seen at less than this angle from the line of sight get no estimate; 0 = off");
	MRPT_SAVE_CONFIG_VAR_COMMENT(refine_band_px, "pixels this close to another segment choose among the planes nearby by a window cost; 0 = off");
	MRPT_SAVE_CONFIG_VAR_COMMENT(refine_radius_px, "that window's radius [px]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(refine_step_px, "the window's every n-th row and column");
	MRPT_SAVE_CONFIG_VAR_COMMENT(refine_colour_sigma, "colour difference (RGB summed) at which a window pixel's weight falls to 1/e");
	MRPT_SAVE_CONFIG_VAR_COMMENT(min_valid_fraction, "segments with fewer valid initial disparities get no estimate; 0 = all get a plane");
}

std::unique_ptr<DisparityAlgorithm> createSegmentationStereo(const mrpt::config::CConfigFileBase& cfg, const std::string& section)
{
	SegmentationStereo::Parameters p;
	p.loadFromConfigFile(cfg, section);
	auto initial = createDisparityAlgorithm(p.initial_method, cfg, p.initial_section);
	return std::make_unique<SegmentationStereo>(p, std::move(initial));
}

}  // namespace lsm::stereo
