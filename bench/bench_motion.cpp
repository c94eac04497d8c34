// bench_motion: the motion-cue drop-off detector (Algorithm 1) per step at 640x480, on frames
// rendered in-process with lsm-sim's camera: the test scene with one 0.2 m step
// (tests/motion/data/step_down.yaml) and the start of the shipped ramp and sidewalk routes.
// Each iteration feeds frames t-5..t-1 untimed and times frame t (the steady-state per-frame cost:
// steps 1-2 and 4-5 of the new frame, step 3 and 6-13 of the pair). Also: the line-grouping step
// with OpenCV's FastLineDetector (used) against Canny + HoughLinesP (baseline), same image.
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc/fast_line_detector.hpp>

#include "BenchCommon.h"
#include "lsm/core/Trajectory.h"
#include "lsm/motion/MotionDropOffDetector.h"
#include "lsm/registerAllClasses.h"
#include "lsm/sim/Route.h"
#include "lsm/sim/Scene.h"
#include "lsm/sim/SceneIndex.h"
#include "lsm/sim/Simulator.h"
#include "lsm/sim/StereoRenderer.h"

namespace
{
using mrpt::poses::CPose3D;
using Detector = lsm::motion::MotionDropOffDetector;

struct Sequence
{
	std::vector<cv::Mat> images;
	std::vector<CPose3D> poses;
	lsm::stereo::StereoRig rig;
};

/** Frames 0..5 of a scene's route from time t0_s at 15 Hz, left camera as Simulator.cpp mounts it. */
Sequence render(const std::string& scene_file, double t0_s)
{
	const lsm::sim::Scene scene = lsm::sim::loadScene(scene_file);
	const auto sp = lsm::sim::loadSimParameters(std::string(LSM_SOURCE_DIR) + "/config/sim.ini").stereo;
	const lsm::sim::SceneIndex index(scene);
	const lsm::sim::StereoRenderer renderer(index, sp);
	const lsm::sim::Route route(scene.route);
	Sequence s;
	const auto cam = renderer.camera();
	s.rig.width = sp.width, s.rig.height = sp.height, s.rig.fx = cam.fx(), s.rig.fy = cam.fy(), s.rig.cx = cam.cx(), s.rig.cy = cam.cy();
	s.rig.baseline_m = sp.baseline_m;
	s.rig.T_robot_cam = lsm::cameraPoseOnRobot(sp.x_m, sp.y_m, sp.z_m, 0, sp.pitch_down_deg * M_PI / 180) + CPose3D(-sp.baseline_m / 2, 0, 0, 0, 0, 0);
	for (int k = 0; k <= 5; ++k)
	{
		const auto p2 = route.poseAt(t0_s + k / sp.rate_hz);
		const CPose3D T(p2.x(), p2.y(), 0, p2.phi(), 0, 0);
		s.poses.push_back(T);
		s.images.push_back(renderer.develop(renderer.render(T + s.rig.T_robot_cam).radiance, 1.0, 0.0, 100 + k));
	}
	return s;
}

const Sequence& sequence(int which)
{
	static const Sequence seqs[3] = {render(std::string(LSM_SOURCE_DIR) + "/tests/motion/data/step_down.yaml", 0.0),
									 render(std::string(LSM_SOURCE_DIR) + "/config/scenes/ramp.yaml", 2.0),
									 render(std::string(LSM_SOURCE_DIR) + "/config/scenes/sidewalk.yaml", 2.0)};
	return seqs[which];
}
const char* kNames[3] = {"step_down", "ramp", "sidewalk"};

void BM_MotionFrame(benchmark::State& state)
{
	const Sequence& s = sequence(static_cast<int>(state.range(0)));
	// range(1): 0 = the paper's formula (gftt corners, no ground compensation), 1 = defaults (dense
	// bands), 2 = gftt corners with ground compensation.
	Detector::Parameters p;
	const char* kVariant[3] = {"_paper_formula", "", "_gftt"};
	p.ground_compensation = state.range(1) != 0;
	if (state.range(1) != 1) p.feature_type = "gftt";
	Detector det(p);
	std::map<std::string, std::vector<double>> steps;
	lsm::motion::FrameResult r;
	for (auto _ : state)
	{
		state.PauseTiming();
		det.reset();
		for (int k = 0; k < 5; ++k) det.processFrame(s.images[k], s.rig, s.poses[k]);
		state.ResumeTiming();
		r = det.processFrame(s.images[5], s.rig, s.poses[5]);
		const auto& t = r.timings;
		steps["edges"].push_back(t.edges_ms), steps["filter"].push_back(t.filter_ms), steps["features"].push_back(t.features_ms);
		steps["edge_match"].push_back(t.edge_match_ms), steps["feature_match"].push_back(t.feature_match_ms), steps["total"].push_back(t.total_ms);
	}
	nlohmann::json j;
	for (const auto& [k, v] : steps)
	{
		state.counters[k + "_ms"] = lsm::bench::median(v);
		j[k + "_ms"] = {{"median", lsm::bench::median(v)}, {"p95", lsm::bench::percentile(v, 0.95)}};
	}
	state.counters["candidate_edges"] = r.candidate_edges;
	state.counters["matched_edges"] = static_cast<double>(r.edges.size());
	state.counters["occluding_edges"] = static_cast<double>(r.occludingCount());
	j["candidate_edges"] = r.candidate_edges, j["matched_edges"] = r.edges.size(), j["occluding_edges"] = r.occludingCount();
	j["status"] = lsm::motion::statusName(r.status);
	lsm::bench::report()["motion_frame"][std::string(kNames[state.range(0)]) + kVariant[state.range(1)]] = j;
}
BENCHMARK(BM_MotionFrame)->ArgsProduct({{0, 1, 2}, {1, 2}})->Args({0, 0})->Unit(benchmark::kMillisecond)->MinTime(2.0);

cv::Mat smoothGrey(const cv::Mat& bgr)
{
	cv::Mat g, s;
	cv::cvtColor(bgr, g, cv::COLOR_BGR2GRAY);
	cv::GaussianBlur(g, s, cv::Size(0, 0), Detector::Parameters().blur_sigma_px);
	return s;
}

void BM_Lines_FastLineDetector(benchmark::State& state)
{
	const cv::Mat g = smoothGrey(sequence(static_cast<int>(state.range(0))).images[5]);
	const Detector::Parameters p;
	auto fld = cv::ximgproc::createFastLineDetector(p.min_edge_length_px, static_cast<float>(p.line_fit_tolerance_px), p.canny_low, p.canny_high, 3, false);
	std::vector<cv::Vec4f> lines;
	for (auto _ : state) fld->detect(g, lines);
	state.counters["segments"] = static_cast<double>(lines.size());
}
BENCHMARK(BM_Lines_FastLineDetector)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

void BM_Lines_CannyHoughP(benchmark::State& state)
{
	const cv::Mat g = smoothGrey(sequence(static_cast<int>(state.range(0))).images[5]);
	const Detector::Parameters p;
	cv::Mat edges;
	std::vector<cv::Vec4i> lines;
	for (auto _ : state)
	{
		cv::Canny(g, edges, p.canny_low, p.canny_high);
		cv::HoughLinesP(edges, lines, 1, CV_PI / 180, 40, p.min_edge_length_px, 3);
	}
	state.counters["segments"] = static_cast<double>(lines.size());
}
BENCHMARK(BM_Lines_CannyHoughP)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

void summary()
{
	const auto& m = lsm::bench::report()["motion_frame"];
	std::printf("\nMD per frame at 640x480 (median total ms; target <= 30):");
	for (const auto& [k, v] : m.items()) std::printf("  %s %.1f", k.c_str(), v["total_ms"]["median"].get<double>());
	std::printf("\n");
}
}  // namespace

int main(int argc, char** argv) { return lsm::bench::benchMain(argc, argv, [] { lsm::registerAllClasses(); }, summary); }
