#pragma once
/** @file SimApp.h  The lsm-sim application logic behind its thin main. */
#include <iosfwd>
#include <string>
#include <vector>

namespace lsm::sim
{
struct SimAppOptions
{
	std::string scene_file, config_file, out_dir;
	int max_frames = 0;	 //!< 0 = whole route
	bool quiet = false;
	/** --set SECTION/KEY=VALUE texts, in order: applied over the config file and over the
	 * scene's own sensor overrides (the command line has the last word). */
	std::vector<std::string> overrides;
};

/** Loads scene and parameters, simulates, prints what it read and where it wrote.
 * Returns the process exit code; throws std::runtime_error on bad input. */
int runSimApp(const SimAppOptions& opt, std::ostream& out);

}  // namespace lsm::sim
