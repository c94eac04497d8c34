#include "lsm/sim/SimApp.h"

#include <iomanip>
#include <ostream>

#include "lsm/sim/Route.h"
#include "lsm/sim/Scene.h"
#include "lsm/sim/Simulator.h"

namespace lsm::sim
{
int runSimApp(const SimAppOptions& opt, std::ostream& out)
{
	std::vector<ConfigOverride> overrides;
	for (const auto& o : opt.overrides) overrides.push_back(parseConfigOverride(o));
	Scene scene = loadScene(opt.scene_file);
	SimParameters params = loadSimParameters(opt.config_file, overrides);
	const bool scene_overrides = !scene.sensor_overrides.empty();
	// The scene's sensor overrides are applied over `params` by the Simulator; the command line's
	// go in after them, so they win over the scene's too.
	for (const auto& o : overrides) scene.sensor_overrides[lowerAscii(o.section)][o.key] = o.value;
	if (opt.max_frames < 0) throw std::runtime_error("--frames must be >= 0");
	if (opt.max_frames > 0) params.max_frames = opt.max_frames;
	const Route route(scene.route);
	out << "lsm-sim: scene '" << scene.name << "' from " << opt.scene_file << ": " << scene.solids.size() << " solids, route "
		<< std::fixed << std::setprecision(1) << route.length() << " m in " << route.duration() << " s\n"
		<< "lsm-sim: sensors from " << opt.config_file << (scene_overrides ? " (with the scene's overrides)" : "") << "\n";
	for (const auto& o : overrides) out << "lsm-sim: --set " << o.text() << "\n";
	Simulator sim(scene, params);
	const SimResult r = sim.run(opt.out_dir, opt.quiet ? nullptr : &out);
	out << "lsm-sim: " << r.stereo_frames << " stereo frames, " << r.scans << " laser scans, " << r.odometry << " odometry readings in "
		<< std::setprecision(1) << r.seconds << " s (" << r.render_fps << " frames/s)\n"
		<< "lsm-sim: rawlog       " << r.rawlog << "\n"
		<< "lsm-sim: images       " << r.images_dir << "\n"
		<< "lsm-sim: ground truth " << r.gt_dir << " (labels.png, safety_map.yaml, safety_map.png, visible.png, trajectory.tum, dropoffs.json)\n";
	if (r.disparity_frames > 0)
		out << "lsm-sim: disparity    " << r.gt_dir << "/disparity (" << r.disparity_frames
			<< " frames as Middlebury scenes: lsm-eval disparity --middlebury " << r.gt_dir << "/disparity --method sgbm)\n";
	return 0;
}
}  // namespace lsm::sim
