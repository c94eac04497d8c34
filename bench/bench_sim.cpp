// Google Benchmark: lsm-sim per-stage speed on the shipped `ramp` scene at the default 640x480.
// Run: build/bin/bench_sim   (Release build; the target is >= 10 stereo frames/s on 2 cores)
#include <benchmark/benchmark.h>
#include <mrpt/config/CConfigFile.h>

#include "lsm/core/Trajectory.h"
#include "lsm/sim/GroundTruth.h"
#include "lsm/sim/Route.h"
#include "lsm/sim/Scene.h"
#include "lsm/sim/SensorSimulators.h"
#include "lsm/sim/Simulator.h"
#include "lsm/sim/StereoRenderer.h"

namespace
{
struct Fixture
{
	lsm::sim::Scene scene = lsm::sim::loadScene(LSM_SOURCE_DIR "/config/scenes/ramp.yaml");
	lsm::sim::SimParameters params = lsm::sim::loadSimParameters(LSM_SOURCE_DIR "/config/sim.ini");
	lsm::sim::SceneIndex index{scene};
	lsm::sim::Route route{scene.route};
	mrpt::poses::CPose3D T_map_cam(double t) const
	{
		const auto p = route.poseAt(t);
		const auto& s = params.stereo;
		return mrpt::poses::CPose3D(p.x(), p.y(), 0, p.phi(), 0, 0) + lsm::cameraPoseOnRobot(s.x_m, s.y_m, s.z_m, 0, s.pitch_down_deg * M_PI / 180);
	}
};
Fixture& fixture()
{
	static Fixture f;
	return f;
}

void BM_RenderOneView(benchmark::State& st)
{
	auto& f = fixture();
	lsm::sim::StereoRenderer r(f.index, f.params.stereo);
	double t = 0;
	for (auto _ : st)
	{
		benchmark::DoNotOptimize(r.render(f.T_map_cam(t)));
		t = std::fmod(t + 0.5, f.route.duration());
	}
}
BENCHMARK(BM_RenderOneView)->Unit(benchmark::kMillisecond);

void BM_Develop(benchmark::State& st)
{
	auto& f = fixture();
	lsm::sim::StereoRenderer r(f.index, f.params.stereo);
	const auto out = r.render(f.T_map_cam(5.0));
	uint64_t seed = 1;
	for (auto _ : st) benchmark::DoNotOptimize(r.develop(out.radiance, 1.0, 0.0, seed++));
}
BENCHMARK(BM_Develop)->Unit(benchmark::kMillisecond);

void BM_LaserScan(benchmark::State& st)
{
	auto& f = fixture();
	lsm::sim::LaserSimulator l(f.index, f.params.laser);
	for (auto _ : st) benchmark::DoNotOptimize(l.trueRanges(f.route.poseAt(3.0)));
}
BENCHMARK(BM_LaserScan)->Unit(benchmark::kMicrosecond);

void BM_GroundTruthLabels(benchmark::State& st)
{
	auto& f = fixture();
	for (auto _ : st)
	{
		lsm::sim::GroundTruthBuilder gt(f.index, f.params.ground_truth, f.scene.extent);
		gt.computeLabels(f.route.poseAt(0));
		benchmark::DoNotOptimize(gt.map().labels.data());
	}
}
BENCHMARK(BM_GroundTruthLabels)->Unit(benchmark::kMillisecond);
}  // namespace

BENCHMARK_MAIN();
