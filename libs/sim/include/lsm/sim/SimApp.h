#pragma once
/** @file SimApp.h  The lsm-sim application logic behind its thin main. */
#include <iosfwd>
#include <string>

namespace lsm::sim
{
struct SimAppOptions
{
	std::string scene_file, config_file, out_dir;
	int max_frames = 0;	 //!< 0 = whole route
	bool quiet = false;
};

/** Loads scene and parameters, simulates, prints what it read and where it wrote.
 * Returns the process exit code; throws std::runtime_error on bad input. */
int runSimApp(const SimAppOptions& opt, std::ostream& out);

}  // namespace lsm::sim
