#pragma once
/** @file SimParameters.h
 * Every sensor and ground-truth parameter of lsm-sim, one section each of config/sim.ini; a scene
 * may override any key under `sensors: {section: {key: value}}`. Field name = .ini key.
 */
#include <mrpt/config/CLoadableOptions.h>

#include <string>

namespace lsm::sim
{
/** [stereo]: a rectified, calibrated stereo pair (left camera is the reference). */
struct StereoParams : mrpt::config::CLoadableOptions
{
	int width = 640;  //!< [px]
	int height = 480;  //!< [px]
	double hfov_deg = 60.0;	 //!< horizontal field of view [deg], (10, 150)
	double baseline_m = 0.12;  //!< [m], > 0
	double x_m = 0.10;	//!< stereo rig centre on the robot: forward [m]
	double y_m = 0.0;  //!< left [m]
	double z_m = 1.2;  //!< height above the floor [m]
	double pitch_down_deg = 20.0;  //!< [deg], [-45, 80]
	double rate_hz = 15.0;	//!< frame rate [Hz]
	double noise_sigma = 2.0;  //!< Gaussian image noise [grey levels]
	double right_gain = 1.04;  //!< right image = left-style exposure * gain + bias
	double right_bias = -3.0;  //!< [grey levels]
	int jpeg_quality = 0;  //!< 0 = lossless PNG files; 1..100 = JPEG at that quality
	bool antialias = true;	//!< adaptive 4x supersampling of edge pixels
	double max_range_m = 80.0;	//!< rays beyond hit the sky [m]
	std::string sensor_label = "STEREO";

	void loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section) override;
	void saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const override;
	/** Focal length in pixels from the field of view. */
	double focalPx() const;
};

/** [laser]: a horizontal 2D scanner. */
struct LaserParams : mrpt::config::CLoadableOptions
{
	double rate_hz = 10.0;
	double aperture_deg = 180.0;  //!< (0, 360]
	double resolution_deg = 0.5;  //!< angular step
	double max_range_m = 30.0;
	double x_m = 0.25;	//!< on the robot [m]
	double z_m = 0.4;  //!< height [m]
	double range_sigma_m = 0.01;  //!< Gaussian range noise [m]
	std::string sensor_label = "LIDAR";

	void loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section) override;
	void saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const override;
	int rayCount() const;
};

/** [odometry]: wheel odometry with drift (per-step errors scale with the distance driven). */
struct OdometryParams : mrpt::config::CLoadableOptions
{
	double rate_hz = 20.0;
	double sigma_xy_per_sqrt_m = 0.01;	//!< std of translation error after 1 m [m]
	double sigma_yaw_deg_per_sqrt_m = 0.5;	//!< std of heading error after 1 m [deg]
	double scale_error = 0.01;	//!< systematic relative distance error (wheel radius)
	double yaw_bias_deg_per_m = 0.2;  //!< systematic heading drift [deg per m]
	std::string sensor_label = "ODOMETRY";

	void loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section) override;
	void saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const override;
};

/** [ground_truth]: the label rules' thresholds (README "Ground-truth labels"). */
struct GroundTruthParams : mrpt::config::CLoadableOptions
{
	double cell_size_m = 0.05;
	double robot_height_m = 1.4;  //!< nothing solid may be below this above GROUND
	double clearance_margin_m = 0.1;
	double max_step_m = 0.03;  //!< largest height step the robot drives over
	double max_slope_deg = 10.0;  //!< steepest traversable incline
	double obstacle_min_height_m = 0.10;  //!< ABOVE_GROUND starts this far above the reachable surface
	double drop_min_m = 0.10;  //!< a drop deeper than this makes BELOW_GROUND / DROP_OFF_EDGE
	double visible_range_m = 10.0;	//!< cells seen beyond this range do not count as visible
	int disparity_every_n = 0;	//!< every n-th stereo frame also as a Middlebury scene in gt/disparity/ (0 = none)

	void loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section) override;
	void saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const override;
};

/** All sections together; `start_time` of [simulation] is the UNIX time of the first frame. */
struct SimParameters
{
	StereoParams stereo;
	LaserParams laser;
	OdometryParams odometry;
	GroundTruthParams ground_truth;
	double start_time = 1767225600.0;  //!< 2026-01-01T00:00:00Z
	int max_frames = 0;	 //!< 0 = the whole route

	/** Loads every section, rejecting unknown sections' keys; throws ConfigError naming them. */
	void load(const mrpt::config::CConfigFileBase& cfg);
	void save(mrpt::config::CConfigFileBase& cfg) const;
};

}  // namespace lsm::sim
