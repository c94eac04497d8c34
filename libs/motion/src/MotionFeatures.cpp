// Steps 4-13 of Algorithm 1: ORB features in bands around the edges, matching per side,
// distances to the edge, histogram modes, delta_a / delta_b / delta_ab and the decision.
#include <algorithm>
#include <cmath>
#include <opencv2/core/hal/hal.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "MotionImpl.h"
#include "lsm/motion/HistogramMode.h"

namespace lsm::motion
{
void computeBandFeatures(FrameData& f, cv::ORB* orb, const Params& p)
{
	f.keypoints.clear();
	f.descriptors.release();
	if (f.segments.empty() || p.feature_type == "dense") return;
	cv::Mat mask = cv::Mat::zeros(f.grey.size(), CV_8UC1);
	const float band = static_cast<float>(p.band_px), ext = static_cast<float>(p.feature_search_px);
	for (const auto& s : f.segments)
	{
		const cv::Point2f a = s.a - ext * s.dir, b = s.b + ext * s.dir;
		const cv::Point corners[4] = {a + band * s.n, b + band * s.n, b - band * s.n, a - band * s.n};
		cv::fillConvexPoly(mask, corners, 4, cv::Scalar(255));
	}
	if (orb)
	{
		orb->detectAndCompute(f.grey, mask, f.keypoints, f.descriptors);
		return;
	}
	// Shi-Tomasi corners on the bands' bounding box only (the minimum-eigenvalue map is the cost).
	const cv::Rect box = cv::boundingRect(mask) & cv::Rect(0, 0, f.grey.cols, f.grey.rows);
	if (box.area() == 0) return;
	std::vector<cv::Point2f> pts;
	cv::goodFeaturesToTrack(f.smooth(box), pts, p.max_features, p.gftt_quality, p.gftt_min_distance_px, mask(box), 5);
	for (const auto& q : pts) f.keypoints.emplace_back(q + cv::Point2f(static_cast<float>(box.x), static_cast<float>(box.y)), 5.0f);
}

namespace
{
/** Matched feature pair of one edge side. */
struct Match
{
	int edge = 0;
	bool above = false;
	cv::Point2f x1, x2;
};

/** Keypoint indices of `f` in the band of `e` on each side, along-range [s0, s1]. */
void bandMembers(const FrameData& f, const Segment& e, float s0, float s1, const Params& p, std::vector<int>& above, std::vector<int>& below)
{
	above.clear(), below.clear();
	for (size_t k = 0; k < f.keypoints.size(); ++k)
	{
		const cv::Point2f& x = f.keypoints[k].pt;
		const float s = e.along(x), d = e.perp(x);
		if (s < s0 || s > s1 || std::abs(d) <= p.edge_margin_px || std::abs(d) > p.band_px) continue;
		(d > 0 ? above : below).push_back(static_cast<int>(k));
	}
	// At most max_features_per_side per side, spread evenly over the candidates (they are in
	// detection order, i.e. strongest first for both detectors, so keep a stride).
	for (auto* v : {&above, &below})
	{
		const size_t n = v->size(), cap = static_cast<size_t>(p.max_features_per_side);
		if (n <= cap) continue;
		std::vector<int> kept;
		for (size_t i = 0; i < cap; ++i) kept.push_back((*v)[i * n / cap]);
		v->swap(kept);
	}
}

/** Best-Hamming match in `cand2` of each keypoint in `cand1`, near its ground-predicted position. */
void matchSide(const FrameData& f1, const FrameData& f2, const cv::Matx33d& H12, const std::vector<int>& cand1, const std::vector<int>& cand2,
			   int edge, bool above, const Params& p, std::vector<Match>& out)
{
	const float r2 = static_cast<float>(p.feature_search_px * p.feature_search_px);
	const int bytes = f1.descriptors.cols;
	for (int i : cand1)
	{
		const cv::Point2f x1 = f1.keypoints[i].pt;
		const auto q = applyHomography(H12, cv::Point2d(x1.x, x1.y));
		if (!q) continue;
		const cv::Point2f pred(static_cast<float>(q->x), static_cast<float>(q->y));
		int best = -1, best_d = p.max_hamming + 1;
		for (int j : cand2)
		{
			const cv::Point2f d = f2.keypoints[j].pt - pred;
			if (d.dot(d) > r2) continue;
			const int h = cv::hal::normHamming(f1.descriptors.ptr<uint8_t>(i), f2.descriptors.ptr<uint8_t>(j), bytes);
			if (h < best_d) best_d = h, best = j;
		}
		if (best >= 0) out.push_back(Match{edge, above, x1, f2.keypoints[best].pt});
	}
}

/** KLT path: queues each I1 feature with its ground-predicted I2 position as a Match to track. */
void queueSide(const FrameData& f1, const cv::Matx33d& H12, const std::vector<int>& cand1, int edge, bool above, std::vector<Match>& out)
{
	for (int i : cand1)
	{
		const cv::Point2f x1 = f1.keypoints[i].pt;
		const auto q = applyHomography(H12, cv::Point2d(x1.x, x1.y));
		if (q) out.push_back(Match{edge, above, x1, cv::Point2f(static_cast<float>(q->x), static_cast<float>(q->y))});
	}
}

/** KLT path: I2 is warped into I1 by the ground homography (W(x) = I2(H12 x)), so that ground
 * points stand still and keep their shape; each feature is tracked I1 -> W by pyramidal
 * Lucas-Kanade from zero motion and back. Keeps tracks that moved at most feature_search_px and whose
 * round trip ends within max_fb_error_px; the I2 position is H12 of the tracked W position. */
void trackQueued(const FrameData& f1, const FrameData& f2, const cv::Matx33d& H12, const Params& p, std::vector<Match>& m)
{
	if (m.empty()) return;
	std::vector<cv::Point2f> p1;
	for (const auto& x : m) p1.push_back(x.x1);
	// Warp and track only inside the box around the features (plus window and search margin).
	const int margin = p.klt_window_px * (1 << p.klt_levels) + static_cast<int>(std::ceil(p.feature_search_px));
	const cv::Rect box = (cv::boundingRect(p1) + cv::Size(1, 1) - cv::Point(margin, margin) + cv::Size(2 * margin, 2 * margin)) &
						 cv::Rect(0, 0, f1.smooth.cols, f1.smooth.rows);
	const cv::Point2f off(static_cast<float>(box.x), static_cast<float>(box.y));
	const cv::Matx33d shift(1, 0, box.x, 0, 1, box.y, 0, 0, 1);
	cv::Mat warped;
	cv::warpPerspective(f2.smooth, warped, cv::Mat(H12 * shift), box.size(), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_REPLICATE);
	const cv::Mat i1 = f1.smooth(box);
	std::vector<cv::Point2f> q1, q2, back;
	for (const auto& x : p1) q1.push_back(x - off);
	q2 = q1, back = q1;
	std::vector<uint8_t> st, st_back;
	std::vector<float> err;
	const cv::Size win(p.klt_window_px, p.klt_window_px);
	const cv::TermCriteria crit(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 10, 0.01);
	cv::calcOpticalFlowPyrLK(i1, warped, q1, q2, st, err, win, p.klt_levels, crit, cv::OPTFLOW_USE_INITIAL_FLOW);
	cv::calcOpticalFlowPyrLK(warped, i1, q2, back, st_back, err, win, p.klt_levels, crit, cv::OPTFLOW_USE_INITIAL_FLOW);
	const float r2 = static_cast<float>(p.feature_search_px * p.feature_search_px), fb2 = static_cast<float>(p.max_fb_error_px * p.max_fb_error_px);
	std::vector<Match> kept;
	for (size_t i = 0; i < m.size(); ++i)
	{
		const cv::Point2f moved = q2[i] - q1[i], fb = back[i] - q1[i];
		if (!st[i] || !st_back[i] || moved.dot(moved) > r2 || fb.dot(fb) > fb2) continue;
		const auto x2 = applyHomography(H12, cv::Point2d(q2[i].x + off.x, q2[i].y + off.y));
		if (!x2) continue;
		kept.push_back(m[i]);
		kept.back().x2 = cv::Point2f(static_cast<float>(x2->x), static_cast<float>(x2->y));
	}
	m.swap(kept);
}

/** One Lucas-Kanade step from each I2 match position; drops pairs it loses or moves > 2 px. */
void refineSubpixel(const FrameData& f1, const FrameData& f2, const Params& p, std::vector<Match>& m)
{
	if (m.empty()) return;
	std::vector<cv::Point2f> p1, p2;
	for (const auto& x : m) p1.push_back(x.x1), p2.push_back(x.x2);
	std::vector<uint8_t> status;
	std::vector<float> err;
	cv::calcOpticalFlowPyrLK(f1.smooth, f2.smooth, p1, p2, status, err, cv::Size(p.klt_window_px, p.klt_window_px), 0,
							 cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 10, 0.01), cv::OPTFLOW_USE_INITIAL_FLOW);
	std::vector<Match> kept;
	for (size_t i = 0; i < m.size(); ++i)
	{
		const cv::Point2f d = p2[i] - m[i].x2;
		if (!status[i] || d.dot(d) > 4.0f) continue;
		kept.push_back(m[i]);
		kept.back().x2 = p2[i];
	}
	m.swap(kept);
}

/** Steps 7-8 for one side: delta from the matched pairs (see MotionDropOffDetector.h). */
std::optional<double> sideDelta(const std::vector<const Match*>& ms, const Segment& e1, const Segment& e2, const cv::Matx33d& H12, const Params& p)
{
	if (ms.empty()) return std::nullopt;
	std::vector<double> d1, d2, residual;
	for (const Match* m : ms)
	{
		// Distances from the edge, positive away from it on either side.
		const double sgn = m->above ? 1.0 : -1.0;
		const auto g = applyHomography(H12, cv::Point2d(m->x1.x, m->x1.y));
		if (!g) continue;
		d1.push_back(sgn * e1.perp(m->x1));
		d2.push_back(sgn * e2.perp(m->x2));
		// Ground residual along I2's edge normal ("up"), the same sign convention on both sides, so that
		// an error common to all points (pose, calibration) cancels in delta_a - delta_b.
		residual.push_back((cv::Point2f(static_cast<float>(g->x), static_cast<float>(g->y)) - m->x2).dot(e2.n));
	}
	if (d1.empty()) return std::nullopt;
	if (p.ground_compensation) return histogramMode(residual, p.histogram_bin_px);
	const auto m1 = histogramMode(d1, p.histogram_bin_px), m2 = histogramMode(d2, p.histogram_bin_px);
	return std::abs(*m1 - *m2);
}
}  // namespace

EdgeObservation edgeObservation(const Segment& e1, const Segment& e2, const EdgeMatch& m, const cv::Matx33d& H12, const cv::Matx33d& H_inf)
{
	EdgeObservation o;
	o.segment = m.i1;
	const cv::Point2d mid(e1.at(0.5f * (m.s0 + m.s1)));
	const auto q = applyHomography(H12, mid), q_inf = applyHomography(H_inf, mid);
	if (q && q_inf) o.ground_parallax_px = std::hypot(q->x - q_inf->x, q->y - q_inf->y);
	o.image_a = e1.a, o.image_b = e1.b, o.image2_a = e2.a, o.image2_b = e2.b;
	o.ground_map = mrpt::math::TSegment2D(e1.ground_a, e1.ground_b);
	o.edge_ncc = m.ncc;
	return o;
}

void decideEdge(EdgeObservation& o, double da, double db, const FrameData& f1, const FrameData& f2, const Segment& e1, double ground_offset_px, const Params& p)
{
	o.measured = true;
	if (p.ground_compensation)
	{
		// Approaching the edge (closer in I1 than in I2) reveals regions beyond it: +1; receding: -1.
		const double mx = 0.5 * (e1.ground_a.x + e1.ground_b.x), my = 0.5 * (e1.ground_a.y + e1.ground_b.y);
		const double d1 = std::hypot(mx - f1.T_map_robot.x(), my - f1.T_map_robot.y()), d2 = std::hypot(mx - f2.T_map_robot.x(), my - f2.T_map_robot.y());
		const double approach = d1 < d2 ? 1.0 : -1.0;
		o.delta_a_px = approach * da, o.delta_b_px = approach * db;
	}
	else
		o.delta_a_px = da, o.delta_b_px = db;
	o.delta_ab_px = o.delta_a_px - o.delta_b_px;
	o.below_offset_px = db - ground_offset_px;
	// A drop-off's lip and the surface below it in the image are ground: with ground compensation
	// they must move as the frame's ground does (this rejects e.g. the top of a low wall, whose
	// face below the edge moves faster than the ground and makes delta_b negative).
	const double below = std::abs(o.below_offset_px);
	const bool below_is_ground = !p.ground_compensation ||
								 (below <= p.max_below_offset_px && (p.below_parallax_ratio <= 0 || below <= p.below_parallax_ratio * o.ground_parallax_px));
	// The lower surface beyond a drop of height h lags the ground by about ground_parallax * h /
	// (camera height + h), and a relative pose error leaves an error that grows with the parallax
	// too: near edges, whose ground moves fast, need more; below min_ground_parallax_px the
	// translation over the gap is too small to tell heights apart at all.
	const double threshold = std::max(p.delta_ab_threshold_px, p.delta_ab_parallax_ratio * o.ground_parallax_px);
	o.occluding = o.delta_ab_px > threshold && below_is_ground && o.ground_parallax_px >= p.min_ground_parallax_px;
}

std::vector<EdgeObservation> measureEdges(const FrameData& f1, const FrameData& f2, const cv::Matx33d& H12, const std::vector<EdgeMatch>& em,
										  const Params& p, double& ground_offset_px)
{
	if (p.feature_type == "dense") return measureEdgesDense(f1, f2, H12, em, p, ground_offset_px);
	ground_offset_px = 0;
	const bool orb = p.feature_type == "orb";
	std::vector<Match> matches;
	std::vector<int> a1, b1, a2, b2;
	for (size_t k = 0; k < em.size(); ++k)
	{
		const Segment& e1 = f1.segments[em[k].i1];
		const Segment& e2 = f2.segments[em[k].i2];
		bandMembers(f1, e1, em[k].s0, em[k].s1, p, a1, b1);
		// The overlap's range along I2's segment, widened by the search radius.
		const auto qa = applyHomography(H12, cv::Point2d(e1.at(em[k].s0).x, e1.at(em[k].s0).y));
		const auto qb = applyHomography(H12, cv::Point2d(e1.at(em[k].s1).x, e1.at(em[k].s1).y));
		if (!qa || !qb) continue;
		const float ta = e2.along(cv::Point2f(static_cast<float>(qa->x), static_cast<float>(qa->y)));
		const float tb = e2.along(cv::Point2f(static_cast<float>(qb->x), static_cast<float>(qb->y)));
		const float ext = static_cast<float>(p.feature_search_px);
		if (orb) bandMembers(f2, e2, std::min(ta, tb) - ext, std::max(ta, tb) + ext, p, a2, b2);
		if (orb)
		{
			matchSide(f1, f2, H12, a1, a2, static_cast<int>(k), true, p, matches);
			matchSide(f1, f2, H12, b1, b2, static_cast<int>(k), false, p, matches);
		}
		else
		{
			queueSide(f1, H12, a1, static_cast<int>(k), true, matches);
			queueSide(f1, H12, b1, static_cast<int>(k), false, matches);
		}
	}
	if (!orb)
		trackQueued(f1, f2, H12, p, matches);
	else if (p.subpixel_refine)
		refineSubpixel(f1, f2, p, matches);

	std::vector<std::vector<const Match*>> above(em.size()), below(em.size());
	for (const auto& m : matches) (m.above ? above : below)[m.edge].push_back(&m);
	// The frame's ground offset: median residual of every tracked feature (most lie on the ground),
	// i.e. the image motion error common to the frame (pose, calibration).
	std::vector<double> all;
	for (const auto& m : matches)
	{
		const auto g = applyHomography(H12, cv::Point2d(m.x1.x, m.x1.y));
		if (g) all.push_back((cv::Point2f(static_cast<float>(g->x), static_cast<float>(g->y)) - m.x2).dot(f2.segments[em[m.edge].i2].n));
	}
	if (!all.empty())
	{
		std::nth_element(all.begin(), all.begin() + all.size() / 2, all.end());
		ground_offset_px = all[all.size() / 2];
	}
	std::vector<EdgeObservation> out;
	const cv::Matx33d H_inf = infiniteHomography(f1.cam, f2.cam);
	for (size_t k = 0; k < em.size(); ++k)
	{
		const Segment& e1 = f1.segments[em[k].i1];
		const Segment& e2 = f2.segments[em[k].i2];
		EdgeObservation o = edgeObservation(e1, e2, em[k], H12, H_inf);
		o.matches_above = static_cast<int>(above[k].size());
		o.matches_below = static_cast<int>(below[k].size());
		if (o.matches_above >= p.min_feature_matches && o.matches_below >= p.min_feature_matches)
		{
			const auto sa = sideDelta(above[k], e1, e2, H12, p), sb = sideDelta(below[k], e1, e2, H12, p);
			if (sa && sb) decideEdge(o, *sa, *sb, f1, f2, e1, ground_offset_px, p);
		}
		out.push_back(o);
	}
	return out;
}
}  // namespace lsm::motion

