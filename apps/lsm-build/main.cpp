// lsm-build: rawlog + config -> local safety map, 3D model, timings, optional evaluation.
#include <mrpt/3rdparty/tclap/CmdLine.h>

#include <iostream>

#include "lsm/core/Allocator.h"
#include "lsm/core/CommandLine.h"
#include "lsm/core/ErrorText.h"
#include "lsm/core/FileUtils.h"
#include "lsm/pipeline/BuildApp.h"
#include "lsm/registerAllClasses.h"

int main(int argc, char** argv)
{
	try
	{
		lsm::retainFreedMemory();  // per-frame buffers are reused, not faulted in again (Allocator.h)
		lsm::registerAllClasses();
		TCLAP::CmdLine cmd("lsm-build: builds the local safety map of a rawlog (stereo + laser + odometry)", ' ', LSM_VERSION);
		TCLAP::ValueArg<std::string> rawlog("r", "rawlog", "input rawlog (images in <name>_Images/ beside it)", true, "", "FILE", cmd);
		TCLAP::ValueArg<std::string> config("c", "config", "pipeline configuration (.ini; default: config/build-cs.ini of the source tree)", false, lsm::shippedFile(LSM_DEFAULT_BUILD_INI, "config/build-cs.ini"), "FILE", cmd);
		TCLAP::ValueArg<std::string> out("o", "out", "output folder", true, "", "DIR", cmd);
		TCLAP::ValueArg<std::string> gt("g", "gt", "ground-truth folder (lsm-sim's gt/): prints Table II", false, "", "DIR", cmd);
		TCLAP::ValueArg<std::string> frames("f", "frames", "stereo frames A:B to process (B exclusive)", false, "", "A:B", cmd);
		TCLAP::ValueArg<std::string> method("m", "method", "method (overrides [build] method): cs | ss | md | cs+md | ss+md", false, "", "NAME", cmd);
		TCLAP::MultiArg<std::string> set("s", "set", "override a config value: SECTION/KEY=VALUE (repeatable; the section must be in the config)", false, "S/K=V", cmd);
		TCLAP::SwitchArg overlays("", "overlays", "write per-frame label overlays into <out>/overlays/", cmd);
		TCLAP::SwitchArg quiet("q", "quiet", "no progress lines", cmd);
		if (const int rc = lsm::parseCommandLine(cmd, argc, argv, std::cerr); rc >= 0) return rc;  // --help, --version or a usage error (printed)
		lsm::pipeline::BuildOptions opt{rawlog.getValue(), config.getValue(), out.getValue(), gt.getValue(), frames.getValue(), method.getValue(),
										overlays.getValue(), quiet.getValue(), {}};
		for (const auto& s : set.getValue()) opt.overrides.push_back(lsm::parseConfigOverride(s));
		return lsm::pipeline::runBuildApp(opt, std::cout, std::cerr);
	}
	catch (const std::exception& e)
	{
		std::cerr << "lsm-build: error: " << lsm::errorText(e) << std::endl;
		return 1;
	}
}
