// PoseEstimator::Parameters: loading with validation, saving, mode names.
#include <mrpt/config/CConfigFileBase.h>

#include "IcpConfig.h"
#include "lsm/core/Params.h"
#include "lsm/pose/PoseEstimator.h"

namespace lsm::pose
{
const char* toString(PoseMode m)
{
	switch (m)
	{
		case PoseMode::ICP: return "icp";
		case PoseMode::ICP_STOCK: return "icp_stock";
		case PoseMode::ODOMETRY: return "odometry";
		case PoseMode::FILE: return "file";
	}
	return "?";
}

PoseMode PoseEstimator::Parameters::poseMode() const
{
	for (PoseMode m : {PoseMode::ICP, PoseMode::ICP_STOCK, PoseMode::ODOMETRY, PoseMode::FILE})
		if (mode == toString(m)) return m;
	throwConfigError("pose", "mode", "unknown mode '" + mode + "' (icp, icp_stock, odometry, file)");
}

void PoseEstimator::Parameters::loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section)
{
	requireKnownKeys(cfg, section,
					 {"mode", "trajectory_file", "laser_label", "odometry_label", "max_extrapolation_s", "source_wait_s", "initial_x_m",
					  "initial_y_m", "initial_yaw_deg", "fuse_degenerate", "odometry_prior_points", "weak_min_cos"});
	LSM_LOAD_PARAM(mode);
	LSM_LOAD_PARAM(trajectory_file);
	LSM_LOAD_PARAM(laser_label);
	LSM_LOAD_PARAM(odometry_label);
	LSM_LOAD_PARAM(max_extrapolation_s);
	LSM_LOAD_PARAM(source_wait_s);
	LSM_LOAD_PARAM(initial_x_m);
	LSM_LOAD_PARAM(initial_y_m);
	LSM_LOAD_PARAM(initial_yaw_deg);
	LSM_LOAD_PARAM(fuse_degenerate);
	LSM_LOAD_PARAM(odometry_prior_points);
	LSM_LOAD_PARAM(weak_min_cos);
	try
	{
		(void)poseMode();
	}
	catch (const ConfigError&)
	{
		throwConfigError(section, "mode", "unknown mode '" + mode + "' (icp, icp_stock, odometry, file)");
	}
	if (mode == "file" && trajectory_file.empty()) throwConfigError(section, "trajectory_file", "mode = file needs a TUM trajectory file");
	requireInRange(section, "max_extrapolation_s", max_extrapolation_s, 0, 5);
	requireInRange(section, "source_wait_s", source_wait_s, 1e-3, 600);
	requireInRange(section, "initial_yaw_deg", initial_yaw_deg, -360, 360);
	requireInRange(section, "odometry_prior_points", odometry_prior_points, 0, 1e6);
	requireInRange(section, "weak_min_cos", weak_min_cos, 1e-3, 1);
	degeneracy.loadFromConfigFile(cfg, section + "_degeneracy");
	icp_slam_section = section + "_icp_MappingApplication";
	icp_section = section + "_icp_ICP";
	icp_sections = detail::validateAndCopyIcpSections(cfg, icp_slam_section, icp_section);
	(void)detail::makeIcpConfig(*this);	 // the map definitions must create a usable map
}

void PoseEstimator::Parameters::saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const
{
	MRPT_SAVE_CONFIG_VAR_COMMENT(mode, "icp | icp_stock | odometry | file");
	MRPT_SAVE_CONFIG_VAR_COMMENT(trajectory_file, "TUM file (mode = file, or fallback without laser and odometry)");
	MRPT_SAVE_CONFIG_VAR_COMMENT(laser_label, "sensorLabel of the 2D scans (empty = any)");
	MRPT_SAVE_CONFIG_VAR_COMMENT(odometry_label, "sensorLabel of the odometry (empty = any)");
	MRPT_SAVE_CONFIG_VAR_COMMENT(max_extrapolation_s, "constant-velocity extrapolation limit of poseAt() [s]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(source_wait_s, "observation time before deciding that laser/odometry are missing [s]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(initial_x_m, "T_map_robot at the first reading: x [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(initial_y_m, "y [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(initial_yaw_deg, "yaw [deg]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(fuse_degenerate, "icp: fuse with odometry along degenerate scan directions");
	MRPT_SAVE_CONFIG_VAR_COMMENT(odometry_prior_points, "icp: weight of the odometry prediction along the weak direction [points]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(weak_min_cos, "icp: |cos(normal, weak direction)| for a point to count along it");
	degeneracy.saveToConfigFile(c, s + "_degeneracy");
	detail::writeIcpSections(*this, c, s);
}
}  // namespace lsm::pose
