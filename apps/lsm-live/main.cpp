// lsm-live: sensors through MRPT hwdrivers ([SENSOR] sections as in rawlog-grabber) -> safety map in real time.
#include <mrpt/3rdparty/tclap/CmdLine.h>

#include <cstdlib>
#include <iostream>
#include <memory>
#include <sstream>

#include "lsm/core/Allocator.h"
#include "lsm/core/CommandLine.h"
#include "lsm/core/ErrorText.h"
#include "lsm/core/Params.h"
#include "LiveView.h"
#include "lsm/live/LiveApp.h"
#include "lsm/live/register.h"
#include "lsm/registerAllClasses.h"

int main(int argc, char** argv)
{
	try
	{
		lsm::retainFreedMemory();  // per-frame buffers are reused, not faulted in again (Allocator.h)
		lsm::registerAllClasses();
		lsm::registerAllClasses_lsm_live();
		TCLAP::CmdLine cmd("lsm-live: live local safety map from stereo + laser + odometry through MRPT hardware drivers (Ctrl+C stops and saves)", ' ', LSM_VERSION);
		TCLAP::ValueArg<std::string> config("c", "config", "live configuration: [SENSOR] sections + [live] (e.g. config/live-stereo-laser.ini)", true, "", "FILE", cmd);
		TCLAP::ValueArg<std::string> out("o", "out", "output folder (the map files of lsm-build, written every [live] save_every_s and at the end)", true, "", "DIR", cmd);
		TCLAP::ValueArg<std::string> record("", "record", "also record every received observation to this rawlog", false, "", "FILE", cmd);
		TCLAP::ValueArg<double> duration("d", "duration", "stop after this many seconds (0 = until Ctrl+C or the sensors end)", false, 0, "S", cmd);
		TCLAP::MultiArg<std::string> set("s", "set", "override a key: SECTION/KEY=VALUE (or SECTION.KEY=VALUE; repeatable)", false, "S/K=V", cmd);
		TCLAP::SwitchArg headless("", "headless", "no window", cmd);
		if (const int rc = lsm::parseCommandLine(cmd, argc, argv, std::cerr); rc >= 0) return rc;  // --help, --version or a usage error (printed)
		if (!(duration.getValue() >= 0))
		{
			std::ostringstream msg;
			msg << "--duration " << duration.getValue() << ": must be >= 0 (0 = until Ctrl+C or the sensors end)";
			throw std::invalid_argument(msg.str());
		}
		lsm::live::LiveOptions opt{config.getValue(), out.getValue(), record.getValue(), duration.getValue(), {}};
		for (const auto& s : set.getValue()) opt.overrides.push_back(lsm::parseConfigOverride(s));
		std::unique_ptr<lsm::live::LiveView> view;
		bool show = !headless.getValue();
		if (show && !std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY"))
		{
			// wxWidgets would print GTK errors and wait seconds for a display that is not there.
			std::cout << "lsm-live: no DISPLAY: running headless (--headless says so explicitly)" << std::endl;
			show = false;
		}
		if (show) view = std::make_unique<lsm::live::LiveView>();
		lsm::live::LiveRunner::FrameView cb;
		if (view) cb = [&](const auto& mb, const auto& obs, const auto& pose) { view->update(mb, obs, pose); };
		return lsm::live::runLiveApp(opt, std::cout, std::cerr, cb);
	}
	catch (const std::exception& e)
	{
		std::cerr << "lsm-live: error: " << lsm::errorText(e) << std::endl;
		return 1;
	}
}
