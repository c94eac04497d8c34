// MapBuilder: one stereo frame through the pipeline, the safety analysis, overlays.
#include <mrpt/obs/CObservationStereoImages.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "MapBuilderImpl.h"
#include "lsm/core/FileUtils.h"
#include "lsm/maps/CEvidenceVoxelMap.h"
#include "lsm/maps/CLogOddsVoxelMap.h"
#include "lsm/maps/CMotionDropOffGrid.h"
#include "lsm/safety/MotionFusion.h"
#include "lsm/maps/CSafetyGridMap.h"
#include "lsm/pipeline/MapBuilder.h"

namespace lsm::pipeline
{
namespace
{
double msSince(std::chrono::steady_clock::time_point t0)
{
	return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

std::shared_ptr<MapBuilder::Prepared> MapBuilder::prepareFrame(const std::shared_ptr<mrpt::obs::CObservationStereoImages>& obs, size_t worker)
{
	// Runs on a background thread, one frame at a time per worker (see last_jobs_); touches only
	// that worker's rectifier and disparity method, which nothing else uses.
	auto& wk = impl_->workers[worker];
	auto p = std::make_shared<Prepared>();
	auto t0 = std::chrono::steady_clock::now();
	obs->imageLeft.forceLoad();
	if (obs->hasImageRight) obs->imageRight.forceLoad();
	p->image_ms = msSince(t0);
	t0 = std::chrono::steady_clock::now();
	p->pair = wk.rectifier.prepare(*obs);
	p->rectify_ms = msSince(t0);
	if (uses_stereo_)
	{
		t0 = std::chrono::steady_clock::now();
		wk.disparity->setRig(p->pair.rig);	// ss: world planes in the robot frame
		wk.disparity->compute(p->pair.left, p->pair.right, p->disparity);
		p->max_disparity_px = wk.disparity->maxDisparityPx();
		p->disparity_ms = msSince(t0);
		if (wk.ss) p->ss_times = wk.ss->lastTimes(), p->kinds = wk.ss->planeKindMask().clone();
	}
	return p;
}

void MapBuilder::processFrame(const Pending& f, const mrpt::poses::CPose3D& T)
{
	StageTimer::Scope total(timer_, "frame_total");
	std::shared_ptr<Prepared> prep;
	try
	{
		StageTimer::Scope s(timer_, "prepare_wait");  // what the background job did not hide
		prep = f.prepared.get();
	}
	catch (const std::exception& e)
	{
		throw FrameError("stereo frame " + std::to_string(f.frame) + ": " + e.what());
	}
	timer_.add("image_load", prep->image_ms);
	timer_.add("rectify", prep->rectify_ms);
	const auto& pair = prep->pair;
	if (uses_md_)
	{
		StageTimer::Scope s(timer_, "motion");
		const auto r = impl_->md->processFrame(pair.left, pair.rig, T);
		const auto edges = r.occludingGroundSegments();
		occluding_edges_ += static_cast<long>(edges.size());
		motion_->insertEdges(edges);  // every frame, also without edges (the grid counts frames)
		timer_.add("md_edges", r.timings.edges_ms);
		timer_.add("md_filter", r.timings.filter_ms);
		timer_.add("md_features", r.timings.features_ms);
		timer_.add("md_edge_match", r.timings.edge_match_ms);
		timer_.add("md_feature_match", r.timings.feature_match_ms);
	}
	stereo::StereoPoints pts;
	if (uses_stereo_) stereoFrame(*prep, T, pts);
	frame_poses_.push_back({f.t, T});
	last_pose_ = T;
	last_frame_ = f.frame;
	if (++since_safety_ >= p_.safety_every_n) runSafety(T, f.frame);
	if (!overlay_dir_.empty()) writeOverlay(f.frame, pair.left, pts.points, pts.pixels);
	f.obs->imageLeft.unload();	// external images: free the pixels, the file stays
	f.obs->imageRight.unload();
	if (on_frame_) on_frame_(f.frame, f.t, T);
}

void MapBuilder::stereoFrame(const Prepared& prep, const mrpt::poses::CPose3D& T, stereo::StereoPoints& pts)
{
	const cv::Mat& disparity = prep.disparity;
	const auto& pair = prep.pair;
	timer_.add("disparity", prep.disparity_ms);
	max_disparity_px_ = prep.max_disparity_px;
	if (max_disparity_px_ > 0) nearest_depth_m_ = pair.rig.depthFromDisparity(max_disparity_px_);
	sum_valid_ += static_cast<double>(cv::countNonZero(disparity >= 0)) / std::max<size_t>(1, disparity.total());
	{
		StageTimer::Scope s(timer_, "points");
		impl_->to_points->computeInMap(disparity, pair.rig, T, pts);
	}
	if (uses_ss_) recordSsTimes(prep);
	const double cx = T.x() + std::cos(T.yaw()) * p_.window_ahead_m, cy = T.y() + std::sin(T.yaw()) * p_.window_ahead_m;
	if (uses_ss_)
	{
		StageTimer::Scope s(timer_, "evidence_insert");
		// Plane kind of each point's pixel (SS output): 1 horizontal, 2 vertical (CEvidenceVoxelMap codes).
		const cv::Mat& kind = prep.kinds;
		auto& kinds = impl_->kinds;
		kinds.resize(pts.pixels.size());
		for (size_t i = 0; i < pts.pixels.size(); ++i) kinds[i] = kind.empty() ? 0 : kind.ptr<uint8_t>()[pts.pixels[i]];
		evidence_->recentre(cx, cy, p_.window_recentre_m);
		evidence_->insertFrame(pts.points, kinds);
	}
	else
	{
		StageTimer::Scope s(timer_, "voxel_insert");
		voxels_->recentre(cx, cy, p_.window_recentre_m);
		voxels_->insertPointCloud(pts.points, mrpt::math::TPoint3D(pts.origin.x, pts.origin.y, pts.origin.z));
	}
	sum_points_ += static_cast<double>(pts.size());
}

void MapBuilder::recordSsTimes(const Prepared& prep)
{
	const auto& t = prep.ss_times;
	timer_.add("ss_segmentation", t.segmentation_ms);
	timer_.add("ss_initial_disparity", t.initial_disparity_ms);
	timer_.add("ss_segments", t.segments_ms);
	timer_.add("ss_plane_fit", t.plane_fit_ms);
	timer_.add("ss_clustering_support", t.clustering_support_ms);
	timer_.add("ss_cost", t.cost_ms);
	timer_.add("ss_graph_cut", t.graph_cut_ms);
	timer_.add("ss_refine", t.refine_ms);	 // step 7 (about 0 with [stereo_ss] refine_band_px = 0: the labels pass through)
	timer_.add("ss_output", t.output_ms);
}

void MapBuilder::runSafety(const mrpt::poses::CPose3D& T, int frame)
{
	StageTimer::Scope s(timer_, "safety");
	if (!uses_stereo_)
		local_ = motion_->asLabelMap();	 // md alone: DROP_OFF_EDGE where the motion grid says so
	else if (p_.safety_rules == "projection")
		local_ = uses_ss_ ? impl_->projection.project(*evidence_, T.z())	 // §VI rules, ground = the robot's level
						  : impl_->projection.project(*voxels_, T.z());
	else
	{
		// 2009 analysis: on the log-odds voxels (cs) or on the two evidence grids (ss)
		const auto cols = [&] {
			StageTimer::Scope c(timer_, "safety_columns");
			return uses_ss_ ? safety::SafetyAnalyzer::extractColumns(*evidence_) : safety::SafetyAnalyzer::extractColumns(*voxels_);
		}();
		StageTimer::Scope a(timer_, "safety_analysis");
		const bool memory = impl_->analyzer.params.prior_seed_fraction > 0;
		auto analysis = impl_->analyzer.analyze(cols, T.x(), T.y(), T.z(), memory ? &impl_->reach_memory : nullptr);
		if (memory) impl_->reach_memory.record(analysis);
		local_ = std::move(analysis.map);
	}
	StageTimer::Scope u(timer_, "safety_update");
	if (uses_md_ && uses_stereo_)
	{
		// §VI-2: GROUND under the motion grid's drop-offs becomes DROP_OFF_EDGE, in the window and
		// (again after the update, which overwrites labels) in the run's map.
		safety::fuseMotionDropOffs(local_, *motion_);
		safety_->update(local_, frame);
		safety::fuseMotionDropOffs(*safety_, *motion_, frame);
	}
	else
		safety_->update(local_, frame);
	since_safety_ = 0;
}

void MapBuilder::writeOverlay(int frame, const cv::Mat& left, const std::vector<mrpt::math::TPoint3Df>& pts, const std::vector<int32_t>& pixels) const
{
	ensureWritableDirectory(overlay_dir_);
	cv::Mat labels(left.rows, left.cols, CV_8UC1, cv::Scalar(0));
	cv::Mat overlay;
	if (left.channels() == 1)
		cv::cvtColor(left, overlay, cv::COLOR_GRAY2BGR);
	else
		overlay = left.clone();
	// The points come from every step_px-th row and column: each one labels its step x step
	// block, so every pixel with a match gets a code (DESIGN §2), not one pixel in step^2.
	const int w = left.cols, step = impl_->to_points->parameters().step_px;
	const cv::Rect image(0, 0, left.cols, left.rows);
	for (size_t i = 0; i < pts.size(); ++i)
	{
		const Label l = safety_->labelAt(pts[i].x, pts[i].y);
		const cv::Rect block = cv::Rect(pixels[i] % w, pixels[i] / w, step, step) & image;
		labels(block).setTo(code(l));
		if (!isUnsafe(l)) continue;
		const Rgb tint = l == Label::AboveGround ? Rgb{230, 40, 40} : l == Label::BelowGround ? Rgb{40, 80, 230} : Rgb{250, 200, 0};
		for (int r = block.y; r < block.y + block.height; ++r)
			for (int c = block.x; c < block.x + block.width; ++c)
			{
				auto& px = overlay.at<cv::Vec3b>(r, c);
				px = cv::Vec3b(static_cast<uint8_t>((px[0] + tint.b) / 2), static_cast<uint8_t>((px[1] + tint.g) / 2),
							   static_cast<uint8_t>((px[2] + tint.r) / 2));
			}
	}
	char name[32];
	std::snprintf(name, sizeof(name), "%06d", frame);
	const std::filesystem::path d(overlay_dir_);
	writeFileAtomically((d / (std::string(name) + "_labels.png")).string(), [&](const std::string& tmp) {
		if (!cv::imwrite(tmp, labels)) throw std::runtime_error("cannot write overlay '" + tmp + "'");
	});
	writeFileAtomically((d / (std::string(name) + "_overlay.jpg")).string(), [&](const std::string& tmp) {
		if (!cv::imwrite(tmp, overlay, {cv::IMWRITE_JPEG_QUALITY, 85})) throw std::runtime_error("cannot write overlay '" + tmp + "'");
	});
}
}  // namespace lsm::pipeline
