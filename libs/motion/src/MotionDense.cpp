// Steps 6-8 of Algorithm 1 without features (feature_type = dense): each side's band of a matched
// edge is aligned as a whole between I1 and I2 warped by the ground homography.
//
// Why: the point features of the paper need corners, and a surface seen a few metres away often has
// none (asphalt, concrete: measured on lsm-sim's scenes, a fence scene's lip at 2-7 m had 0-2
// Shi-Tomasi corners per 30 px band, so the edge was never measured). A band of a few thousand
// pixels still carries enough low-frequency texture to be aligned to a tenth of a pixel.
//
// Model (plane plus parallax): in W(x) = I2(H12 x), ground points stand still, and a point off the
// ground plane moves along the line through the epipole e1 (the image of camera 2's centre in I1),
// by an amount that varies little across one band. So one parameter t per band: W(x + t u(x)) =
// I1(x), u(x) the unit-at-the-band-centre direction (x - e1) (homogeneous form, so that a sideways
// motion, e1 at infinity, gives a constant direction). t is found by NCC over integer shifts in
// [-dense_search_px, dense_search_px], a parabola through the best three, and Gauss-Newton steps on
// the gain- and offset-compensated squared difference. The side's residual is then what a feature
// at the band centre would give: n2 . (H12 xc - H12 (xc + t u(xc))), the same quantity the feature
// path takes the mode of, so steps 9-13 (decideEdge) are shared.
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "MotionImpl.h"

namespace lsm::motion
{
namespace
{
float sampleF(const cv::Mat& m, float x, float y)
{
	const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
	const float fx = x - x0, fy = y - y0;
	const float* r0 = m.ptr<float>(y0);
	const float* r1 = m.ptr<float>(y0 + 1);
	return (1 - fy) * ((1 - fx) * r0[x0] + fx * r0[x0 + 1]) + fy * ((1 - fx) * r1[x0] + fx * r1[x0 + 1]);
}

/** Sample positions of one side's band (box coordinates) and their parallax directions. */
struct Band
{
	std::vector<cv::Point2f> x, u;
	std::vector<float> ref;	 //!< I1 values, zero mean
	double ref_ss = 0;	//!< sum of squares of ref
	cv::Point2f centre, u_centre;  //!< full-image I1 coordinates
};

/** NCC of the band with W shifted by t along u, and the shifted values (zero mean) in `w`. */
double bandNcc(const Band& b, const cv::Mat& W, float t, std::vector<float>& w)
{
	const size_t n = b.x.size();
	w.resize(n);
	double mean = 0;
	for (size_t i = 0; i < n; ++i) mean += w[i] = sampleF(W, b.x[i].x + t * b.u[i].x, b.x[i].y + t * b.u[i].y);
	mean /= n;
	double c = 0, ss = 0;
	for (size_t i = 0; i < n; ++i)
	{
		w[i] -= static_cast<float>(mean);
		c += w[i] * b.ref[i], ss += w[i] * w[i];
	}
	return ss > 1e-9 && b.ref_ss > 1e-9 ? c / std::sqrt(ss * b.ref_ss) : -1;
}

struct SideResult
{
	bool ok = false;
	double residual_px = 0;
	int samples = 0;
};

SideResult alignSide(const Band& b, const cv::Mat& W, const cv::Matx33d& H12, const Segment& e2, const Params& p)
{
	SideResult out;
	const int R = static_cast<int>(std::ceil(p.dense_search_px));
	if (b.x.size() < 20) return out;
	std::vector<float> w, wp, wm;
	std::vector<double> ncc(2 * R + 1);
	int best = 0;
	for (int k = -R; k <= R; ++k)
	{
		ncc[k + R] = bandNcc(b, W, static_cast<float>(k), w);
		if (ncc[k + R] > ncc[best]) best = k + R;
	}
	if (best == 0 || best == 2 * R) return out;	 // the peak is at the search border: not found
	// Parabola through the best integer shift and its neighbours.
	const double cm = ncc[best - 1], c0 = ncc[best], cp = ncc[best + 1];
	const double den = cm - 2 * c0 + cp;
	double t = best - R + (den < -1e-12 ? 0.5 * (cm - cp) / den : 0.0);
	// Gauss-Newton on sum (ref - a w(t))^2 with the gain a = |ref| / |w| (zero-mean values).
	for (int it = 0; it < 3; ++it)
	{
		bandNcc(b, W, static_cast<float>(t), w);
		bandNcc(b, W, static_cast<float>(t + 0.5), wp);
		bandNcc(b, W, static_cast<float>(t - 0.5), wm);
		double ww = 0;
		for (float v : w) ww += v * v;
		if (ww < 1e-9) return out;
		const double a = std::sqrt(b.ref_ss / ww);
		double num = 0, gg = 0;
		for (size_t i = 0; i < w.size(); ++i)
		{
			const double g = a * (wp[i] - wm[i]), e = b.ref[i] - a * w[i];
			num += g * e, gg += g * g;
		}
		if (gg < 1e-9) break;
		const double step = std::clamp(num / gg, -0.5, 0.5);
		t = std::clamp(t + step, -static_cast<double>(R), static_cast<double>(R));  // keeps the samples inside W (see lo, hx, hy)
		if (std::abs(step) < 0.01) break;
	}
	if (!(std::abs(t) < R)) return out;
	if (bandNcc(b, W, static_cast<float>(t), w) < p.dense_min_ncc) return out;
	const cv::Point2f xs = b.centre + static_cast<float>(t) * b.u_centre;
	const auto g0 = applyHomography(H12, cv::Point2d(b.centre.x, b.centre.y)), g1 = applyHomography(H12, cv::Point2d(xs.x, xs.y));
	if (!g0 || !g1) return out;
	out.ok = true;
	out.residual_px = (*g0 - *g1).dot(cv::Point2d(e2.n.x, e2.n.y));
	out.samples = static_cast<int>(b.x.size());
	return out;
}
}  // namespace

std::vector<EdgeObservation> measureEdgesDense(const FrameData& f1, const FrameData& f2, const cv::Matx33d& H12, const std::vector<EdgeMatch>& em,
											   const Params& p, double& ground_offset_px)
{
	ground_offset_px = 0;
	std::vector<EdgeObservation> out;
	if (em.empty()) return out;
	const int R = static_cast<int>(std::ceil(p.dense_search_px));
	// The epipole of camera 2 in I1, homogeneous: e = K * (camera 2's centre in camera 1's frame).
	const auto& c1 = f1.cam;
	double X, Y, Z;
	c1.T_map_cam.inverseComposePoint(f2.cam.T_map_cam.x(), f2.cam.T_map_cam.y(), f2.cam.T_map_cam.z(), X, Y, Z);
	const cv::Vec3d e(c1.fx * X + c1.cx * Z, c1.fy * Y + c1.cy * Z, Z);
	auto direction = [&](const cv::Point2f& x) { return cv::Point2f(static_cast<float>(e[2] * x.x - e[0]), static_cast<float>(e[2] * x.y - e[1])); };

	// W = I2 warped into I1 by the ground homography, over the bands' box (plus the search margin).
	const float band = static_cast<float>(p.band_px);
	std::vector<cv::Point2f> corners;
	for (const auto& m : em)
	{
		const Segment& s = f1.segments[m.i1];
		for (float q : {m.s0, m.s1})
			for (float d : {-band, band}) corners.push_back(s.at(q) + d * s.n);
	}
	const int margin = 2 * R + 3;
	const cv::Rect img(0, 0, f1.smooth.cols, f1.smooth.rows);
	const cv::Rect box = (cv::boundingRect(corners) - cv::Point(margin, margin) + cv::Size(2 * margin + 1, 2 * margin + 1)) & img;
	const cv::Matx33d H_inf = infiniteHomography(f1.cam, f2.cam);
	auto unmeasured = [&]() {
		for (const auto& m : em) out.push_back(edgeObservation(f1.segments[m.i1], f2.segments[m.i2], m, H12, H_inf));
		return out;
	};
	if (box.width < 4 * R + 8 || box.height < 4 * R + 8) return unmeasured();
	const cv::Point2f off(static_cast<float>(box.x), static_cast<float>(box.y));
	const cv::Matx33d shift(1, 0, box.x, 0, 1, box.y, 0, 0, 1);
	cv::Mat warped, W, I1;
	cv::warpPerspective(f2.smooth, warped, cv::Mat(H12 * shift), box.size(), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_REPLICATE);
	warped.convertTo(W, CV_32F);
	f1.smooth(box).convertTo(I1, CV_32F);
	// Samples must stay inside W, with the bilinear neighbour, after any shift up to R + 0.5 (the
	// Gauss-Newton differences at t +- 0.5, t clamped to [-R, R]) along a direction of length <= 2.
	const float lo = static_cast<float>(2 * R + 2), hx = static_cast<float>(box.width - 2 * R - 3), hy = static_cast<float>(box.height - 2 * R - 3);

	std::vector<SideResult> above(em.size()), below(em.size());
	std::vector<double> all;
	const float step = static_cast<float>(p.dense_step_px);
	for (size_t k = 0; k < em.size(); ++k)
	{
		const Segment& e1 = f1.segments[em[k].i1];
		const Segment& e2 = f2.segments[em[k].i2];
		for (int side = 0; side < 2; ++side)
		{
			const float sgn = side == 0 ? 1.0f : -1.0f;
			Band b;
			b.centre = e1.at(0.5f * (em[k].s0 + em[k].s1)) + sgn * 0.5f * (p.edge_margin_px + band) * e1.n;
			const cv::Point2f dc = direction(b.centre);
			const float norm = std::sqrt(dc.dot(dc));
			if (!(norm > 1e-9f)) continue;
			b.u_centre = dc * (1.0f / norm);
			double mean = 0;
			for (float s = em[k].s0; s <= em[k].s1; s += step)
				for (float d = static_cast<float>(std::max(1, p.edge_margin_px)); d <= band; d += step)
				{
					const cv::Point2f xf = e1.at(s) + sgn * d * e1.n;
					const cv::Point2f xb = xf - off;
					if (xb.x < lo || xb.y < lo || xb.x > hx || xb.y > hy) continue;
					const cv::Point2f u = direction(xf) * (1.0f / norm);
					// Directions much longer than at the centre (points far from the epipole) would leave W.
					if (u.dot(u) > 4.0f) continue;
					b.x.push_back(xb), b.u.push_back(u);
					const float v = sampleF(I1, xb.x, xb.y);
					b.ref.push_back(v), mean += v;
				}
			if (b.ref.empty()) continue;
			mean /= b.ref.size();
			for (auto& v : b.ref) v -= static_cast<float>(mean), b.ref_ss += v * v;
			(side == 0 ? above : below)[k] = alignSide(b, W, H12, e2, p);
			if (side == 1 && below[k].ok) all.push_back(below[k].residual_px);
		}
	}
	// The frame's ground offset: the median residual of the sides below the edges (nearly always
	// ground: a lip's near side, an obstacle's foot, both sides of a painted line); with fewer than
	// three of them there is no reliable median and no offset is assumed.
	if (all.size() >= 3)
	{
		std::nth_element(all.begin(), all.begin() + all.size() / 2, all.end());
		ground_offset_px = all[all.size() / 2];
	}
	for (size_t k = 0; k < em.size(); ++k)
	{
		const Segment& e1 = f1.segments[em[k].i1];
		const Segment& e2 = f2.segments[em[k].i2];
		EdgeObservation o = edgeObservation(e1, e2, em[k], H12, H_inf);
		o.matches_above = above[k].samples, o.matches_below = below[k].samples;
		if (above[k].ok && below[k].ok) decideEdge(o, above[k].residual_px, below[k].residual_px, f1, f2, e1, ground_offset_px, p);
		out.push_back(o);
	}
	return out;
}
}  // namespace lsm::motion
