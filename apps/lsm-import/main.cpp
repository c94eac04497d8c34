// lsm-import: folders of rectified stereo pairs + calibration (KITTI, Middlebury, ROS/OpenCV YAML) -> MRPT rawlog.
#include <mrpt/3rdparty/tclap/CmdLine.h>

#include <array>
#include <iostream>
#include <memory>

#include "lsm/core/CommandLine.h"
#include "lsm/core/ErrorText.h"
#include "lsm/core/FileUtils.h"
#include "lsm/importer/ImportApp.h"

int main(int argc, char** argv)
{
	try
	{
		TCLAP::CmdLine cmd("lsm-import: rectified stereo image pairs + calibration -> MRPT rawlog (CObservationStereoImages, images in <name>_Images/)", ' ', LSM_VERSION);
		TCLAP::ValueArg<std::string> left("l", "left", "folder of left images (or one left image)", true, "", "PATH", cmd);
		TCLAP::ValueArg<std::string> right("r", "right", "folder of right images, same file names (or one right image)", true, "", "PATH", cmd);
		TCLAP::ValueArg<std::string> calib("k", "calib", "calibration: KITTI calib_cam_to_cam.txt / calib.txt, Middlebury calib.txt, or the left camera_info YAML", true, "", "FILE", cmd);
		TCLAP::ValueArg<std::string> calibR("", "calib-right", "the right camera_info YAML (ROS/OpenCV format)", false, "", "FILE", cmd);
		TCLAP::ValueArg<std::string> out("o", "out", "rawlog to write (.rawlog)", true, "", "FILE", cmd);
		TCLAP::ValueArg<std::string> config("c", "config", "configuration with an [import] section (default: config/import.ini of the source tree)", false, lsm::shippedFile(LSM_DEFAULT_IMPORT_INI, "config/import.ini"), "FILE", cmd);
		TCLAP::ValueArg<std::string> times("t", "times", "timestamps file, one time [s] per pair (KITTI times.txt)", false, "", "FILE", cmd);
		TCLAP::ValueArg<std::string> poses("p", "poses", "pose file (TUM or KITTI poses) -> <out stem>.tum beside the rawlog", false, "", "FILE", cmd);
		std::vector<std::pair<std::string, std::unique_ptr<TCLAP::ValueArg<std::string>>>> keys;  // [import] key, flag
		for (const auto& [flag, key, help, type] : std::vector<std::array<std::string, 4>>{
				 {"fps", "fps", "frame rate without --times [Hz]", "HZ"}, {"label", "sensor_label", "sensorLabel of the observations", "LABEL"},
				 {"format", "calib_format", "auto | kitti | middlebury | ros", "FORMAT"}, {"kitti-cam", "kitti_left_cam", "KITTI left camera: 0 (grey) or 2 (colour)", "0|2"},
				 {"cam-x", "camera_x_m", "left camera x on the robot (forward) [m]", "M"}, {"cam-y", "camera_y_m", "left camera y on the robot (left) [m]", "M"},
				 {"cam-z", "camera_z_m", "left camera height on the robot [m]", "M"}, {"cam-pitch-deg", "camera_pitch_down_deg", "camera downward pitch [deg]", "DEG"},
				 {"cam-yaw-deg", "camera_yaw_deg", "camera yaw on the robot [deg]", "DEG"}, {"cam-roll-deg", "camera_roll_deg", "camera roll [deg]", "DEG"},
				 {"start-time", "start_time", "UNIX time added to relative times [s]", "S"}, {"poses-format", "poses_format", "auto | tum | kitti", "FORMAT"}})
			keys.emplace_back(key, std::make_unique<TCLAP::ValueArg<std::string>>("", flag, help + " ([import] " + key + ")", false, "", type, cmd));
		TCLAP::SwitchArg quiet("q", "quiet", "no progress lines", cmd);
		if (const int rc = lsm::parseCommandLine(cmd, argc, argv, std::cerr); rc >= 0) return rc;  // --help, --version or a usage error (printed)
		lsm::importer::ImportOptions opt{left.getValue(), right.getValue(), calib.getValue(), calibR.getValue(), out.getValue(), config.getValue(),
										 times.getValue(), poses.getValue(), {}, quiet.getValue()};
		for (const auto& [key, arg] : keys)
			if (arg->isSet()) opt.overrides.emplace_back(key, arg->getValue());
		return lsm::importer::runImportApp(opt, std::cout);
	}
	catch (const std::exception& e)
	{
		std::cerr << "lsm-import: error: " << lsm::errorText(e) << std::endl;
		return 1;
	}
}
