#include "lsm/sim/Simulator.h"

#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/obs/CObservationStereoImages.h>
#include <mrpt/poses/CPose3DQuat.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <future>
#include <iomanip>
#include <ostream>

#include "lsm/core/FileUtils.h"
#include "lsm/core/Params.h"
#include "lsm/core/RawlogWriter.h"
#include "lsm/core/Trajectory.h"
#include "lsm/sim/DisparityTruth.h"
#include "lsm/sim/GroundTruth.h"
#include "lsm/sim/Route.h"
#include "lsm/sim/SensorSimulators.h"
#include "lsm/sim/StereoRenderer.h"

namespace fs = std::filesystem;
using mrpt::poses::CPose2D;
using mrpt::poses::CPose3D;

namespace lsm::sim
{
SimParameters loadSimParameters(const std::string& ini_file, const std::vector<ConfigOverride>& overrides)
{
	if (!fs::exists(ini_file)) throw std::runtime_error("parameter file '" + ini_file + "' does not exist");
	mrpt::config::CConfigFileMemory cfg(readIniText(ini_file));
	applyConfigOverrides(cfg, overrides, "parameter file '" + ini_file + "'");
	SimParameters p;
	try
	{
		p.load(cfg);
	}
	catch (const std::exception& e)
	{
		throw std::runtime_error(ini_file + ": " + e.what());
	}
	return p;
}

Simulator::Simulator(const Scene& scene, const SimParameters& params) : scene_(scene), p_(params)
{
	if (scene.sensor_overrides.empty()) return;
	mrpt::config::CConfigFileMemory saved;
	p_.save(saved);
	// Re-parse the saved text: in memory, MRPT keeps the padded names written by
	// MRPT_SAVE_CONFIG_VAR_COMMENT ("width      ") as the keys; only the text form trims them.
	mrpt::config::CConfigFileMemory cfg(saved.getContent());
	for (const auto& [sec, kv] : scene.sensor_overrides)
		for (const auto& [k, v] : kv) cfg.write(sec, k, v);
	try
	{
		p_.load(cfg);
	}
	catch (const std::exception& e)
	{
		throw std::runtime_error(scene.file + ": key 'sensors': " + e.what());
	}
}

namespace
{
enum class Ev
{
	Odometry = 0,
	Laser = 1,
	Stereo = 2
};
struct Event
{
	double t;
	Ev kind;
	int index;
};

std::vector<Event> schedule(double duration, const SimParameters& p)
{
	std::vector<Event> ev;
	const int nStereo = std::max(1, static_cast<int>(std::floor(duration * p.stereo.rate_hz + 1e-9)) + 1);
	const int n = p.max_frames > 0 ? std::min(nStereo, p.max_frames) : nStereo;
	const double end = (n - 1) / p.stereo.rate_hz;
	for (int i = 0; i < n; ++i) ev.push_back({i / p.stereo.rate_hz, Ev::Stereo, i});
	for (int i = 0; i / p.laser.rate_hz <= end + 1e-9; ++i) ev.push_back({i / p.laser.rate_hz, Ev::Laser, i});
	for (int i = 0; i / p.odometry.rate_hz <= end + 1e-9; ++i) ev.push_back({i / p.odometry.rate_hz, Ev::Odometry, i});
	std::stable_sort(ev.begin(), ev.end(), [](const Event& a, const Event& b) { return a.t < b.t || (a.t == b.t && a.kind < b.kind); });
	return ev;
}

mrpt::math::TTwist2D localVelocity(const Route& route, double t)
{
	const double dt = 0.02;
	const CPose2D a = route.poseAt(t - dt / 2), b = route.poseAt(t + dt / 2);
	const CPose2D inc = b - a;
	return {inc.x() / dt, inc.y() / dt, inc.phi() / dt};
}
}  // namespace

SimResult Simulator::run(const std::string& out_dir, std::ostream* log)
{
	const auto wall0 = std::chrono::steady_clock::now();
	ensureWritableDirectory(out_dir);
	SimResult res;
	res.rawlog = (fs::path(out_dir) / (scene_.name + ".rawlog")).string();
	res.gt_dir = (fs::path(out_dir) / "gt").string();
	ensureWritableDirectory(res.gt_dir);
	{
		mrpt::config::CConfigFileMemory used;
		p_.save(used);
		writeTextFileAtomically((fs::path(out_dir) / "sim.ini").string(), "# Parameters lsm-sim used for scene '" + scene_.name + "'\n" + used.getContent());
	}
	const SceneIndex index(scene_);
	const Route route(scene_.route);
	const StereoRenderer renderer(index, p_.stereo);
	const LaserSimulator laser(index, p_.laser);
	OdometrySimulator odo(p_.odometry, scene_.seed * 977ull + 3);
	GroundTruthBuilder gt(index, p_.ground_truth, scene_.extent);
	gt.computeLabels(route.poseAt(0));

	const auto& sp = p_.stereo;
	const CPose3D T_robot_rig = cameraPoseOnRobot(sp.x_m, sp.y_m, sp.z_m, 0.0, sp.pitch_down_deg * M_PI / 180);
	const CPose3D T_robot_left = T_robot_rig + CPose3D(-sp.baseline_m / 2, 0, 0, 0, 0, 0);
	const CPose3D T_left_right(sp.baseline_m, 0, 0, 0, 0, 0);
	const auto cam = renderer.camera();
	const std::string ext = sp.jpeg_quality > 0 ? ".jpg" : ".png";

	RawlogWriter writer(res.rawlog);
	res.images_dir = writer.imagesDir();
	const auto events = schedule(route.duration(), p_);
	const int nFrames = static_cast<int>(std::count_if(events.begin(), events.end(), [](const Event& e) { return e.kind == Ev::Stereo; }));
	TimedPoses truth;
	std::future<void> pendingWrite;
	auto stamp = [&](double t) { return mrpt::Clock::fromDouble(p_.start_time + t); };
	for (const auto& e : events)
	{
		const CPose2D pose2 = route.poseAt(e.t);
		if (e.kind == Ev::Odometry)
		{
			odo.update(pose2);
			writer.write(*odo.observation(stamp(e.t), localVelocity(route, e.t)));
			++res.odometry;
			continue;
		}
		if (e.kind == Ev::Laser)
		{
			writer.write(*laser.scan(pose2, stamp(e.t), scene_.seed * 1315423911ull + e.index));
			++res.scans;
			continue;
		}
		const CPose3D T_map_robot(pose2.x(), pose2.y(), 0, pose2.phi(), 0, 0);
		const CPose3D T_map_left = T_map_robot + T_robot_left, T_map_right = T_map_left + T_left_right;
		const RenderOutput left = renderer.render(T_map_left), right = renderer.render(T_map_right);
		const double exposure = 1.0 + scene_.exposure_amplitude * std::sin(2 * M_PI * e.t / scene_.exposure_period_s);
		const uint64_t seed = (static_cast<uint64_t>(scene_.seed) << 32) + static_cast<uint64_t>(e.index) * 2;
		cv::Mat imL = renderer.develop(left.radiance, exposure, 0.0, seed);
		cv::Mat imR = renderer.develop(right.radiance, exposure * sp.right_gain, sp.right_bias, seed + 1);
		gt.addView(left.points_map, Eigen::Vector3d(T_map_left.x(), T_map_left.y(), T_map_left.z()), e.index);

		auto obs = mrpt::obs::CObservationStereoImages::Create();
		obs->sensorLabel = sp.sensor_label;
		obs->timestamp = stamp(e.t);
		obs->leftCamera = cam;
		obs->rightCamera = cam;
		obs->cameraPose = mrpt::poses::CPose3DQuat(T_robot_left);
		obs->rightCameraPose = mrpt::poses::CPose3DQuat(T_left_right);
		obs->hasImageRight = true;
		char base[64];
		std::snprintf(base, sizeof(base), "%s_%06d", sp.sensor_label.c_str(), e.index);
		if (pendingWrite.valid()) pendingWrite.get();
		const int every = p_.ground_truth.disparity_every_n;
		if (every > 0 && e.index % every == 0)
		{
			writeMiddleburyScene((fs::path(res.gt_dir) / "disparity" / base).string(), imL, imR,
								 disparityTruth(left.depth_z, right.depth_z, cam.fx(), sp.baseline_m));
			writeRigFile((fs::path(res.gt_dir) / "disparity" / base / "rig.txt").string(), cam.fx(), cam.fy(), cam.cx(), cam.cy(), sp.baseline_m, T_robot_left);
			++res.disparity_frames;
		}
		const std::string dir = res.images_dir;
		const int q = sp.jpeg_quality;
		obs->imageLeft.setExternalStorage(std::string(base) + "_left" + ext);
		obs->imageRight.setExternalStorage(std::string(base) + "_right" + ext);
		pendingWrite = std::async(std::launch::async, [imL, imR, dir, q, b = std::string(base), ext]() {
			mrpt::img::CImage tmp;
			RawlogWriter::saveExternalImage(imL, dir, b + "_left" + ext, q, tmp);
			RawlogWriter::saveExternalImage(imR, dir, b + "_right" + ext, q, tmp);
		});
		writer.write(*obs);
		truth.push_back({p_.start_time + e.t, T_map_robot});
		++res.stereo_frames;
		if (log && (res.stereo_frames % 25 == 0 || res.stereo_frames == nFrames))
		{
			const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
			const double fps = res.stereo_frames / std::max(el, 1e-9);
			*log << "  frame " << res.stereo_frames << "/" << nFrames << "  " << std::fixed << std::setprecision(1) << fps << " frames/s  ETA "
				 << std::setprecision(0) << (nFrames - res.stereo_frames) / std::max(fps, 1e-9) << " s" << std::endl;
		}
	}
	if (pendingWrite.valid()) pendingWrite.get();
	writer.close();

	SafetyMapData m = gt.map();
	writeSafetyMap(res.gt_dir, m);
	writeSafetyMapPng((fs::path(res.gt_dir) / "safety_map.png").string(), m);
	writeTum((fs::path(res.gt_dir) / "trajectory.tum").string(), truth);
	writeDropOffs((fs::path(res.gt_dir) / "dropoffs.json").string(), gt.dropOffs());
	res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
	res.render_fps = res.stereo_frames / std::max(res.seconds, 1e-9);
	return res;
}
}  // namespace lsm::sim
