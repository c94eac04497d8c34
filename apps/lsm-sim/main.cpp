// lsm-sim: scene file -> simulated stereo + laser + odometry rawlog and ground truth.
#include <mrpt/3rdparty/tclap/CmdLine.h>

#include <iostream>

#include "lsm/core/CommandLine.h"
#include "lsm/core/ErrorText.h"
#include "lsm/core/FileUtils.h"
#include "lsm/registerAllClasses.h"
#include "lsm/sim/SimApp.h"

int main(int argc, char** argv)
{
	try
	{
		lsm::registerAllClasses();
		TCLAP::CmdLine cmd("lsm-sim: renders a scene into an MRPT rawlog (STEREO, LIDAR, ODOMETRY) plus ground truth", ' ', LSM_VERSION);
		TCLAP::ValueArg<std::string> scene("s", "scene", "scene YAML file (see config/scenes/README.md)", true, "", "FILE", cmd);
		TCLAP::ValueArg<std::string> config("c", "config", "sensor parameters (.ini; default: config/sim.ini of the source tree)", false, lsm::shippedFile(LSM_DEFAULT_SIM_INI, "config/sim.ini"), "FILE", cmd);
		TCLAP::ValueArg<std::string> out("o", "out", "output folder", true, "", "DIR", cmd);
		TCLAP::ValueArg<int> frames("n", "frames", "stop after N stereo frames (0 = whole route)", false, 0, "N", cmd);
		TCLAP::MultiArg<std::string> set("", "set", "override a sensor parameter: SECTION/KEY=VALUE, e.g. stereo/width=1280 (repeatable; the section must be in the config; wins over the scene's sensors block)", false, "S/K=V", cmd);
		TCLAP::SwitchArg quiet("q", "quiet", "no progress output", cmd);
		if (const int rc = lsm::parseCommandLine(cmd, argc, argv, std::cerr); rc >= 0) return rc;  // --help, --version or a usage error (printed)
		return lsm::sim::runSimApp({scene.getValue(), config.getValue(), out.getValue(), frames.getValue(), quiet.getValue(), set.getValue()}, std::cout);
	}
	catch (const std::exception& e)
	{
		std::cerr << "lsm-sim: error: " << lsm::errorText(e) << std::endl;
		return 1;
	}
}
