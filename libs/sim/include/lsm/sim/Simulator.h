#pragma once
/** @file Simulator.h
 * lsm-sim's job: a scene + parameters -> an observations-only rawlog (STEREO, LIDAR, ODOMETRY,
 * time-ordered, external images) and the ground-truth folder of DESIGN §2.
 *
 * Output layout of run(out_dir):
 *   <out>/<scene>.rawlog, <out>/<scene>_Images/, <out>/sim.ini (the parameters used),
 *   <out>/gt/{labels.png, safety_map.yaml, slope_deg.png, height_cm.png, visible.png,
 *             first_visible_frame.png, safety_map.png, trajectory.tum, dropoffs.json}
 */
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "lsm/core/Params.h"
#include "lsm/sim/Scene.h"
#include "lsm/sim/SimParameters.h"

namespace lsm::sim
{
struct SimResult
{
	std::string rawlog, images_dir, gt_dir;
	int stereo_frames = 0, scans = 0, odometry = 0;
	int disparity_frames = 0;  //!< frames written as Middlebury scenes to gt_dir/disparity/ ([ground_truth] disparity_every_n)
	double seconds = 0;	 //!< wall time of the whole run
	double render_fps = 0;	//!< stereo frames per second of wall time
};

class Simulator
{
   public:
	/** Applies the scene's sensor overrides on top of `params` (throws naming a bad key). */
	Simulator(const Scene& scene, const SimParameters& params);

	/** Runs the whole route; progress lines go to `log` (nullptr = quiet). */
	SimResult run(const std::string& out_dir, std::ostream* log);

	const SimParameters& parameters() const { return p_; }

   private:
	const Scene& scene_;
	SimParameters p_;
};

/** Loads config/sim.ini-style parameters from a file (throws naming file, section and key),
 * with `overrides` written over the file's values first (a section the file lacks is an error). */
SimParameters loadSimParameters(const std::string& ini_file, const std::vector<ConfigOverride>& overrides = {});

}  // namespace lsm::sim
