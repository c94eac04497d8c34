#pragma once
/** @file ImportApp.h
 * lsm-import's logic behind its thin main: folders (or single files) of rectified stereo pairs
 * plus a calibration file -> an observations-only MRPT rawlog of CObservationStereoImages with
 * the images stored externally in `<rawlog stem>_Images/` (copied byte for byte), and, with a
 * pose file, the robot trajectory as `<rawlog stem>.tum` beside it (TUM, T_map_robot; use it
 * with lsm-build's `[pose] mode = file`, `trajectory_file = ...`).
 *
 * Every input is checked before anything is written: pairs matched by file name (or by order
 * when the two folders share no name), images that decode and have one size equal to the
 * calibration's, one timestamp and one pose per pair. Errors name the file.
 */
#include <mrpt/config/CLoadableOptions.h>

#include <iosfwd>
#include <string>
#include <vector>

namespace lsm::importer
{
/** [import] section (config/import.ini); field name = .ini key. */
struct ImportParameters : mrpt::config::CLoadableOptions
{
	std::string sensor_label = "STEREO";  //!< sensorLabel of the observations
	std::string calib_format = "auto";	//!< auto | kitti | middlebury | ros
	int kitti_left_cam = 0;	 //!< KITTI: left camera index, 0 (grey pair 0/1) or 2 (colour pair 2/3)
	double fps = 10;  //!< frame rate when no timestamps file is given [Hz]
	double start_time = 1767225600;	 //!< UNIX time [s] added to relative times (< 1e8 s)
	double camera_x_m = 0, camera_y_m = 0, camera_z_m = 1.2;  //!< left camera on the robot (x fwd, y left, z up) [m]
	double camera_yaw_deg = 0, camera_pitch_down_deg = 0, camera_roll_deg = 0;	//!< its orientation [deg]
	std::string poses_format = "auto";	//!< auto | tum | kitti (pose file)

	void loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section) override;
	void saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const override;
};

struct ImportOptions
{
	std::string left, right;  //!< folders of left / right images, or two image files
	std::string calib, calib_right;	 //!< calibration file (and the right camera_info for ros)
	std::string out;  //!< the rawlog to write
	std::string config;	 //!< .ini with an [import] section (may be empty)
	std::string times;	//!< optional timestamps file (KITTI times.txt: one time [s] a line)
	std::string poses;	//!< optional pose file (TUM or KITTI poses)
	std::vector<std::pair<std::string, std::string>> overrides;	 //!< [import] keys set by flags
	bool quiet = false;
};

/** One stereo pair found on disk. */
struct ImagePair
{
	std::string left, right;
};

/** Pairs of `left` and `right` (folders or files); throws naming the unmatched file. */
std::vector<ImagePair> findImagePairs(const std::string& left, const std::string& right);

/** Runs the import; returns 0. Throws std::runtime_error naming the file, key or frame at fault
 * (nothing is written then). */
int runImportApp(const ImportOptions& opt, std::ostream& out);

}  // namespace lsm::importer
