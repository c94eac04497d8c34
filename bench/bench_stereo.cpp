// Google Benchmark: correlation stereo (CS) at 640x480 on the Middlebury cones pair resized (the
// target is >= 20 frames/s for the whole CS stage on 2 cores), with the raw OpenCV matchers as
// the library baseline in the same run; segmentation stereo (SS): its segmentation step with
// ximgproc (baseline) vs the own implementation, and the whole SS compute (target <= ~60 ms per
// 640x480 frame) with per-step mean times as counters (BM_SS_World: rendered ground + wall pair,
// robot-frame planes; BM_SS_Disparity: cones, general planes).
// Run: build/bin/bench_stereo   (Release build). Times are wall-clock (OpenCV runs threads).
#include <benchmark/benchmark.h>
#include <ctime>
#include <mrpt/img/CImage.h>
#include <mrpt/obs/CObservationStereoImages.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "SsTestScene.h"
#include "StereoTestData.h"
#include "lsm/stereo/CorrelationStereo.h"
#include "lsm/stereo/GraphSegmenter.h"
#include "lsm/stereo/SegmentationStereo.h"
#include "lsm/stereo/DisparityToPoints.h"
#include "lsm/stereo/StereoRectifier.h"

namespace
{
using lsm::stereo::CorrelationStereo;

constexpr int kW = 640, kH = 480;

struct Pair
{
	cv::Mat left, right;
	Pair()
	{
		const auto s = lsm::stereo::testdata::loadMiddlebury(LSM_SHARED_DIR "/data/middlebury_v2/cones");
		cv::resize(s.left, left, cv::Size(kW, kH), 0, 0, cv::INTER_AREA);
		cv::resize(s.right, right, cv::Size(kW, kH), 0, 0, cv::INTER_AREA);
	}
};
const Pair& pair()
{
	static const Pair p;
	return p;
}

/** The simulated rig of config/sim.ini: 60 deg field of view (f = 554 px), baseline 0.12 m. */
lsm::stereo::StereoRig simRig()
{
	lsm::stereo::StereoRig r;
	r.width = kW;
	r.height = kH;
	r.fx = r.fy = 0.5 * kW / std::tan(M_PI / 6);
	r.cx = (kW - 1) / 2.0;
	r.cy = (kH - 1) / 2.0;
	r.baseline_m = 0.12;
	return r;
}

void setRate(benchmark::State& st) { st.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate); }

void runCS(benchmark::State& st, CorrelationStereo::Matcher m, const CorrelationStereo::Parameters& p)
{
	CorrelationStereo cs(m, p);
	cv::Mat d;
	for (auto _ : st)
	{
		cs.compute(pair().left, pair().right, d);
		benchmark::DoNotOptimize(d.data);
	}
	setRate(st);
}

CorrelationStereo::Parameters with(const std::string& lr, bool multiscale)
{
	CorrelationStereo::Parameters p;
	p.lr_check = lr;
	p.multiscale = multiscale;
	return p;
}

void BM_OpenCV_StereoBM(benchmark::State& st)
{
	auto bm = cv::StereoBM::create(64, 11);
	cv::Mat gl, gr, d;
	cv::cvtColor(pair().left, gl, cv::COLOR_BGR2GRAY);
	cv::cvtColor(pair().right, gr, cv::COLOR_BGR2GRAY);
	for (auto _ : st) bm->compute(gl, gr, d);
	setRate(st);
}
BENCHMARK(BM_OpenCV_StereoBM)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_OpenCV_StereoSGBM3Way(benchmark::State& st)
{
	auto sgbm = cv::StereoSGBM::create(0, 64, 5, 8 * 25, 32 * 25, -1, 63, 10, 0, 0, cv::StereoSGBM::MODE_SGBM_3WAY);
	cv::Mat gl, gr, d;
	cv::cvtColor(pair().left, gl, cv::COLOR_BGR2GRAY);
	cv::cvtColor(pair().right, gr, cv::COLOR_BGR2GRAY);
	for (auto _ : st) sgbm->compute(gl, gr, d);
	setRate(st);
}
BENCHMARK(BM_OpenCV_StereoSGBM3Way)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CS_BM(benchmark::State& st) { runCS(st, CorrelationStereo::Matcher::BM, with("fast", false)); }
BENCHMARK(BM_CS_BM)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CS_BM_LRFull(benchmark::State& st) { runCS(st, CorrelationStereo::Matcher::BM, with("full", false)); }
BENCHMARK(BM_CS_BM_LRFull)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CS_SGBM(benchmark::State& st) { runCS(st, CorrelationStereo::Matcher::SGBM, with("fast", false)); }
BENCHMARK(BM_CS_SGBM)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CS_SGBM_LRFull(benchmark::State& st) { runCS(st, CorrelationStereo::Matcher::SGBM, with("full", false)); }
BENCHMARK(BM_CS_SGBM_LRFull)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CS_SGBM_Multiscale(benchmark::State& st) { runCS(st, CorrelationStereo::Matcher::SGBM, with("fast", true)); }
BENCHMARK(BM_CS_SGBM_Multiscale)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CS_SGBM_Full(benchmark::State& st)
{
	auto p = with("full", true);
	p.sgbm_mode = "sgbm";  // 5-path SGBM (MODE_SGBM), single-threaded in OpenCV
	runCS(st, CorrelationStereo::Matcher::SGBM, p);
}
BENCHMARK(BM_CS_SGBM_Full)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_DisparityToPoints(benchmark::State& st)
{
	CorrelationStereo cs(CorrelationStereo::Matcher::SGBM, CorrelationStereo::Parameters());
	cv::Mat d;
	cs.compute(pair().left, pair().right, d);
	const lsm::stereo::DisparityToPoints d2p;
	lsm::stereo::StereoPoints pts;
	const auto rig = simRig();
	const mrpt::poses::CPose3D T_map_robot(3, 2, 0, 0.5, 0, 0);
	for (auto _ : st) d2p.computeInMap(d, rig, T_map_robot, pts);
	st.counters["points"] = static_cast<double>(pts.size());
	setRate(st);
}
BENCHMARK(BM_DisparityToPoints)->Unit(benchmark::kMillisecond)->UseRealTime();

/** An observation of the pair; `rotated`: the right camera panned 2 deg, so it needs rectifying. */
mrpt::obs::CObservationStereoImages observation(bool rotated)
{
	mrpt::obs::CObservationStereoImages o;
	o.imageLeft = mrpt::img::CImage(pair().left, mrpt::img::SHALLOW_COPY);
	o.imageRight = mrpt::img::CImage(pair().right, mrpt::img::SHALLOW_COPY);
	o.hasImageRight = true;
	const auto r = simRig();
	mrpt::img::TCamera c;
	c.ncols = kW;
	c.nrows = kH;
	c.fx(r.fx);
	c.fy(r.fy);
	c.cx(r.cx);
	c.cy(r.cy);
	o.leftCamera = o.rightCamera = c;
	o.rightCameraPose = mrpt::poses::CPose3DQuat(mrpt::poses::CPose3D(0.12, 0, 0, 0, rotated ? 2.0 * M_PI / 180 : 0.0, 0));
	return o;
}

void BM_StereoRectifier(benchmark::State& st)
{
	const auto obs = observation(st.range(0) != 0);
	lsm::stereo::StereoRectifier rect;
	for (auto _ : st) benchmark::DoNotOptimize(rect.prepare(obs).left.data);
	setRate(st);
}
BENCHMARK(BM_StereoRectifier)->ArgName("unrectified")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

/** The CS stage of a frame: observation -> rectified pair -> SGBM (defaults) -> map-frame points. */
void BM_CS_Frame(benchmark::State& st)
{
	const auto obs = observation(st.range(0) != 0);
	lsm::stereo::StereoRectifier rect;
	CorrelationStereo cs(CorrelationStereo::Matcher::SGBM, CorrelationStereo::Parameters());
	const lsm::stereo::DisparityToPoints d2p;
	lsm::stereo::StereoPoints pts;
	cv::Mat d;
	for (auto _ : st)
	{
		const auto pair = rect.prepare(obs);
		cs.compute(pair.left, pair.right, d);
		d2p.computeInMap(d, pair.rig, mrpt::poses::CPose3D(), pts);
	}
	setRate(st);
}
BENCHMARK(BM_CS_Frame)->ArgName("unrectified")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

/** Step (i) of SS: Felzenszwalb-Huttenlocher on the 640x480 cones image, library baseline vs own. */
void runSegmenter(benchmark::State& st, lsm::stereo::GraphSegmenter::Backend b)
{
	const lsm::stereo::SegmentationStereo::Parameters p;
	const lsm::stereo::GraphSegmenter seg(b, p.seg_sigma, p.seg_k, p.seg_min_size);
	cv::Mat labels;
	int n = 0;
	const std::clock_t cpu0 = std::clock();
	for (auto _ : st) n = seg.segment(pair().left, labels);
	st.counters["cpu_ms"] = 1000.0 * (std::clock() - cpu0) / CLOCKS_PER_SEC / std::max<int64_t>(1, st.iterations());
	st.counters["segments"] = n;
	setRate(st);
}
void BM_SS_Segmentation_XImgProc(benchmark::State& st) { runSegmenter(st, lsm::stereo::GraphSegmenter::Backend::XImgProc); }
BENCHMARK(BM_SS_Segmentation_XImgProc)->Unit(benchmark::kMillisecond)->UseRealTime();
void BM_SS_Segmentation_Own(benchmark::State& st) { runSegmenter(st, lsm::stereo::GraphSegmenter::Backend::Own); }
BENCHMARK(BM_SS_Segmentation_Own)->Unit(benchmark::kMillisecond)->UseRealTime();

/** The whole SS compute at 640x480 with per-step means [ms] as counters. world: the rendered
 * ground + wall pair (robot rig, plane_model = world); else cones resized (plane_model = disparity). */
void runSS(benchmark::State& st, bool world, int refine_band_px = 0)
{
	static const auto scene = lsm::stereo::testdata::renderTwoPlaneScene(kW, kH);
	lsm::stereo::SegmentationStereo::Parameters p;
	p.plane_model = world ? "world" : "disparity";
	p.refine_band_px = refine_band_px;
	lsm::stereo::SegmentationStereo ss(p, std::make_unique<CorrelationStereo>(CorrelationStereo::Matcher::SGBM, CorrelationStereo::Parameters()));
	if (world) ss.setRig(scene.rig);
	const cv::Mat& l = world ? scene.left : pair().left;
	const cv::Mat& r = world ? scene.right : pair().right;
	cv::Mat d;
	lsm::stereo::SegmentationStereo::StepTimes sum;
	int n = 0;
	const std::clock_t cpu0 = std::clock();
	for (auto _ : st)
	{
		ss.compute(l, r, d);
		const auto& t = ss.lastTimes();
		sum.segmentation_ms += t.segmentation_ms, sum.initial_disparity_ms += t.initial_disparity_ms, sum.segments_ms += t.segments_ms;
		sum.plane_fit_ms += t.plane_fit_ms, sum.clustering_support_ms += t.clustering_support_ms, sum.cost_ms += t.cost_ms;
		sum.graph_cut_ms += t.graph_cut_ms, sum.refine_ms += t.refine_ms, sum.output_ms += t.output_ms, ++n;
	}
	const auto& t = ss.lastTimes();
	st.counters["cpu_ms_all_threads"] = 1000.0 * (std::clock() - cpu0) / CLOCKS_PER_SEC / n;  // process CPU time per frame
	st.counters["segmentation_ms"] = sum.segmentation_ms / n;
	st.counters["initial_cs_ms"] = sum.initial_disparity_ms / n;
	st.counters["segment_table_ms"] = sum.segments_ms / n;
	st.counters["plane_fit_ms"] = sum.plane_fit_ms / n;
	st.counters["support_cluster_ms"] = sum.clustering_support_ms / n;
	st.counters["cost_ms"] = sum.cost_ms / n;
	st.counters["graph_cut_ms"] = sum.graph_cut_ms / n;
	st.counters["refine_ms"] = sum.refine_ms / n;	 // step 7, 0 unless refine_band_px > 0
	st.counters["output_ms"] = sum.output_ms / n;
	st.counters["segments"] = t.segments;
	st.counters["planes"] = t.planes;
	setRate(st);
}
void BM_SS_World(benchmark::State& st) { runSS(st, true); }
BENCHMARK(BM_SS_World)->Unit(benchmark::kMillisecond)->UseRealTime();
void BM_SS_Disparity(benchmark::State& st) { runSS(st, false); }
BENCHMARK(BM_SS_Disparity)->Unit(benchmark::kMillisecond)->UseRealTime();
/** BM_SS_Disparity with step 7, boundary refinement (refine_band_px = 1, the Middlebury setting). */
void BM_SS_Disparity_Refine(benchmark::State& st) { runSS(st, false, 1); }
BENCHMARK(BM_SS_Disparity_Refine)->Unit(benchmark::kMillisecond)->UseRealTime();
}  // namespace

BENCHMARK_MAIN();
