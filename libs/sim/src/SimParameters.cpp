#include "lsm/sim/SimParameters.h"

#include <mrpt/config/CConfigFileBase.h>
#include <mrpt/core/format.h>

#include <algorithm>
#include <cmath>

#include "lsm/core/Params.h"

namespace lsm::sim
{
void StereoParams::loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section)
{
	requireKnownKeys(cfg, section, {"width", "height", "hfov_deg", "baseline_m", "x_m", "y_m", "z_m", "pitch_down_deg", "rate_hz", "noise_sigma",
									"right_gain", "right_bias", "jpeg_quality", "antialias", "max_range_m", "sensor_label"});
	LSM_LOAD_PARAM(width);
	LSM_LOAD_PARAM(height);
	LSM_LOAD_PARAM(hfov_deg);
	LSM_LOAD_PARAM(baseline_m);
	LSM_LOAD_PARAM(x_m);
	LSM_LOAD_PARAM(y_m);
	LSM_LOAD_PARAM(z_m);
	LSM_LOAD_PARAM(pitch_down_deg);
	LSM_LOAD_PARAM(rate_hz);
	LSM_LOAD_PARAM(noise_sigma);
	LSM_LOAD_PARAM(right_gain);
	LSM_LOAD_PARAM(right_bias);
	LSM_LOAD_PARAM(jpeg_quality);
	LSM_LOAD_PARAM(antialias);
	LSM_LOAD_PARAM(max_range_m);
	LSM_LOAD_PARAM(sensor_label);
	requireInRange(section, "width", width, 16, 4096);
	requireInRange(section, "height", height, 16, 4096);
	requireInRange(section, "hfov_deg", hfov_deg, 10, 150);
	requirePositive(section, "baseline_m", baseline_m);
	requireInRange(section, "pitch_down_deg", pitch_down_deg, -45, 80);
	requirePositive(section, "rate_hz", rate_hz);
	requireInRange(section, "noise_sigma", noise_sigma, 0, 50);
	requireInRange(section, "right_gain", right_gain, 0.5, 2.0);
	requireInRange(section, "jpeg_quality", jpeg_quality, 0, 100);
	requirePositive(section, "max_range_m", max_range_m);
}

void StereoParams::saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const
{
	MRPT_SAVE_CONFIG_VAR_COMMENT(width, "image width [px]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(height, "image height [px]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(hfov_deg, "horizontal field of view [deg]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(baseline_m, "stereo baseline [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(x_m, "rig centre, forward on the robot [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(y_m, "rig centre, left on the robot [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(z_m, "rig height above the floor [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(pitch_down_deg, "downward pitch [deg]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(rate_hz, "frame rate [Hz]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(noise_sigma, "image noise std [grey levels]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(right_gain, "right/left exposure gain");
	MRPT_SAVE_CONFIG_VAR_COMMENT(right_bias, "right/left brightness offset [grey levels]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(jpeg_quality, "0 = PNG, 1..100 = JPEG quality");
	MRPT_SAVE_CONFIG_VAR_COMMENT(antialias, "adaptive 4x supersampling");
	MRPT_SAVE_CONFIG_VAR_COMMENT(max_range_m, "render range [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(sensor_label, "observation sensorLabel");
}

double StereoParams::focalPx() const { return 0.5 * width / std::tan(0.5 * hfov_deg * M_PI / 180.0); }

void LaserParams::loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section)
{
	requireKnownKeys(cfg, section, {"rate_hz", "aperture_deg", "resolution_deg", "max_range_m", "x_m", "z_m", "range_sigma_m", "sensor_label"});
	LSM_LOAD_PARAM(rate_hz);
	LSM_LOAD_PARAM(aperture_deg);
	LSM_LOAD_PARAM(resolution_deg);
	LSM_LOAD_PARAM(max_range_m);
	LSM_LOAD_PARAM(x_m);
	LSM_LOAD_PARAM(z_m);
	LSM_LOAD_PARAM(range_sigma_m);
	LSM_LOAD_PARAM(sensor_label);
	requirePositive(section, "rate_hz", rate_hz);
	requireInRange(section, "aperture_deg", aperture_deg, 1, 360);
	requireInRange(section, "resolution_deg", resolution_deg, 0.01, 10);
	requirePositive(section, "max_range_m", max_range_m);
	requireInRange(section, "range_sigma_m", range_sigma_m, 0, 1);
}

void LaserParams::saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const
{
	MRPT_SAVE_CONFIG_VAR_COMMENT(rate_hz, "scan rate [Hz]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(aperture_deg, "field of view [deg]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(resolution_deg, "angular step [deg]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(max_range_m, "maximum range [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(x_m, "forward on the robot [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(z_m, "height [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(range_sigma_m, "range noise std [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(sensor_label, "observation sensorLabel");
}

int LaserParams::rayCount() const { return static_cast<int>(std::lround(aperture_deg / resolution_deg)) + (aperture_deg < 360 ? 1 : 0); }

void OdometryParams::loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section)
{
	requireKnownKeys(cfg, section, {"rate_hz", "sigma_xy_per_sqrt_m", "sigma_yaw_deg_per_sqrt_m", "scale_error", "yaw_bias_deg_per_m", "sensor_label"});
	LSM_LOAD_PARAM(rate_hz);
	LSM_LOAD_PARAM(sigma_xy_per_sqrt_m);
	LSM_LOAD_PARAM(sigma_yaw_deg_per_sqrt_m);
	LSM_LOAD_PARAM(scale_error);
	LSM_LOAD_PARAM(yaw_bias_deg_per_m);
	LSM_LOAD_PARAM(sensor_label);
	requirePositive(section, "rate_hz", rate_hz);
	requireInRange(section, "sigma_xy_per_sqrt_m", sigma_xy_per_sqrt_m, 0, 1);
	requireInRange(section, "sigma_yaw_deg_per_sqrt_m", sigma_yaw_deg_per_sqrt_m, 0, 30);
	requireInRange(section, "scale_error", scale_error, -0.5, 0.5);
	requireInRange(section, "yaw_bias_deg_per_m", yaw_bias_deg_per_m, -30, 30);
}

void OdometryParams::saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const
{
	MRPT_SAVE_CONFIG_VAR_COMMENT(rate_hz, "odometry rate [Hz]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(sigma_xy_per_sqrt_m, "translation error std after 1 m [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(sigma_yaw_deg_per_sqrt_m, "heading error std after 1 m [deg]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(scale_error, "relative distance error");
	MRPT_SAVE_CONFIG_VAR_COMMENT(yaw_bias_deg_per_m, "heading drift [deg/m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(sensor_label, "observation sensorLabel");
}

void GroundTruthParams::loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section)
{
	requireKnownKeys(cfg, section, {"cell_size_m", "robot_height_m", "clearance_margin_m", "max_step_m", "max_slope_deg", "obstacle_min_height_m",
									"drop_min_m", "visible_range_m", "disparity_every_n"});
	LSM_LOAD_PARAM(cell_size_m);
	LSM_LOAD_PARAM(robot_height_m);
	LSM_LOAD_PARAM(clearance_margin_m);
	LSM_LOAD_PARAM(max_step_m);
	LSM_LOAD_PARAM(max_slope_deg);
	LSM_LOAD_PARAM(obstacle_min_height_m);
	LSM_LOAD_PARAM(drop_min_m);
	LSM_LOAD_PARAM(visible_range_m);
	LSM_LOAD_PARAM(disparity_every_n);
	requireInRange(section, "cell_size_m", cell_size_m, 0.005, 1.0);
	requirePositive(section, "robot_height_m", robot_height_m);
	requireInRange(section, "clearance_margin_m", clearance_margin_m, 0, 2);
	requireInRange(section, "max_step_m", max_step_m, 0, 0.5);
	requireInRange(section, "max_slope_deg", max_slope_deg, 0, 60);
	requirePositive(section, "obstacle_min_height_m", obstacle_min_height_m);
	requirePositive(section, "drop_min_m", drop_min_m);
	requirePositive(section, "visible_range_m", visible_range_m);
	requireInRange(section, "disparity_every_n", disparity_every_n, 0, 1000000);
}

void GroundTruthParams::saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const
{
	MRPT_SAVE_CONFIG_VAR_COMMENT(cell_size_m, "ground-truth cell size [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(robot_height_m, "robot height [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(clearance_margin_m, "clearance above robot height [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(max_step_m, "largest traversable step [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(max_slope_deg, "steepest traversable slope [deg]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(obstacle_min_height_m, "ABOVE_GROUND threshold [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(drop_min_m, "BELOW_GROUND / drop-off threshold [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(visible_range_m, "visibility range limit [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(disparity_every_n, "every n-th stereo frame as a Middlebury scene in gt/disparity/ (0 = none)");
}

void SimParameters::load(const mrpt::config::CConfigFileBase& cfg)
{
	const std::vector<std::string> known = {"stereo", "laser", "odometry", "ground_truth", "simulation"};
	if (const std::string s = firstUnknownSection(cfg, known); !s.empty())
		throwConfigError(s, "*", "unknown section (known: stereo, laser, odometry, ground_truth, simulation)");
	stereo.loadFromConfigFile(cfg, "stereo");
	laser.loadFromConfigFile(cfg, "laser");
	odometry.loadFromConfigFile(cfg, "odometry");
	ground_truth.loadFromConfigFile(cfg, "ground_truth");
	const std::string section = "simulation";
	requireKnownKeys(cfg, section, {"start_time", "max_frames"});
	LSM_LOAD_PARAM(start_time);
	LSM_LOAD_PARAM(max_frames);
	requireInRange(section, "max_frames", max_frames, 0, 1e7);
}

void SimParameters::save(mrpt::config::CConfigFileBase& cfg) const
{
	stereo.saveToConfigFile(cfg, "stereo");
	laser.saveToConfigFile(cfg, "laser");
	odometry.saveToConfigFile(cfg, "odometry");
	ground_truth.saveToConfigFile(cfg, "ground_truth");
	// As text with microseconds: CConfigFileBase::write(double) keeps 7 digits (1.767226e+09).
	cfg.write("simulation", "start_time", mrpt::format("%.6f", start_time));
	cfg.write("simulation", "max_frames", max_frames);
}
}  // namespace lsm::sim
