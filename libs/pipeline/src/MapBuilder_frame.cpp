// MapBuilder: one stereo frame through the pipeline, the safety analysis, overlays.
#include <mrpt/obs/CObservationStereoImages.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "MapBuilderImpl.h"
#include "lsm/core/FileUtils.h"
#include "lsm/maps/CLogOddsVoxelMap.h"
#include "lsm/maps/CSafetyGridMap.h"
#include "lsm/pipeline/MapBuilder.h"

namespace lsm::pipeline
{
void MapBuilder::processFrame(const Pending& f, const mrpt::poses::CPose3D& T)
{
	StageTimer::Scope total(timer_, "frame_total");
	stereo::RectifiedStereoPair pair;
	try
	{
		{
			StageTimer::Scope s(timer_, "image_wait");	// decoding overlaps the wait for the pose
			if (f.loaded.valid()) f.loaded.get();
		}
		StageTimer::Scope s(timer_, "rectify");
		pair = impl_->rectifier.prepare(*f.obs);
	}
	catch (const std::exception& e)
	{
		throw FrameError("stereo frame " + std::to_string(f.frame) + ": " + e.what());
	}
	cv::Mat disparity;
	{
		StageTimer::Scope s(timer_, "disparity");
		impl_->disparity->compute(pair.left, pair.right, disparity);
	}
	sum_valid_ += static_cast<double>(cv::countNonZero(disparity >= 0)) / std::max<size_t>(1, disparity.total());
	stereo::StereoPoints pts;
	{
		StageTimer::Scope s(timer_, "points");
		impl_->to_points->computeInMap(disparity, pair.rig, T, pts);
	}
	{
		StageTimer::Scope s(timer_, "voxel_insert");
		voxels_->recentre(T.x() + std::cos(T.yaw()) * p_.window_ahead_m, T.y() + std::sin(T.yaw()) * p_.window_ahead_m);
		voxels_->insertPointCloud(pts.points, mrpt::math::TPoint3D(pts.origin.x, pts.origin.y, pts.origin.z));
	}
	sum_points_ += static_cast<double>(pts.size());
	frame_poses_.push_back({f.t, T});
	last_pose_ = T;
	last_frame_ = f.frame;
	if (++since_safety_ >= p_.safety_every_n) runSafety(T, f.frame);
	if (!overlay_dir_.empty()) writeOverlay(f.frame, pair.left, pts.points, pts.pixels);
	f.obs->imageLeft.unload();	// external images: free the pixels, the file stays
	f.obs->imageRight.unload();
	if (on_frame_) on_frame_(f.frame, f.t, T);
}

void MapBuilder::runSafety(const mrpt::poses::CPose3D& T, int frame)
{
	StageTimer::Scope s(timer_, "safety");
	const auto cols = safety::SafetyAnalyzer::extractColumns(*voxels_);
	auto analysis = impl_->analyzer.analyze(cols, T.x(), T.y(), T.z());
	local_ = std::move(analysis.map);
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
