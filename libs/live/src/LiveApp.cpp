#include "lsm/live/LiveApp.h"

#include <csignal>
#include <ostream>

namespace lsm::live
{
namespace
{
std::atomic<bool> g_stop{false};
extern "C" void onSignal(int) { g_stop = true; }
}  // namespace

int runLiveApp(const LiveOptions& opt, std::ostream& out, std::ostream& err, LiveRunner::FrameView view)
{
	LiveRunner runner(opt.config, opt.overrides);
	runner.setOutputDir(opt.out_dir);
	runner.setRecordPath(opt.record);
	runner.setLog(&out, &err);
	if (view) runner.setFrameView(std::move(view));
	out << "lsm-live: config " << opt.config << ", sensors:";
	for (const auto& s : runner.sensorSections()) out << " [" << s << "] " << runner.config().read_string(s, "driver", "");
	out << std::endl;
	g_stop = false;
	std::signal(SIGINT, onSignal);
	std::signal(SIGTERM, onSignal);
	const LiveStats st = runner.run(g_stop, opt.duration_s);
	std::signal(SIGINT, SIG_DFL);
	std::signal(SIGTERM, SIG_DFL);
	if (g_stop) out << "lsm-live: stopped by a signal; outputs written\n";
	(void)st;
	return 0;
}

}  // namespace lsm::live
