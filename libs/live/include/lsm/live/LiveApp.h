#pragma once
/** @file LiveApp.h
 * lsm-live's logic behind its thin main: LiveRunner with SIGINT/SIGTERM handling (a signal stops
 * the run cleanly: sensors stopped, the last frames processed, the outputs written), --duration,
 * --record, and an optional live view (given by the app, which owns the window).
 */
#include <iosfwd>
#include <string>

#include "lsm/live/LiveRunner.h"

namespace lsm::live
{
struct LiveOptions
{
	std::string config;	 //!< the live .ini (sensors + [live] + pipeline)
	std::string out_dir;  //!< DESIGN §2 outputs (written periodically and at the end)
	std::string record;	 //!< optional rawlog recording every received observation
	double duration_s = 0;	//!< 0 = until a signal or every sensor has ended
	std::vector<ConfigOverride> overrides;	//!< --set SECTION/KEY=VALUE, in order
};

/** Runs; returns 0 on success. Throws naming file, section or key for bad configuration. */
int runLiveApp(const LiveOptions& opt, std::ostream& out, std::ostream& err, LiveRunner::FrameView view = {});

}  // namespace lsm::live
