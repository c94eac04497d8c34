#pragma once
/** @file BuildApp.h
 * lsm-build's logic behind its thin main: rawlog + config -> the DESIGN §2 map folder, progress,
 * report.json, and (with a ground-truth folder) the 2008 paper's Table II.
 */
#include <iosfwd>
#include <string>
#include <vector>

#include "lsm/core/Params.h"

namespace lsm::pipeline
{
struct BuildOptions
{
	std::string rawlog, config, out_dir;
	std::string gt_dir;	 //!< optional ground truth (lsm-sim's gt/ folder)
	std::string frames;	 //!< "A:B" (B exclusive, either may be empty), overrides [build]
	std::string method;	 //!< overrides [build] method when not empty
	bool overlays = false;
	bool quiet = false;
	/** --set SECTION/KEY=VALUE, applied in order after the config is read (then --frames and
	 * --method); each section must exist in the config, keys are checked by their sections. */
	std::vector<ConfigOverride> overrides;
};

/** Parses "A:B" into first and last (exclusive, -1 = end); throws std::invalid_argument naming
 * the flag for anything else. */
void parseFrameRange(const std::string& text, int& first, int& last);

/** Runs the build. Returns the exit code: 0 on success (also for a truncated rawlog, which is
 * reported), 1 when a frame had bad input (outputs up to that frame are still written). Throws
 * std::runtime_error for bad files, options or configuration (nothing written). */
int runBuildApp(const BuildOptions& opt, std::ostream& out, std::ostream& err);

}  // namespace lsm::pipeline
