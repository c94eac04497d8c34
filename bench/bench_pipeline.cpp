// Google Benchmark: the whole CS pipeline (lsm::pipeline::MapBuilder with config/build-cs.ini) at
// 640x480, per stage. Issue target: >= 20 frames/s median on 2 cores (Release).
//
// Data: lsm-sim renders a 60-frame ramp rawlog (stereo with external PNGs, laser, odometry) at start.
// One iteration = one run over the whole rawlog: a fresh MapBuilder, every observation through
// process(), finish(). Counters: per-stage median and p95 [ms] of that run's StageTimer (the median
// over iterations is printed in the summary), frames/s from the median frame_total, and end-to-end
// frames/s (wall time of the run, which also holds rawlog parsing and the ICP-SLAM pose estimator).
//  prefetch  - as lsm-build: a PrefetchingSource reads the rawlog and decodes the PNGs of the next
//              frames on a background thread;
//  disk      - a plain RawlogSource: the PNGs are decoded by MapBuilder's own background task
//              while the frame waits for its pose; what the frame still waits for is `prepare_wait` (images, rectification and disparity run in a background job);
//  preloaded - every image is decoded (forceLoad) before the timed run: the frame time without PNG
//              decoding, as for a live camera.
//
// Run: build/bin/bench_pipeline [--report=FILE]   (Release build; times are wall-clock)
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/obs/CObservationStereoImages.h>

#include <algorithm>
#include <chrono>

#include "BenchCommon.h"
#include "lsm/core/FileUtils.h"
#include "lsm/pipeline/MapBuilder.h"
#include "lsm/pipeline/PrefetchingSource.h"
#include "lsm/pipeline/RawlogSource.h"
#include "lsm/registerAllClasses.h"
#include "lsm/safety/SafetyAnalyzer.h"

namespace
{
constexpr int kFrames = 60;
/** Stages in pipeline order; any other stage the StageTimer reports is appended. */
std::vector<std::string> orderedStages(const lsm::pipeline::StageTimer& t)
{
	std::vector<std::string> out = {"prepare_wait", "image_load", "rectify", "disparity", "points", "voxel_insert", "safety", "frame_total"};
	const auto have = t.stages();
	out.erase(std::remove_if(out.begin(), out.end(), [&](const std::string& s) { return std::find(have.begin(), have.end(), s) == have.end(); }), out.end());
	for (const auto& s : have)
		if (std::find(out.begin(), out.end(), s) == out.end()) out.insert(out.end() - 1, s);
	return out;
}

struct Data
{
	lsm::bench::TempDir dir{"pipeline"};
	std::string rawlog = lsm::bench::simulateRawlog("ramp", kFrames, dir.path());
	std::string ini = lsm::readTextFile(LSM_SOURCE_DIR "/config/build-cs.ini");
};
Data& data()
{
	static Data d;
	return d;
}

std::vector<mrpt::obs::CObservation::Ptr> readAll(bool preload)
{
	std::vector<mrpt::obs::CObservation::Ptr> all;
	lsm::pipeline::RawlogSource src(data().rawlog);
	while (auto o = src.next())
	{
		if (auto st = std::dynamic_pointer_cast<mrpt::obs::CObservationStereoImages>(o); st && preload)
			st->imageLeft.forceLoad(), st->imageRight.forceLoad();
		all.push_back(o);
	}
	return all;
}

/** Per-run results: stages in order, stage -> {median, p95}, frames, wall time. */
struct Run
{
	std::vector<std::string> order;
	std::map<std::string, lsm::pipeline::StageStats> stages;
	int frames = 0;
	double wall_s = 0;
};
std::map<std::string, std::vector<Run>>& runs()
{
	static std::map<std::string, std::vector<Run>> r;
	return r;
}

enum class Input
{
	Prefetch,
	Disk,
	Preloaded
};

void BM_Pipeline(benchmark::State& st, Input input)
{
	const bool preload = input == Input::Preloaded;
	const std::string name = preload ? "preloaded" : input == Input::Disk ? "disk" : "prefetch";
	const mrpt::config::CConfigFileMemory cfg(data().ini);
	auto& rs = runs()[name];
	rs.clear();
	for (auto _ : st)
	{
		// Untimed: reading the rawlog (and decoding the images when preloading), building the app.
		const auto obs = preload ? readAll(true) : std::vector<mrpt::obs::CObservation::Ptr>{};
		lsm::pipeline::MapBuilder mb(cfg);
		const auto t0 = std::chrono::steady_clock::now();
		if (preload)
			for (const auto& o : obs) mb.process(o);
		else
		{
			lsm::pipeline::RawlogSource src(data().rawlog);
			if (input == Input::Prefetch)
			{
				lsm::pipeline::PrefetchingSource ahead(src);
				while (auto o = ahead.next()) mb.process(o);
			}
			else
				while (auto o = src.next()) mb.process(o);
		}
		mb.finish();
		Run r;
		r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
		st.SetIterationTime(r.wall_s);
		r.frames = mb.framesProcessed();
		r.order = orderedStages(mb.timer());
		for (const auto& s : r.order) r.stages[s] = mb.timer().stats(s);
		rs.push_back(r);
	}
	const Run& last = rs.back();
	for (const auto& s : last.order)
	{
		st.counters[s + "_med_ms"] = last.stages.at(s).median_ms;
		st.counters[s + "_p95_ms"] = last.stages.at(s).p95_ms;
	}
	const double total = last.stages.at("frame_total").median_ms;
	st.counters["frames"] = last.frames;
	st.counters["fps_frame_median"] = total > 0 ? 1000.0 / total : 0;
	st.counters["fps_end_to_end"] = last.frames / last.wall_s;
}
BENCHMARK_CAPTURE(BM_Pipeline, prefetch, Input::Prefetch)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_Pipeline, disk, Input::Disk)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_Pipeline, preloaded, Input::Preloaded)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);

/** The safety stage split in its two steps, on the voxel window at the end of a (preloaded) run:
 * SafetyAnalyzer::extractColumns (voxels -> column surfaces) and analyze (segmentation, planes,
 * reachability, labels). The stage also merges the result into the run's CSafetyGridMap. */
void BM_SafetySteps(benchmark::State& st)
{
	const mrpt::config::CConfigFileMemory cfg(data().ini);
	lsm::pipeline::MapBuilder mb(cfg);
	for (const auto& o : readAll(true)) mb.process(o);
	mb.finish();
	lsm::safety::SafetyAnalyzer an;
	an.params.loadFromConfigFile(cfg, "safety");
	const auto T = mb.framePoses().back().pose;
	std::vector<double> extract_ms, analyze_ms;
	for (auto _ : st)
	{
		const auto t0 = std::chrono::steady_clock::now();
		const auto cols = lsm::safety::SafetyAnalyzer::extractColumns(*mb.voxelMap());
		const auto t1 = std::chrono::steady_clock::now();
		auto a = an.analyze(cols, T.x(), T.y(), T.z());
		const auto t2 = std::chrono::steady_clock::now();
		benchmark::DoNotOptimize(a);
		extract_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
		analyze_ms.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
	}
	st.counters["extract_columns_ms"] = lsm::bench::median(extract_ms);
	st.counters["analyze_ms"] = lsm::bench::median(analyze_ms);
	lsm::bench::report()["safety_steps"] = {{"extract_columns_median_ms", lsm::bench::median(extract_ms)},
											{"analyze_median_ms", lsm::bench::median(analyze_ms)}};
}
BENCHMARK(BM_SafetySteps)->Unit(benchmark::kMillisecond);

/** Median over runs of each stage's per-run median and p95; the fps target check. */
void summary()
{
	auto& rep = lsm::bench::report();
	if (rep.contains("safety_steps"))
		std::printf("\nsafety steps on the last window: extractColumns %.2f ms, analyze %.2f ms (median)\n",
					rep["safety_steps"]["extract_columns_median_ms"].get<double>(), rep["safety_steps"]["analyze_median_ms"].get<double>());
	for (const auto& [name, rs] : runs())
	{
		if (rs.empty()) continue;
		std::printf("\n%s (%zu runs of %d frames): stage median_ms p95_ms\n", name.c_str(), rs.size(), rs.front().frames);
		for (const auto& s : rs.front().order)
		{
			std::vector<double> med, p95;
			for (const auto& r : rs) med.push_back(r.stages.at(s).median_ms), p95.push_back(r.stages.at(s).p95_ms);
			const double m = lsm::bench::median(med), p = lsm::bench::median(p95);
			std::printf("  %-13s %8.2f %8.2f\n", s.c_str(), m, p);
			rep["pipeline"][name]["stages"][s] = {{"median_ms", m}, {"p95_ms", p}};
		}
		std::vector<double> fps, e2e;
		for (const auto& r : rs) fps.push_back(1000.0 / r.stages.at("frame_total").median_ms), e2e.push_back(r.frames / r.wall_s);
		const double f = lsm::bench::median(fps), e = lsm::bench::median(e2e);
		rep["pipeline"][name]["frames"] = rs.front().frames;
		rep["pipeline"][name]["frames_per_s_median"] = f;
		rep["pipeline"][name]["frames_per_s_end_to_end"] = e;
		rep["pipeline"][name]["target_frames_per_s"] = 20;
		rep["pipeline"][name]["met"] = f >= 20;
		std::printf("SUMMARY %s: %.1f frames/s (median frame_total), %.1f frames/s end to end (target >= 20: %s)\n", name.c_str(), f, e,
					f >= 20 ? "met" : "NOT met");
	}
}
}  // namespace

int main(int argc, char** argv) { return lsm::bench::benchMain(argc, argv, [] { lsm::registerAllClasses(); }, summary); }
