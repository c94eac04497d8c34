// CorrelationStereo::Parameters: .ini loading, saving and validation.
#include <mrpt/config/CConfigFileBase.h>

#include <algorithm>
#include <vector>

#include "lsm/core/Params.h"
#include "lsm/stereo/CorrelationStereo.h"

namespace lsm::stereo
{
namespace
{
void requireOdd(const std::string& section, const std::string& key, int value)
{
	if (value % 2 == 0) throwConfigError(section, key, "value " + std::to_string(value) + " must be odd");
}

int roundUpTo16(int v) { return (v + 15) / 16 * 16; }
}  // namespace

void CorrelationStereo::Parameters::loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section)
{
	requireKnownKeys(cfg, section,
					 {"method", "num_disparities", "min_depth_m", "min_disparity", "uniqueness_ratio", "lr_check", "lr_max_diff_px", "min_texture", "min_correlation", "correlation_window",
					  "speckle_window_size", "speckle_range_px", "multiscale", "pad_left_border", "updown_check", "updown_max_diff_px", "updown_keep", "ground_shift", "ground_shift_margin_px", "bm_block_size", "bm_pre_filter_cap", "bm_texture_threshold",
					  "sgbm_block_size", "sgbm_mode", "sgbm_p1", "sgbm_p2", "sgbm_pre_filter_cap", "sgbm_use_color"});
	LSM_LOAD_PARAM(num_disparities);
	LSM_LOAD_PARAM(min_depth_m);
	LSM_LOAD_PARAM(min_disparity);
	LSM_LOAD_PARAM(uniqueness_ratio);
	LSM_LOAD_PARAM(lr_check);
	LSM_LOAD_PARAM(lr_max_diff_px);
	LSM_LOAD_PARAM(min_texture);
	LSM_LOAD_PARAM(min_correlation);
	LSM_LOAD_PARAM(correlation_window);
	LSM_LOAD_PARAM(speckle_window_size);
	LSM_LOAD_PARAM(speckle_range_px);
	LSM_LOAD_PARAM(multiscale);
	LSM_LOAD_PARAM(pad_left_border);
	LSM_LOAD_PARAM(updown_check);
	LSM_LOAD_PARAM(updown_max_diff_px);
	LSM_LOAD_PARAM(updown_keep);
	LSM_LOAD_PARAM(ground_shift);
	LSM_LOAD_PARAM(ground_shift_margin_px);
	LSM_LOAD_PARAM(bm_block_size);
	LSM_LOAD_PARAM(bm_pre_filter_cap);
	LSM_LOAD_PARAM(bm_texture_threshold);
	LSM_LOAD_PARAM(sgbm_block_size);
	LSM_LOAD_PARAM(sgbm_mode);
	LSM_LOAD_PARAM(sgbm_p1);
	LSM_LOAD_PARAM(sgbm_p2);
	LSM_LOAD_PARAM(sgbm_pre_filter_cap);
	LSM_LOAD_PARAM(sgbm_use_color);
	validate(section);
}

void CorrelationStereo::Parameters::validate(const std::string& section) const
{
	requireInRange(section, "num_disparities", num_disparities, 16, 256);
	if (num_disparities % 16 != 0) throwConfigError(section, "num_disparities", "value " + std::to_string(num_disparities) + " must be a multiple of 16");
	requireInRange(section, "min_depth_m", min_depth_m, 0, 100);
	requireInRange(section, "min_disparity", min_disparity, 0, 256);
	requireInRange(section, "uniqueness_ratio", uniqueness_ratio, 0, 100);
	requireOneOf(section, "lr_check", lr_check, {"none", "fast", "full"});
	requireInRange(section, "lr_max_diff_px", lr_max_diff_px, 0, 16);
	requireInRange(section, "updown_max_diff_px", updown_max_diff_px, 0, 16);
	requireInRange(section, "ground_shift_margin_px", ground_shift_margin_px, 0, 64);
	requireInRange(section, "min_texture", min_texture, 0, 255);
	requireInRange(section, "min_correlation", min_correlation, -1, 1);
	requireInRange(section, "correlation_window", correlation_window, 3, 51);
	requireOdd(section, "correlation_window", correlation_window);
	requireInRange(section, "speckle_window_size", speckle_window_size, 0, 100000);
	requireInRange(section, "speckle_range_px", speckle_range_px, 0, 64);
	requireInRange(section, "bm_block_size", bm_block_size, 5, 51);
	requireOdd(section, "bm_block_size", bm_block_size);
	requireInRange(section, "bm_pre_filter_cap", bm_pre_filter_cap, 1, 63);
	requireInRange(section, "bm_texture_threshold", bm_texture_threshold, 0, 100000);
	requireInRange(section, "sgbm_block_size", sgbm_block_size, 1, 21);
	requireOdd(section, "sgbm_block_size", sgbm_block_size);
	requireOneOf(section, "sgbm_mode", sgbm_mode, {"sgbm", "hh", "3way", "hh4"});
	requireInRange(section, "sgbm_p1", sgbm_p1, 0, 1e6);
	requireInRange(section, "sgbm_p2", sgbm_p2, 0, 1e6);
	const int cn = sgbm_use_color ? 3 : 1, b2 = sgbm_block_size * sgbm_block_size;
	const int p1 = sgbm_p1 > 0 ? sgbm_p1 : 8 * cn * b2, p2 = sgbm_p2 > 0 ? sgbm_p2 : 32 * cn * b2;
	if (p2 <= p1) throwConfigError(section, "sgbm_p2", "effective P2 = " + std::to_string(p2) + " must be > P1 = " + std::to_string(p1));
	requireInRange(section, "sgbm_pre_filter_cap", sgbm_pre_filter_cap, 1, 255);
}

void CorrelationStereo::Parameters::saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const
{
	MRPT_SAVE_CONFIG_VAR_COMMENT(num_disparities, "disparities searched [px], multiple of 16, [16, 256]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(min_depth_m, "nearest depth searched: widens num_disparities for the rig (f*B/min_depth_m, <= 256) [m]; 0 = off");
	MRPT_SAVE_CONFIG_VAR_COMMENT(min_disparity, "smallest disparity searched [px], [0, 256]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(uniqueness_ratio, "margin of the best over the 2nd best cost [%], [0, 100]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(lr_check, "left-right check: none | fast (OpenCV disp12MaxDiff) | full (second match)");
	MRPT_SAVE_CONFIG_VAR_COMMENT(lr_max_diff_px, "largest |dL - dR| kept [px], [0, 16]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(min_texture, "min mean |dI/dx| over the block [grey levels/px]; 0 = off");
	MRPT_SAVE_CONFIG_VAR_COMMENT(min_correlation, "min ZNCC of a match over correlation_window, [-1, 1]; 0 = off");
	MRPT_SAVE_CONFIG_VAR_COMMENT(correlation_window, "match confidence window [px], odd, [3, 51]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(speckle_window_size, "largest speckle region removed [px]; 0 = off");
	MRPT_SAVE_CONFIG_VAR_COMMENT(speckle_range_px, "disparity step separating speckle regions [px]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(multiscale, "fill invalid pixels from a half-resolution match");
	MRPT_SAVE_CONFIG_VAR_COMMENT(pad_left_border, "also match the leftmost num_disparities columns");
	MRPT_SAVE_CONFIG_VAR_COMMENT(updown_check, "also match the upside-down pair, keep the mean where both agree");
	MRPT_SAVE_CONFIG_VAR_COMMENT(updown_max_diff_px, "largest difference of the two kept [px]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(updown_keep, "where they disagree: keep the upright match (true) or invalidate");
	MRPT_SAVE_CONFIG_VAR_COMMENT(ground_shift, "shift each right-image row by the floor's disparity (from the rig) before matching");
	MRPT_SAVE_CONFIG_VAR_COMMENT(ground_shift_margin_px, "ground_shift: disparity kept in the search beyond the floor [px], [0, 64]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(bm_block_size, "StereoBM window [px], odd, [5, 51]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(bm_pre_filter_cap, "StereoBM prefilter clip, [1, 63]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(bm_texture_threshold, "StereoBM texture threshold (window sum)");
	MRPT_SAVE_CONFIG_VAR_COMMENT(sgbm_block_size, "StereoSGBM window [px], odd, [1, 21]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(sgbm_mode, "sgbm | hh | 3way | hh4");
	MRPT_SAVE_CONFIG_VAR_COMMENT(sgbm_p1, "SGBM P1; 0 = 8 * channels * block^2");
	MRPT_SAVE_CONFIG_VAR_COMMENT(sgbm_p2, "SGBM P2 (> P1); 0 = 32 * channels * block^2");
	MRPT_SAVE_CONFIG_VAR_COMMENT(sgbm_pre_filter_cap, "SGBM x-derivative clip, [1, 255]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(sgbm_use_color, "SGBM matches BGR instead of grey");
}

CorrelationStereo::Parameters CorrelationStereo::Parameters::halfResolution() const
{
	Parameters h = *this;
	h.num_disparities = std::max(16, roundUpTo16((num_disparities + 1) / 2));
	h.min_disparity = min_disparity / 2;
	h.speckle_window_size = speckle_window_size / 4;
	h.multiscale = false;
	return h;
}

}  // namespace lsm::stereo
