// Google Benchmark: insertion of one stereo frame's point cloud into lsm::CLogOddsVoxelMap, side by
// side with the library baselines in the same run: octomap::OcTree::insertPointCloud (ray casting,
// with and without `discretize`) and mrpt::maps::COccupancyGridMap3D::insertPointCloud.
// Issue target: ours >= 10x faster than OctoMap's ray casting, and faster than MRPT's grid.
//
// Data: lsm-sim renders a 21-frame ramp rawlog at start. Two clouds per frame, in the map frame:
//  gt   - the renderer's exact point of every pixel (StereoRenderer::points_map), ~240k points;
//  sgbm - the CS pipeline's own cloud (rectify, SGBM disparity, reprojection with [stereo_points]
//         of config/build-cs.ini, so its step_px decides how many points there are).
// Both are cropped to the local window (10 x 10 x 4 m at 5 cm, centred as lsm-build centres it on
// the last frame) and to 0.3..10 m from the camera, so all three maps get the same points, the same
// sensor origin, resolution and range. States: `fresh` = an empty map; `steady` = a map that holds
// the 20 previous frames of the route (copied before every iteration, outside the timed region).
// Times are manual (only the insertion call is timed); counters x_vs_* are baseline / ours.
//
// Run: build/bin/bench_voxels [--report=FILE] [--benchmark_filter=...]   (Release build)
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/maps/COccupancyGridMap3D.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/obs/CObservationStereoImages.h>
#include <octomap/OcTree.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <memory>

#include "BenchCommon.h"
#include "lsm/core/FileUtils.h"
#include "lsm/core/Trajectory.h"
#include "lsm/maps/CLogOddsVoxelMap.h"
#include "lsm/pipeline/RawlogSource.h"
#include "lsm/registerAllClasses.h"
#include "lsm/sim/Scene.h"
#include "lsm/sim/SceneIndex.h"
#include "lsm/sim/Simulator.h"
#include "lsm/sim/StereoRenderer.h"
#include "lsm/stereo/DisparityAlgorithm.h"
#include "lsm/stereo/DisparityToPoints.h"
#include "lsm/stereo/StereoRectifier.h"

namespace
{
using Cloud = std::vector<mrpt::math::TPoint3Df>;
using lsm::CLogOddsVoxelMap;
constexpr int kPrefillFrames = 20;	// frames already in the map in the steady state
const std::string kMapSection = "MetricMaps_logOddsVoxelMap_00_";

struct Frame
{
	Cloud gt, sgbm;
	mrpt::math::TPoint3D origin;  //!< left camera centre, map frame
	const Cloud& cloud(const std::string& src) const { return src == "gt" ? gt : sgbm; }
};

/** The simulated frames, the shared window and the shipped sensor model. */
struct Data
{
	lsm::bench::TempDir dir{"voxels"};
	mrpt::config::CConfigFileMemory cfg{lsm::readTextFile(LSM_SOURCE_DIR "/config/build-cs.ini")};
	std::vector<Frame> frames;	//!< kPrefillFrames + 1; the last one is timed
	double centre_x = 0, centre_y = 0;	//!< CLogOddsVoxelMap::recentre() target of the window
	lsm::VoxelGridGeometry window;
	CLogOddsVoxelMap::TInsertionOptions opts;

	Data()
	{
		opts.loadFromConfigFile(cfg, kMapSection + "insertOpts");
		const auto rawlog = lsm::bench::simulateRawlog("ramp", kPrefillFrames + 1, dir.path());
		const auto poses = lsm::readTum(dir.path("gt/trajectory.tum"));
		if (poses.empty()) throw std::runtime_error("lsm-sim wrote no ground-truth poses");
		readFrames(rawlog, poses);
		if (frames.size() != kPrefillFrames + 1) throw std::runtime_error("lsm-sim gave " + std::to_string(frames.size()) + " frames");
		window = makeOurs(true).geometry();
		for (auto& f : frames) f.gt = crop(f.gt, f.origin), f.sgbm = crop(f.sgbm, f.origin);
	}

	void readFrames(const std::string& rawlog, const lsm::TimedPoses& poses)
	{
		lsm::stereo::StereoRectifier::Parameters rp;
		rp.loadFromConfigFile(cfg, "stereo_rectify");
		lsm::stereo::StereoRectifier rectifier(rp);
		auto disparity = lsm::stereo::createDisparityAlgorithm(cfg, "stereo_cs");
		lsm::stereo::DisparityToPoints::Parameters dp;
		dp.loadFromConfigFile(cfg, "stereo_points");
		const lsm::stereo::DisparityToPoints to_points(dp);
		const auto scene = lsm::sim::loadScene(LSM_SOURCE_DIR "/config/scenes/ramp.yaml");
		const lsm::sim::SceneIndex index(scene);
		const lsm::sim::StereoRenderer renderer(index, lsm::sim::loadSimParameters(LSM_SOURCE_DIR "/config/sim.ini").stereo);
		const double ahead = cfg.read_double("build", "window_ahead_m", 0, true);
		lsm::pipeline::RawlogSource src(rawlog);
		while (auto obs = src.next())
		{
			auto st = std::dynamic_pointer_cast<mrpt::obs::CObservationStereoImages>(obs);
			if (!st) continue;
			// The TUM file has microsecond stamps: clamp the frame time into it (the last frame's
			// stamp lies up to 0.5 us beyond the last pose).
			const double t = std::clamp(mrpt::Clock::toDouble(st->timestamp), poses.front().t, poses.back().t);
			const auto T = std::abs(t - mrpt::Clock::toDouble(st->timestamp)) < 1e-3 ? lsm::interpolatePose(poses, t) : std::nullopt;
			if (!T) throw std::runtime_error("no ground-truth pose for a stereo frame");
			const auto pair = rectifier.prepare(*st);
			cv::Mat d;
			disparity->compute(pair.left, pair.right, d);
			lsm::stereo::StereoPoints pts;
			to_points.computeInMap(d, pair.rig, *T, pts);
			Frame f;
			f.sgbm = pts.points;
			f.origin = mrpt::math::TPoint3D(pts.origin.x, pts.origin.y, pts.origin.z);
			const auto out = renderer.render(*T + pair.rig.T_robot_cam);
			for (auto it = out.points_map.begin<cv::Vec3f>(); it != out.points_map.end<cv::Vec3f>(); ++it)
			{
				const auto& p = *it;
				const double r = std::hypot(p[0] - f.origin.x, p[1] - f.origin.y, p[2] - f.origin.z);
				if (std::isfinite(r) && r >= dp.min_range_m && r <= dp.max_range_m) f.gt.emplace_back(p[0], p[1], p[2]);
			}
			frames.push_back(std::move(f));
			centre_x = T->x() + std::cos(T->yaw()) * ahead, centre_y = T->y() + std::sin(T->yaw()) * ahead;
		}
	}

	/** Points inside the window and within max_range_m of the sensor. */
	Cloud crop(const Cloud& c, const mrpt::math::TPoint3D& o) const
	{
		Cloud out;
		const double r2 = opts.max_range_m * opts.max_range_m;
		for (const auto& p : c)
			if (window.contains(window.toIx(p.x), window.toIy(p.y), window.toIz(p.z)) &&
				mrpt::square(p.x - o.x) + mrpt::square(p.y - o.y) + mrpt::square(p.z - o.z) <= r2)
				out.push_back(p);
		return out;
	}

	CLogOddsVoxelMap makeOurs(bool decorrelate, bool margins = true) const
	{
		const auto co = kMapSection + "creationOpts";
		CLogOddsVoxelMap m(cfg.read_double(co, "size_x_m", 0, true), cfg.read_double(co, "size_y_m", 0, true), cfg.read_double(co, "size_z_m", 0, true),
						   cfg.read_double(co, "z_min_m", 0, true), cfg.read_double(co, "resolution_m", 0, true));
		m.insertionOptions = opts;
		m.insertionOptions.decorrelate = decorrelate;
		if (!margins) m.insertionOptions.free_margin_m = m.insertionOptions.free_margin_rel = 0;
		m.recentre(centre_x, centre_y);
		return m;
	}
	octomap::OcTree makeOctomap() const
	{
		octomap::OcTree t(window.resolution_m);
		t.setProbHit(opts.hit_prob), t.setProbMiss(opts.miss_prob);
		t.setClampingThresMin(opts.clamp_min_prob), t.setClampingThresMax(opts.clamp_max_prob);
		t.setOccupancyThres(opts.occupied_prob);
		return t;
	}
	mrpt::maps::COccupancyGridMap3D makeMrpt() const
	{
		const auto& w = window;
		const double r = w.resolution_m;
		mrpt::maps::COccupancyGridMap3D g({w.x0, w.y0, w.z0}, {w.x0 + w.nx * r, w.y0 + w.ny * r, w.z0 + w.nz * r}, static_cast<float>(r));
		g.insertionOptions.maxDistanceInsertion = static_cast<float>(opts.max_range_m);
		g.insertionOptions.maxOccupancyUpdateCertainty = static_cast<float>(opts.hit_prob);
		g.insertionOptions.maxFreenessUpdateCertainty = static_cast<float>(1 - opts.miss_prob);
		g.insertionOptions.decimation = 1;
		return g;
	}
};

Data& data()
{
	static Data d;
	return d;
}

octomap::Pointcloud toOctomap(const Cloud& c)
{
	octomap::Pointcloud pc;
	pc.reserve(c.size());
	for (const auto& p : c) pc.push_back(p.x, p.y, p.z);
	return pc;
}
mrpt::maps::CSimplePointsMap toMrpt(const Cloud& c)
{
	mrpt::maps::CSimplePointsMap pm;
	pm.reserve(c.size());
	for (const auto& p : c) pm.insertPointFast(p.x, p.y, p.z);
	return pm;
}

/** One map implementation under test: how to build it, insert a frame, and measure its memory. */
template <typename Map>
struct Impl
{
	std::function<Map()> make;
	std::function<size_t(Map&, int frame)> insert;	//!< returns rays cast (0 if unknown)
	std::function<size_t(const Map&)> memory;
};

struct Result
{
	double median_ms = 0, p95_ms = 0;
	size_t memory_bytes = 0, points = 0, rays = 0;
};
std::map<std::string, Result>& results()
{
	static std::map<std::string, Result> r;
	return r;
}
std::string key(const std::string& src, const std::string& state, const std::string& impl) { return src + "/" + state + "/" + impl; }

/** Times impl.insert of the last frame; the steady state starts from a copy of a prefilled map. */
template <typename Map>
void timeInsertion(benchmark::State& st, const std::string& src, const std::string& state, const std::string& name, const Impl<Map>& impl,
				   const std::function<void(Map&, int)>& prefill_insert)
{
	std::unique_ptr<Map> prefilled;
	if (state == "steady")
	{
		prefilled = std::make_unique<Map>(impl.make());
		for (int f = 0; f < kPrefillFrames; ++f) prefill_insert(*prefilled, f);
	}
	std::vector<double> ms;
	Result r;
	for (auto _ : st)
	{
		auto map = prefilled ? std::make_unique<Map>(*prefilled) : std::make_unique<Map>(impl.make());
		const auto t0 = std::chrono::steady_clock::now();
		r.rays = impl.insert(*map, kPrefillFrames);
		const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
		st.SetIterationTime(s);
		ms.push_back(1e3 * s);
		r.memory_bytes = impl.memory(*map);
	}
	r.median_ms = lsm::bench::median(ms), r.p95_ms = lsm::bench::percentile(ms, 0.95);
	r.points = data().frames[kPrefillFrames].cloud(src).size();
	results()[key(src, state, name)] = r;
	st.counters["points"] = static_cast<double>(r.points);
	st.counters["rays"] = static_cast<double>(r.rays);
	st.counters["median_ms"] = r.median_ms;
	st.counters["memory_MB"] = r.memory_bytes / 1e6;
	if (name.rfind("ours", 0) != 0) return;
	for (const char* base : {"octomap", "octomap_discretize", "mrpt"})
		if (const auto it = results().find(key(src, state, base)); it != results().end() && r.median_ms > 0)
			st.counters[std::string("x_vs_") + base] = it->second.median_ms / r.median_ms;
}

/** CLogOddsVoxelMap::recentre() when it moves (the window follows the robot; part of the pipeline's
 * voxel_insert stage every quarter window): a steady-state map shifted by a quarter window + 1 voxel. */
void BM_Recentre(benchmark::State& st)
{
	auto& d = data();
	auto prefilled = d.makeOurs(true);
	for (int f = 0; f < kPrefillFrames; ++f) prefilled.insertPointCloud(d.frames[f].gt, d.frames[f].origin);
	const double shift_m = (d.window.nx / 4 + 1) * d.window.resolution_m;
	std::vector<double> ms;
	for (auto _ : st)
	{
		auto map = std::make_unique<CLogOddsVoxelMap>(prefilled);
		const auto t0 = std::chrono::steady_clock::now();
		const bool moved = map->recentre(d.centre_x + shift_m, d.centre_y);
		const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
		if (!moved) st.SkipWithError("recentre() did not move");
		st.SetIterationTime(s);
		ms.push_back(1e3 * s);
	}
	st.counters["median_ms"] = lsm::bench::median(ms);
	lsm::bench::report()["recentre_median_ms"] = lsm::bench::median(ms);
}

void registerAll()
{
	auto& d = data();
	std::printf("bench_voxels: window x [%.2f, %.2f] y [%.2f, %.2f] z [%.2f, %.2f] at %.3f m (%d x %d x %d voxels)\n", d.window.x0,
				d.window.x0 + d.window.nx * d.window.resolution_m, d.window.y0, d.window.y0 + d.window.ny * d.window.resolution_m, d.window.z0,
				d.window.z0 + d.window.nz * d.window.resolution_m, d.window.resolution_m, d.window.nx, d.window.ny, d.window.nz);
	const auto& last = d.frames.back();
	std::printf("bench_voxels: timed frame %d: %zu gt points, %zu sgbm points, sensor at (%.2f, %.2f, %.2f)\n", kPrefillFrames, last.gt.size(),
				last.sgbm.size(), last.origin.x, last.origin.y, last.origin.z);
	auto& rep = lsm::bench::report();
	rep["frames"] = {{"gt_points", last.gt.size()}, {"sgbm_points", last.sgbm.size()}};
	rep["window"] = {{"nx", d.window.nx}, {"ny", d.window.ny}, {"nz", d.window.nz}, {"resolution_m", d.window.resolution_m}};
	const double max_range = d.opts.max_range_m;
	for (const std::string src : {"gt", "sgbm"})
	{
		// Conversions to each library's cloud type are done once, outside the timed region.
		auto octo = std::make_shared<std::vector<octomap::Pointcloud>>();
		auto mrpt_pts = std::make_shared<std::vector<mrpt::maps::CSimplePointsMap>>();
		for (const auto& f : d.frames) octo->push_back(toOctomap(f.cloud(src))), mrpt_pts->push_back(toMrpt(f.cloud(src)));
		auto origin = [&d](int f) { return d.frames[f].origin; };
		auto octo_insert = [=](bool discretize) {
			return [=](octomap::OcTree& t, int f) {
				const auto o = origin(f);
				t.insertPointCloud((*octo)[f], octomap::point3d(o.x, o.y, o.z), max_range, false, discretize);
				return size_t{0};
			};
		};
		Impl<octomap::OcTree> octomap_raw{[&d] { return d.makeOctomap(); }, octo_insert(false), [](const octomap::OcTree& t) { return t.memoryUsage(); }};
		Impl<octomap::OcTree> octomap_disc{octomap_raw.make, octo_insert(true), octomap_raw.memory};
		Impl<mrpt::maps::COccupancyGridMap3D> mrpt_grid{[&d] { return d.makeMrpt(); },
														[=](mrpt::maps::COccupancyGridMap3D& g, int f) {
															g.insertPointCloud(origin(f), (*mrpt_pts)[f], static_cast<float>(max_range));
															return size_t{0};
														},
														[](const mrpt::maps::COccupancyGridMap3D& g) {
															return g.m_grid.getSizeX() * g.m_grid.getSizeY() * g.m_grid.getSizeZ() * sizeof(mrpt::maps::COccupancyGridMap3D::voxelType);
														}};
		auto ours = [&d, src](bool decorrelate, bool margins) {
			return Impl<CLogOddsVoxelMap>{[=, &d] { return d.makeOurs(decorrelate, margins); },
										  [&d, src](CLogOddsVoxelMap& m, int f) { return m.insertPointCloud(d.frames[f].cloud(src), d.frames[f].origin); },
										  [](const CLogOddsVoxelMap& m) { return m.memoryBytes(); }};
		};
		for (const std::string state : {"fresh", "steady"})
		{
			auto reg = [&](const std::string& name, auto impl, auto prefill, int iterations) {
				auto* b = benchmark::RegisterBenchmark(("BM_Insert/" + key(src, state, name)).c_str(), [=](benchmark::State& st) {
					timeInsertion(st, src, state, name, impl, prefill);
				});
				b->UseManualTime()->Unit(benchmark::kMillisecond);
				if (iterations > 0) b->Iterations(iterations);
			};
			// OctoMap's steady-state maps are prefilled with discretize = true (rays to end-cell
			// centres: nearly the same tree, 2-3x faster to build); the timed insertion uses each variant.
			reg("octomap", octomap_raw, std::function<void(octomap::OcTree&, int)>(octomap_disc.insert), 3);
			reg("octomap_discretize", octomap_disc, std::function<void(octomap::OcTree&, int)>(octomap_disc.insert), 5);
			reg("mrpt", mrpt_grid, std::function<void(mrpt::maps::COccupancyGridMap3D&, int)>(mrpt_grid.insert), 10);
			const auto o = ours(true, true), nd = ours(false, true), nm = ours(true, false);
			reg("ours", o, std::function<void(CLogOddsVoxelMap&, int)>(o.insert), 0);
			reg("ours_no_decorrelate", nd, std::function<void(CLogOddsVoxelMap&, int)>(nd.insert), 0);
			reg("ours_no_margin", nm, std::function<void(CLogOddsVoxelMap&, int)>(nm.insert), 0);
		}
	}
	benchmark::RegisterBenchmark("BM_Recentre", BM_Recentre)->UseManualTime()->Unit(benchmark::kMillisecond);
}

/** Prints the side-by-side table and the ratios, and adds them to the report. */
void summary()
{
	auto& rep = lsm::bench::report();
	if (rep.contains("recentre_median_ms")) std::printf("\nrecentre (window moves by a quarter): %.2f ms median\n", rep["recentre_median_ms"].get<double>());
	std::printf("\n%-8s %-7s %-20s %10s %10s %9s %9s %12s\n", "cloud", "state", "map", "median_ms", "p95_ms", "points", "memory_MB", "x_slower_than_ours");
	for (const std::string src : {"gt", "sgbm"})
		for (const std::string state : {"fresh", "steady"})
		{
			const auto ours = results().find(key(src, state, "ours"));
			for (const std::string name : {"octomap", "octomap_discretize", "mrpt", "ours", "ours_no_decorrelate", "ours_no_margin"})
			{
				const auto it = results().find(key(src, state, name));
				if (it == results().end()) continue;
				const auto& r = it->second;
				const double ratio = ours != results().end() && ours->second.median_ms > 0 ? r.median_ms / ours->second.median_ms : 0;
				std::printf("%-8s %-7s %-20s %10.2f %10.2f %9zu %9.1f %12.2f\n", src.c_str(), state.c_str(), name.c_str(), r.median_ms, r.p95_ms, r.points,
							r.memory_bytes / 1e6, ratio);
				rep["insertion"][src][state][name] = {{"median_ms", r.median_ms}, {"p95_ms", r.p95_ms}, {"memory_bytes", r.memory_bytes},
													  {"points", r.points}, {"ratio_to_ours", ratio}};
			}
			if (ours == results().end()) continue;
			for (const std::string base : {"octomap", "mrpt"})
				if (const auto b = results().find(key(src, state, base)); b != results().end())
				{
					const double ratio = b->second.median_ms / ours->second.median_ms, target = base == "octomap" ? 10.0 : 1.0;
					const bool met = base == "octomap" ? ratio >= target : ratio > target;
					std::printf("SUMMARY %s/%s: %s/ours = %.2fx (target %s %.0fx: %s)\n", src.c_str(), state.c_str(), base.c_str(), ratio,
								base == "octomap" ? ">=" : ">", target, met ? "met" : "NOT met");
					rep["targets"][src][state][base + "_over_ours"] = {{"ratio", ratio}, {"target", target}, {"met", met}};
				}
		}
}
}  // namespace

int main(int argc, char** argv)
{
	return lsm::bench::benchMain(
		argc, argv,
		[] {
			lsm::registerAllClasses();
			registerAll();
		},
		summary);
}
