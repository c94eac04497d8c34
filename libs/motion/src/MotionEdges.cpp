// Steps 1-3 of Algorithm 1: line segments, slope and range filter, matching across I1 and I2.
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "MotionImpl.h"

namespace lsm::motion
{
Segment::Segment(const cv::Point2f& p, const cv::Point2f& q) : a(p.x <= q.x ? p : q), b(p.x <= q.x ? q : p)
{
	const cv::Point2f d = b - a;
	length = std::sqrt(d.dot(d));
	dir = length > 0 ? d * (1.0f / length) : cv::Point2f(1, 0);
	n = cv::Point2f(dir.y, -dir.x);	 // dir.x >= 0, so n.y <= 0: up in the image
}

float sampleBilinear(const cv::Mat& g, float x, float y)
{
	x = std::clamp(x, 0.0f, static_cast<float>(g.cols - 1) - 1e-3f);
	y = std::clamp(y, 0.0f, static_cast<float>(g.rows - 1) - 1e-3f);
	const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
	const float fx = x - x0, fy = y - y0;
	const uint8_t* r0 = g.ptr<uint8_t>(y0);
	const uint8_t* r1 = g.ptr<uint8_t>(std::min(y0 + 1, g.rows - 1));
	const int x1 = std::min(x0 + 1, g.cols - 1);
	return (1 - fy) * ((1 - fx) * r0[x0] + fx * r0[x1]) + fy * ((1 - fx) * r1[x0] + fx * r1[x1]);
}

std::vector<Segment> detectSegments(const cv::Mat& smooth, cv::ximgproc::FastLineDetector& fld)
{
	std::vector<cv::Vec4f> lines;
	fld.detect(smooth, lines);
	std::vector<Segment> out;
	out.reserve(lines.size());
	for (const auto& l : lines) out.emplace_back(cv::Point2f(l[0], l[1]), cv::Point2f(l[2], l[3]));
	return out;
}

void filterSegments(std::vector<Segment>& segs, const GroundCamera& cam, const mrpt::poses::CPose3D& T_map_robot, const Params& p)
{
	const double max_slope = std::tan(p.max_edge_slope_deg * M_PI / 180.0);
	const double r2 = p.max_range_m * p.max_range_m;
	auto inRange = [&](const mrpt::math::TPoint2D& g) {
		const double dx = g.x - T_map_robot.x(), dy = g.y - T_map_robot.y();
		return dx * dx + dy * dy <= r2;
	};
	std::vector<Segment> kept;
	for (auto& s : segs)
	{
		if (s.length < p.min_edge_length_px) continue;
		if (std::abs(s.dir.y) > max_slope * std::abs(s.dir.x) + 1e-9) continue;
		const auto ga = cam.pixelToGround(s.a.x, s.a.y), gb = cam.pixelToGround(s.b.x, s.b.y);
		if (!ga || !gb || !inRange(*ga) || !inRange(*gb)) continue;
		s.ground_a = *ga, s.ground_b = *gb;
		kept.push_back(s);
	}
	segs.swap(kept);
}

namespace
{
/** NCC of two strips across the edges, sampled along the overlap of I1's segment s1 in [s0, s1e]
 * and at the ground-mapped, foot-projected positions on I2's segment. */
double stripNcc(const FrameData& f1, const Segment& e1, const FrameData& f2, const Segment& e2, const cv::Matx33d& H12, float s0, float s1e, int half)
{
	const int samples = std::max(8, static_cast<int>((s1e - s0) / 2));
	std::vector<float> v1, v2;
	v1.reserve(samples * (2 * half + 1));
	v2.reserve(samples * (2 * half + 1));
	for (int i = 0; i < samples; ++i)
	{
		const float s = s0 + (s1e - s0) * (i + 0.5f) / samples;
		const cv::Point2f p1 = e1.at(s);
		const auto q = applyHomography(H12, cv::Point2d(p1.x, p1.y));
		if (!q) return -1;
		const cv::Point2f p2 = e2.at(e2.along(cv::Point2f(static_cast<float>(q->x), static_cast<float>(q->y))));
		for (int k = -half; k <= half; ++k)
		{
			v1.push_back(sampleBilinear(f1.smooth, p1.x + k * e1.n.x, p1.y + k * e1.n.y));
			v2.push_back(sampleBilinear(f2.smooth, p2.x + k * e2.n.x, p2.y + k * e2.n.y));
		}
	}
	double m1 = 0, m2 = 0;
	for (size_t i = 0; i < v1.size(); ++i) m1 += v1[i], m2 += v2[i];
	m1 /= v1.size(), m2 /= v2.size();
	double c = 0, a = 0, b = 0;
	for (size_t i = 0; i < v1.size(); ++i) c += (v1[i] - m1) * (v2[i] - m2), a += (v1[i] - m1) * (v1[i] - m1), b += (v2[i] - m2) * (v2[i] - m2);
	return a > 1e-6 && b > 1e-6 ? c / std::sqrt(a * b) : -1;
}
}  // namespace

std::vector<EdgeMatch> matchEdges(const FrameData& f1, const FrameData& f2, const cv::Matx33d& H12, const Params& p)
{
	const float cos_max = static_cast<float>(std::cos(p.edge_match_max_angle_deg * M_PI / 180.0));
	std::vector<EdgeMatch> out;
	for (size_t i = 0; i < f1.segments.size(); ++i)
	{
		const Segment& e1 = f1.segments[i];
		const auto pa = applyHomography(H12, cv::Point2d(e1.a.x, e1.a.y)), pb = applyHomography(H12, cv::Point2d(e1.b.x, e1.b.y));
		if (!pa || !pb) continue;
		const Segment pred(cv::Point2f(static_cast<float>(pa->x), static_cast<float>(pa->y)), cv::Point2f(static_cast<float>(pb->x), static_cast<float>(pb->y)));
		if (pred.length < 1) continue;
		EdgeMatch best;
		best.ncc = -2;
		for (size_t j = 0; j < f2.segments.size(); ++j)
		{
			const Segment& e2 = f2.segments[j];
			if (std::abs(e2.dir.dot(pred.dir)) < cos_max) continue;
			const float t0 = std::max(0.0f, std::min(pred.along(e2.a), pred.along(e2.b)));
			const float t1 = std::min(pred.length, std::max(pred.along(e2.a), pred.along(e2.b)));
			if (t1 - t0 < p.min_edge_overlap * std::min(pred.length, e2.length)) continue;
			if (std::abs(e2.perp(pred.at(t0))) > p.edge_match_tol_px || std::abs(e2.perp(pred.at(t1))) > p.edge_match_tol_px) continue;
			// The overlap in I1's own parameter (the ground homography is close to affine along a segment).
			const float k = e1.length / pred.length, s0 = t0 * k, s1 = t1 * k;
			const double ncc = stripNcc(f1, e1, f2, e2, H12, s0, s1, p.strip_half_width_px);
			if (ncc > best.ncc) best = EdgeMatch{static_cast<int>(i), static_cast<int>(j), s0, s1, ncc};
		}
		if (best.ncc >= p.min_edge_ncc) out.push_back(best);
	}
	return out;
}
}  // namespace lsm::motion
