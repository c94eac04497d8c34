// CLogOddsVoxelMap: insertion by ray casting (3D DDA, Amanatides & Woo) and window scrolling.
#include <algorithm>
#include <cmath>
#include <limits>

#include "MapWindows.h"
#include "lsm/maps/CLogOddsVoxelMap.h"

namespace lsm
{
namespace
{
/** Clips the segment from p towards the box [lo, hi] (all axes); returns the entry parameter in
 * [0, 1] or a negative value if the segment misses the box. */
double clipToBox(const double p[3], const double d[3], const double lo[3], const double hi[3])
{
	double t0 = 0, t1 = 1;
	for (int a = 0; a < 3; ++a)
	{
		if (std::abs(d[a]) < 1e-12)
		{
			if (p[a] < lo[a] || p[a] > hi[a]) return -1;
			continue;
		}
		double ta = (lo[a] - p[a]) / d[a], tb = (hi[a] - p[a]) / d[a];
		if (ta > tb) std::swap(ta, tb);
		t0 = std::max(t0, ta), t1 = std::min(t1, tb);
		if (t0 > t1) return -1;
	}
	return t0;
}
}  // namespace

template <bool Vote>
void CLogOddsVoxelMap::castMisses(const mrpt::math::TPoint3D& from, int ex, int ey, int ez, double margin_m, uint16_t weight)
{
	const auto& g = geom_;
	const double r = g.resolution_m;
	const double end[3] = {g.centreX(ex), g.centreY(ey), g.centreZ(ez)};
	double p[3] = {from.x, from.y, from.z};
	const double d[3] = {end[0] - p[0], end[1] - p[1], end[2] - p[2]};
	const double lo[3] = {g.x0, g.y0, g.z0}, hi[3] = {g.x0 + g.nx * r, g.y0 + g.ny * r, g.z0 + g.nz * r};
	const double t0 = clipToBox(p, d, lo, hi);
	if (t0 < 0) return;
	for (int a = 0; a < 3; ++a) p[a] += d[a] * t0;
	const int n[3] = {g.nx, g.ny, g.nz};
	int idx[3], step[3];
	double tMax[3], tDelta[3];
	const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) * (1 - t0);
	if (len < 1e-9) return;
	for (int a = 0; a < 3; ++a)
	{
		const double dir = d[a];
		idx[a] = std::clamp(static_cast<int>(std::floor((p[a] - lo[a]) / r)), 0, n[a] - 1);
		step[a] = dir > 0 ? 1 : -1;
		const double inv = std::abs(dir) > 1e-12 ? 1.0 / std::abs(dir) : std::numeric_limits<double>::infinity();
		const double boundary = lo[a] + (idx[a] + (dir > 0 ? 1 : 0)) * r;
		tMax[a] = std::abs(dir) > 1e-12 ? std::abs(boundary - p[a]) * inv : std::numeric_limits<double>::infinity();
		tDelta[a] = r * inv;
	}
	// Parameters are in units of the segment d, measured from the (clipped) start p. Stop at the
	// end voxel, or at the first voxel entered beyond the free-space end (margin before the point).
	// Hot loop: everything in locals (no member reloads through `this`), the linear index stepped by
	// the axis stride instead of recomputed, and the end voxel compared by its linear index.
	const double full_len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
	const double t_stop = 1.0 - t0 - (full_len > 0 ? margin_m / full_len : 0.0);
	const ptrdiff_t stride[3] = {1, static_cast<ptrdiff_t>(n[0]), static_cast<ptrdiff_t>(n[0]) * n[1]};
	const ptrdiff_t vstep[3] = {step[0] * stride[0], step[1] * stride[1], step[2] * stride[2]};
	const ptrdiff_t target = static_cast<ptrdiff_t>(g.linear(ex, ey, ez));
	ptrdiff_t v = static_cast<ptrdiff_t>(g.linear(idx[0], idx[1], idx[2]));
	// Voxels left before the ray leaves the grid along each axis.
	int left[3];
	for (int a = 0; a < 3; ++a) left[a] = step[a] > 0 ? n[a] - 1 - idx[a] : idx[a];
	uint16_t* const stamp = stamp_.data();
	int8_t* const cells = cells_.data();
	const uint16_t now = step_;
	uint8_t* const points = Vote ? step_points_.data() : nullptr;
	uint16_t* const pass = Vote ? step_pass_.data() : nullptr;
	const int lo_clamp = clamp_min_, dec = miss_dec_;
	double tx = tMax[0], ty = tMax[1], tz = tMax[2];
	double t_entry = 0.0;
	for (;;)
	{
		if (t_entry > t_stop || v == target) return;
		if (stamp[v] != now)
		{
			stamp[v] = now;
			const int c = cells[v] - dec;
			cells[v] = static_cast<int8_t>(c < lo_clamp ? lo_clamp : c);
			if constexpr (Vote) points[v] = 0;	// missed, not hit, in this step
		}
		else if constexpr (Vote)
		{
			if (points[v]) pass[v] = static_cast<uint16_t>(std::min<int>(65535, pass[v] + weight));
		}
		const int a = tx < ty ? (tx < tz ? 0 : 2) : (ty < tz ? 1 : 2);
		if (left[a]-- == 0) return;
		v += vstep[a];
		if (a == 0)
			t_entry = tx, tx += tDelta[0];
		else if (a == 1)
			t_entry = ty, ty += tDelta[1];
		else
			t_entry = tz, tz += tDelta[2];
	}
}

int8_t CLogOddsVoxelMap::hitIncrement(double range_m) const
{
	const double ref = insertionOptions.hit_range_ref_m;
	if (ref <= 0 || range_m <= ref) return hit_inc_;
	const double q = ref / range_m;
	return static_cast<int8_t>(std::max(1L, std::lround(hit_inc_ * q * q)));
}

size_t CLogOddsVoxelMap::insertPointCloud(const std::vector<mrpt::math::TPoint3Df>& pts, const mrpt::math::TPoint3D& s)
{
	updateThresholds();	 // insertionOptions may have been edited since the last step
	if (++step_ == 0) std::fill(stamp_.begin(), stamp_.end(), 0), step_ = 1;	// stamp wrap-around
	const auto& g = geom_;
	const double max_r2 = insertionOptions.max_range_m * insertionOptions.max_range_m;
	const double k = 256.0 / g.resolution_m, inv_res = 1.0 / g.resolution_m;
	const bool vote = insertionOptions.vote_ratio > 0;
	if (vote && step_points_.size() != g.count()) step_points_.assign(g.count(), 0), step_pass_.assign(g.count(), 0);
	if (step_slot_.size() != g.count()) step_slot_.assign(g.count(), std::numeric_limits<uint32_t>::max());
	std::vector<size_t> hit_voxels;
	std::vector<int> hit_idx;
	std::vector<int8_t> hit_inc;
	hit_voxels.reserve(pts.size() / 4);
	// Pass 1: the points are gathered per voxel (one random access per point, into step_slot_; the
	// sums are in the small step list). The voxel arrays are touched once per voxel afterwards.
	auto& sv = step_voxels_;
	sv.clear();
	for (const auto& p : pts)
	{
		const double dx = p.x - s.x, dy = p.y - s.y, dz = p.z - s.z;
		const double r2 = dx * dx + dy * dy + dz * dz;
		if (!std::isfinite(p.x) || r2 > max_r2) continue;
		const int ix = static_cast<int>(std::floor((p.x - g.x0) * inv_res)), iy = static_cast<int>(std::floor((p.y - g.y0) * inv_res)),
				  iz = static_cast<int>(std::floor((p.z - g.z0) * inv_res));
		if (!g.contains(ix, iy, iz)) continue;
		const size_t v = g.linear(ix, iy, iz);
		uint32_t slot = step_slot_[v];
		// Decorrelation: only the first point of a voxel in this step updates its log-odds; every
		// point still refines the voxel's mean point.
		const bool first = slot >= sv.size() || sv[slot].v != v;
		if (first) slot = static_cast<uint32_t>(sv.size()), step_slot_[v] = slot, sv.push_back({v, ix, iy, iz, 0, 0.0, {0.0, 0.0, 0.0}});
		if (first || !insertionOptions.decorrelate) hit_voxels.push_back(v), hit_idx.insert(hit_idx.end(), {ix, iy, iz});
		// Precision-weighted mean of the hit offsets: stereo depth noise grows with range^2, so a
		// point's weight falls with range^4 (a near view of a surface outweighs the scatter of far ones).
		auto& e = sv[slot];
		const double pw = 1.0 / std::max(r2 * r2, 1.0);
		++e.points;
		e.weight += pw;
		e.offset[0] += pw * (p.x - g.centreX(ix)) * k, e.offset[1] += pw * (p.y - g.centreY(iy)) * k, e.offset[2] += pw * (p.z - g.centreZ(iz)) * k;
	}
	for (const auto& e : sv)
	{
		stamp_[e.v] = step_;  // hit in this step: its own rays do not miss it
		if (vote) step_points_[e.v] = static_cast<uint8_t>(std::min(e.points, 255)), step_pass_[e.v] = 0;
		const double w0 = weights_[e.v], w1 = w0 + e.weight;
		for (int a = 0; a < 3; ++a)
		{
			int8_t& o = offsets_[3 * e.v + a];
			const double m = (w0 * o + e.offset[a]) / w1;
			o = static_cast<int8_t>(std::clamp<long>(std::lround(m), -127, 127));
		}
		weights_[e.v] = static_cast<float>(w1);
	}
	hit_inc.reserve(hit_voxels.size());
	for (size_t h = 0; h < hit_voxels.size(); ++h)
	{
		const int ix = hit_idx[3 * h], iy = hit_idx[3 * h + 1], iz = hit_idx[3 * h + 2];
		const double rx = g.centreX(ix) - s.x, ry = g.centreY(iy) - s.y, rz = g.centreZ(iz) - s.z;
		const double range = std::sqrt(rx * rx + ry * ry + rz * rz);
		const double margin = insertionOptions.free_margin_m + insertionOptions.free_margin_rel * range;
		hit_inc.push_back(hitIncrement(range));
		if (vote)
			castMisses<true>(s, ix, iy, iz, margin, step_points_[hit_voxels[h]]);
		else
			castMisses<false>(s, ix, iy, iz, margin, 1);
	}
	const double ratio = insertionOptions.vote_ratio;
	for (size_t h = 0; h < hit_voxels.size(); ++h)
	{
		const size_t v = hit_voxels[h];
		if (vote && step_pass_[v] > ratio * step_points_[v])
		{
			// Outvoted: more point weight passed through than ended here in this step.
			cells_[v] = static_cast<int8_t>(std::max<int>(clamp_min_, cells_[v] - miss_dec_));
			continue;
		}
		cells_[v] = static_cast<int8_t>(std::min<int>(clamp_max_, cells_[v] + hit_inc[h]));
	}
	return hit_voxels.size();
}

bool CLogOddsVoxelMap::recentre(double x, double y, double min_move_m)
{
	auto& g = geom_;
	int sx = 0, sy = 0;
	if (!detail::windowShift(g, x, y, min_move_m, sx, sy)) return false;
	detail::shiftVoxels(cells_, g, sx, sy);
	detail::shiftVoxels(weights_, g, sx, sy);
	detail::shiftVoxels(offsets_, g, sx, sy, 3);
	detail::shiftVoxels(stamp_, g, sx, sy);
	g.x0 += sx * g.resolution_m;
	g.y0 += sy * g.resolution_m;
	return true;
}
}  // namespace lsm
