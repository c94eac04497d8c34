#include <mrpt/config/CConfigFileBase.h>

#include "lsm/core/Params.h"
#include "lsm/safety/SafetyAnalyzer.h"

namespace lsm::safety
{
void SafetyAnalyzer::Parameters::loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section)
{
	requireKnownKeys(cfg, section,
					 {"robot_height_m", "clearance_margin_m", "max_step_m", "segment_step_m", "plane_step_tolerance_m", "max_slope_deg", "slope_tolerance_deg", "level_slope_deg", "min_incline_length_m", "incline_excess_m", "level_excess_m", "obstacle_min_height_m", "drop_min_m",
					  "drop_search_m", "ref_radius_m", "gap_bridge_m", "min_region_cells", "min_propagate_cells", "min_below_cells", "min_above_cells", "max_ground_speck_cells", "lower_blur_m", "slope_window_cells", "start_radius_m", "prior_seed_fraction"});
	LSM_LOAD_PARAM(robot_height_m);
	LSM_LOAD_PARAM(clearance_margin_m);
	LSM_LOAD_PARAM(max_step_m);
	LSM_LOAD_PARAM(segment_step_m);
	LSM_LOAD_PARAM(plane_step_tolerance_m);
	LSM_LOAD_PARAM(max_slope_deg);
	LSM_LOAD_PARAM(slope_tolerance_deg);
	LSM_LOAD_PARAM(level_slope_deg);
	LSM_LOAD_PARAM(min_incline_length_m);
	LSM_LOAD_PARAM(incline_excess_m);
	LSM_LOAD_PARAM(level_excess_m);
	LSM_LOAD_PARAM(obstacle_min_height_m);
	LSM_LOAD_PARAM(drop_min_m);
	LSM_LOAD_PARAM(drop_search_m);
	LSM_LOAD_PARAM(gap_bridge_m);
	LSM_LOAD_PARAM(ref_radius_m);
	LSM_LOAD_PARAM(min_region_cells);
	LSM_LOAD_PARAM(min_below_cells);
	LSM_LOAD_PARAM(min_propagate_cells);
	LSM_LOAD_PARAM(min_above_cells);
	LSM_LOAD_PARAM(max_ground_speck_cells);
	LSM_LOAD_PARAM(lower_blur_m);
	LSM_LOAD_PARAM(slope_window_cells);
	LSM_LOAD_PARAM(start_radius_m);
	LSM_LOAD_PARAM(prior_seed_fraction);
	requirePositive(section, "robot_height_m", robot_height_m);
	requireInRange(section, "clearance_margin_m", clearance_margin_m, 0, 2);
	requireInRange(section, "max_step_m", max_step_m, 0.001, 0.5);
	requireInRange(section, "segment_step_m", segment_step_m, 0.001, 0.5);
	requireInRange(section, "plane_step_tolerance_m", plane_step_tolerance_m, 0.0, 0.5);
	requireInRange(section, "max_slope_deg", max_slope_deg, 0, 60);
	requireInRange(section, "slope_tolerance_deg", slope_tolerance_deg, 0, 20);
	requireInRange(section, "level_slope_deg", level_slope_deg, 0, max_slope_deg);
	requireInRange(section, "min_incline_length_m", min_incline_length_m, 0, 100);
	requireInRange(section, "incline_excess_m", incline_excess_m, 0, 1);
	requireInRange(section, "level_excess_m", level_excess_m, 0, 1);
	requirePositive(section, "obstacle_min_height_m", obstacle_min_height_m);
	requirePositive(section, "drop_min_m", drop_min_m);
	requireInRange(section, "drop_search_m", drop_search_m, 0, 5);
	requireInRange(section, "gap_bridge_m", gap_bridge_m, 0, 2);
	requireInRange(section, "ref_radius_m", ref_radius_m, 0, 5);
	requireInRange(section, "min_region_cells", min_region_cells, 1, 100000);
	requireInRange(section, "min_below_cells", min_below_cells, 1, 100000);
	requireInRange(section, "min_propagate_cells", min_propagate_cells, 1, 100000);
	requireInRange(section, "min_above_cells", min_above_cells, 1, 100000);
	requireInRange(section, "max_ground_speck_cells", max_ground_speck_cells, 0, 1000);
	requireInRange(section, "lower_blur_m", lower_blur_m, 0, 5);
	requireInRange(section, "slope_window_cells", slope_window_cells, 1, 10);
	requireInRange(section, "start_radius_m", start_radius_m, 0.1, 20);
	requireInRange(section, "prior_seed_fraction", prior_seed_fraction, 0, 1);
}

void SafetyAnalyzer::Parameters::saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const
{
	MRPT_SAVE_CONFIG_VAR_COMMENT(robot_height_m, "robot height [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(clearance_margin_m, "clearance above robot height [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(max_step_m, "largest traversable height step [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(segment_step_m, "neighbours closer in height join one region [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(plane_step_tolerance_m, "region planes may differ by max_step_m + this at a boundary [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(max_slope_deg, "steepest traversable incline [deg]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(slope_tolerance_deg, "fitted slope tolerance over max_slope_deg [deg]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(level_slope_deg, "level ground below this slope [deg]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(min_incline_length_m, "shorter inclines that rise more than max_step_m are blurred steps (0 = off) [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(incline_excess_m, "inclines spanning more height than their plane by this are blurred steps (0 = off) [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(level_excess_m, "the same for level regions (0 = off) [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(obstacle_min_height_m, "ABOVE_GROUND this far above the reachable surface [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(drop_min_m, "BELOW_GROUND / drop-off depth [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(drop_search_m, "search across unobserved cells for a lower surface [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(ref_radius_m, "compare with the highest reachable surface this close [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(gap_bridge_m, "regions this close across unobserved cells are neighbours [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(min_region_cells, "smallest region that stands on its own [cells]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(min_propagate_cells, "smaller regions do not pass reachability on [cells]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(min_below_cells, "smaller BELOW_GROUND patches become UNKNOWN [cells]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(min_above_cells, "smaller ABOVE_GROUND patches become UNKNOWN [cells]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(lower_blur_m, "cut-off GROUND lower than the reference by > max_step_m within this distance of BELOW_GROUND becomes BELOW_GROUND [m]; 0 = off");
	MRPT_SAVE_CONFIG_VAR_COMMENT(max_ground_speck_cells, "GROUND patches this small amid one hazard take it (0 = off)");
	MRPT_SAVE_CONFIG_VAR_COMMENT(slope_window_cells, "half-size of the local slope window [cells]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(start_radius_m, "start regions within this radius of the robot [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(prior_seed_fraction, "also start regions mostly GROUND at their height in the run's map (0 = off)");
}
}  // namespace lsm::safety
