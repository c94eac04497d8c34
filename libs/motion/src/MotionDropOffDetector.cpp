// MotionDropOffDetector: the frame history and the per-frame orchestration of Algorithm 1.
#include "lsm/motion/MotionDropOffDetector.h"

#include <mrpt/math/wrap2pi.h>

#include <chrono>
#include <cmath>
#include <deque>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "MotionImpl.h"
#include "lsm/core/Trajectory.h"

namespace lsm::motion
{
const char* statusName(FrameStatus s)
{
	switch (s)
	{
		case FrameStatus::Ok: return "ok";
		case FrameStatus::NoPredecessor: return "no_predecessor";
		case FrameStatus::NoMotion: return "no_motion";
		case FrameStatus::PureRotation: return "pure_rotation";
		case FrameStatus::NoEdges: return "no_edges";
		case FrameStatus::NoMatchedEdges: return "no_matched_edges";
	}
	return "?";
}

std::vector<mrpt::math::TSegment2D> FrameResult::occludingGroundSegments() const
{
	std::vector<mrpt::math::TSegment2D> out;
	for (const auto& e : edges)
		if (e.occluding) out.push_back(e.ground_map);
	return out;
}

size_t FrameResult::occludingCount() const
{
	size_t n = 0;
	for (const auto& e : edges) n += e.occluding ? 1 : 0;
	return n;
}

struct MotionDropOffDetector::Impl
{
	cv::Ptr<cv::ximgproc::FastLineDetector> fld;
	cv::Ptr<cv::ORB> orb;
	std::deque<std::shared_ptr<FrameData>> history;
	int next_frame = 0;
};

namespace
{
using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point& t)
{
	const auto now = Clock::now();
	const double ms = std::chrono::duration<double, std::milli>(now - t).count();
	t = now;
	return ms;
}

void checkInput(const cv::Mat& image, const stereo::StereoRig& rig, const mrpt::poses::CPose3D& T_map_robot, int frame)
{
	const std::string where = "MotionDropOffDetector: frame " + std::to_string(frame) + ": ";
	if (image.empty()) throw std::invalid_argument(where + "empty image");
	if (image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3)) throw std::invalid_argument(where + "image must be 8-bit grey or BGR");
	if (rig.width > 0 && (image.cols != rig.width || image.rows != rig.height))
		throw std::invalid_argument(where + "image is " + std::to_string(image.cols) + "x" + std::to_string(image.rows) + " but the rig says " +
									std::to_string(rig.width) + "x" + std::to_string(rig.height));
	if (!(rig.fx > 0 && rig.fy > 0)) throw std::invalid_argument(where + "rig focal lengths must be > 0");
	if (!isFinitePose(T_map_robot) || !isFinitePose(rig.T_robot_cam)) throw std::invalid_argument(where + "non-finite pose");
}
}  // namespace

MotionDropOffDetector::MotionDropOffDetector(const Parameters& p) : p_(p), impl_(std::make_unique<Impl>())
{
	p_.validate("motion");
	impl_->fld = cv::ximgproc::createFastLineDetector(p_.min_edge_length_px, static_cast<float>(p_.line_fit_tolerance_px), p_.canny_low, p_.canny_high, 3, false);
	const int patch = 19;
	if (p_.feature_type == "orb") impl_->orb = cv::ORB::create(p_.max_features, 1.2f, 1, patch, 0, 2, cv::ORB::HARRIS_SCORE, patch, p_.orb_fast_threshold);
}

MotionDropOffDetector::MotionDropOffDetector() : MotionDropOffDetector(Parameters()) {}

MotionDropOffDetector::~MotionDropOffDetector() = default;

void MotionDropOffDetector::reset()
{
	impl_->history.clear();
	impl_->next_frame = 0;
}

FrameResult MotionDropOffDetector::processFrame(const cv::Mat& image, const stereo::StereoRig& rig, const mrpt::poses::CPose3D& T_map_robot)
{
	const int frame = impl_->next_frame;
	checkInput(image, rig, T_map_robot, frame);
	auto& hist = impl_->history;
	if (!hist.empty() && hist.back()->grey.size() != image.size())
		throw std::invalid_argument("MotionDropOffDetector: frame " + std::to_string(frame) + " has a different image size than frame " +
									std::to_string(hist.back()->index));
	++impl_->next_frame;
	FrameResult r;
	r.frame = frame;
	const auto t_start = Clock::now();
	auto t = t_start;

	// Steps 1, 2, 4-5 for the new frame (kept for when it becomes I2).
	auto f = std::make_shared<FrameData>();
	f->index = frame;
	if (image.channels() == 3)
		cv::cvtColor(image, f->grey, cv::COLOR_BGR2GRAY);
	else
		f->grey = image.clone();
	f->cam = GroundCamera(rig, T_map_robot);
	f->T_map_robot = T_map_robot;
	if (p_.blur_sigma_px > 0)
		cv::GaussianBlur(f->grey, f->smooth, cv::Size(0, 0), p_.blur_sigma_px);
	else
		f->smooth = f->grey;
	f->segments = detectSegments(f->smooth, *impl_->fld);
	r.timings.edges_ms = msSince(t);
	filterSegments(f->segments, f->cam, T_map_robot, p_);
	r.timings.filter_ms = msSince(t);
	computeBandFeatures(*f, impl_->orb.get(), p_);
	r.timings.features_ms = msSince(t);
	r.candidate_edges = static_cast<int>(f->segments.size());
	hist.push_back(f);
	const int long_gap = p_.long_frame_gap > p_.frame_gap ? p_.long_frame_gap : 0;
	while (static_cast<int>(hist.size()) > std::max(p_.frame_gap, long_gap) + 1) hist.pop_front();

	auto finish = [&](FrameStatus s) {
		r.status = s;
		r.timings.total_ms = std::chrono::duration<double, std::milli>(Clock::now() - t_start).count();
		return r;
	};
	if (static_cast<int>(hist.size()) < p_.frame_gap + 1) return finish(FrameStatus::NoPredecessor);
	const FrameData& f2 = *hist[hist.size() - 1 - p_.frame_gap];
	r.frame2 = f2.index;
	const mrpt::poses::CPose3D rel = T_map_robot - f2.T_map_robot;
	if (rel.norm() < p_.min_translation_m)
	{
		const double turned = std::abs(mrpt::math::wrapToPi(T_map_robot.yaw() - f2.T_map_robot.yaw()));
		return finish(turned > 1e-3 ? FrameStatus::PureRotation : FrameStatus::NoMotion);
	}
	if (f->segments.empty() || f2.segments.empty()) return finish(FrameStatus::NoEdges);

	// Step 3 and steps 6-13.
	const cv::Matx33d H12 = groundHomography(f->cam, f2.cam);
	const auto em = matchEdges(*f, f2, H12, p_);
	r.timings.edge_match_ms = msSince(t);
	if (em.empty()) return finish(FrameStatus::NoMatchedEdges);
	r.edges = measureEdges(*f, f2, H12, em, p_, r.ground_offset_px);
	// The long gap: edges of I1 this pair could not decide (parallax below min_ground_parallax_px,
	// or a side not measured) are measured again against the frame long_frame_gap earlier, whose
	// larger translation gives far edges a usable parallax. At most one observation per I1 segment
	// is decided, so the motion grid still counts an edge once per frame.
	if (long_gap > 0 && static_cast<int>(hist.size()) >= long_gap + 1)
	{
		const FrameData& f3 = *hist.front();
		std::vector<char> decided(f->segments.size(), 0);
		for (const auto& e : r.edges)
			if (e.measured && e.ground_parallax_px >= p_.min_ground_parallax_px) decided[e.segment] = 1;
		const cv::Matx33d H13 = groundHomography(f->cam, f3.cam);
		std::vector<EdgeMatch> em3;
		for (const auto& m : matchEdges(*f, f3, H13, p_))
			if (!decided[m.i1]) em3.push_back(m);
		if (!em3.empty() && (T_map_robot - f3.T_map_robot).norm() >= p_.min_translation_m && !f3.segments.empty())
		{
			double offset3 = 0;
			for (auto& e : measureEdges(*f, f3, H13, em3, p_, offset3))
			{
				e.long_gap = true;
				r.edges.push_back(e);
			}
		}
	}
	r.timings.feature_match_ms = msSince(t);
	return finish(FrameStatus::Ok);
}
}  // namespace lsm::motion
