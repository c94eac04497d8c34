#include "lsm/sim/GroundTruth.h"

#include <algorithm>

#include "lsm/core/ParallelFor.h"
#include <cmath>
#include <deque>
#include <limits>
#include <stdexcept>

namespace lsm::sim
{
namespace
{
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr int kDx4[4] = {1, -1, 0, 0}, kDy4[4] = {0, 0, 1, -1};
}  // namespace

GroundTruthBuilder::GroundTruthBuilder(const SceneIndex& index, const GroundTruthParams& params, const std::array<double, 4>& e)
	: index_(index), p_(params)
{
	map_.geom = GridGeometry::covering(e[0], e[1], e[2], e[3], p_.cell_size_m);
	const size_t n = map_.geom.cellCount();
	map_.labels.assign(n, code(Label::Unknown));
	map_.slope_deg.assign(n, kNaN);
	map_.height_m.assign(n, kNaN);
	map_.visible.assign(n, 0);
	map_.first_frame.assign(n, -1);
	map_.method = "ground_truth";
	drop_height_.assign(n, 0.0f);
}

std::vector<ColumnInterval> GroundTruthBuilder::column(int ix, int iy) const
{
	const auto& g = map_.geom;
	const double cx = g.centreX(ix), cy = g.centreY(iy), h = g.resolution_m / 3.0;
	std::vector<ColumnInterval> raw;
	for (int sy = -1; sy <= 1; ++sy)
		for (int sx = -1; sx <= 1; ++sx)
		{
			const double x = cx + sx * h, y = cy + sy * h;
			for (int id : index_.solidsAt(x, y))
			{
				const auto& s = index_.scene().solids[id];
				double lo, hi;
				if (!s.verticalInterval(x, y, lo, hi)) continue;
				const int tp = s.topPlaneAt(x, y);
				const double nz = tp >= 0 ? s.planes()[tp].n.z() : 1.0;
				raw.push_back({lo, hi, std::acos(std::clamp(nz, -1.0, 1.0)) * 180 / M_PI});
			}
		}
	std::sort(raw.begin(), raw.end(), [](const auto& a, const auto& b) { return a.z_lo < b.z_lo; });
	std::vector<ColumnInterval> out;
	for (const auto& r : raw)
	{
		if (!out.empty() && r.z_lo <= out.back().z_hi + 1e-6)
		{
			if (r.z_hi > out.back().z_hi) out.back().z_hi = r.z_hi, out.back().top_slope_deg = r.top_slope_deg;
		}
		else
			out.push_back(r);
	}
	return out;
}

void GroundTruthBuilder::computeLabels(const mrpt::poses::CPose2D& start)
{
	const auto& g = map_.geom;
	const size_t n = g.cellCount();
	std::vector<std::vector<ColumnInterval>> cols(n);
	parallelFor(g.height, [&](int iy) {
		for (int ix = 0; ix < g.width; ++ix) cols[g.linear(ix, iy)] = column(ix, iy);
	});

	const double clearance = p_.robot_height_m + p_.clearance_margin_m;
	auto traversable = [&](size_t c, size_t k) {
		const auto& col = cols[c];
		const double gap = k + 1 < col.size() ? col[k + 1].z_lo - col[k].z_hi : std::numeric_limits<double>::infinity();
		return gap >= clearance && col[k].top_slope_deg <= p_.max_slope_deg + 1e-9;
	};
	// 1. Reachability: flood fill over (cell, surface) through steps <= max_step.
	std::vector<float> reach(n, kNaN);
	const auto sc = g.cellOf(start.x(), start.y());
	if (!sc) throw std::runtime_error("the robot's start (" + std::to_string(start.x()) + ", " + std::to_string(start.y()) + ") is outside the scene extent");
	const size_t s0 = g.linear(sc->ix, sc->iy);
	// The robot stands at z = 0: its support is the highest surface not above z = max_step_m
	// (intervals are sorted and disjoint). Matter higher up, e.g. a table top, is overhead.
	int k0 = -1;
	for (size_t k = 0; k < cols[s0].size(); ++k)
		if (cols[s0][k].z_hi <= p_.max_step_m + 1e-9) k0 = static_cast<int>(k);
	if (k0 < 0 || !traversable(s0, k0))
		throw std::runtime_error("the robot's start is not on traversable ground (check the scene's objects there)");
	std::deque<std::pair<int, int>> q;
	reach[s0] = static_cast<float>(cols[s0][k0].z_hi);
	q.emplace_back(sc->ix, sc->iy);
	while (!q.empty())
	{
		const auto [x, y] = q.front();
		q.pop_front();
		const double h = reach[g.linear(x, y)];
		for (int d = 0; d < 4; ++d)
		{
			const int nx = x + kDx4[d], ny = y + kDy4[d];
			if (!g.contains(nx, ny)) continue;
			const size_t c = g.linear(nx, ny);
			if (!std::isnan(reach[c])) continue;
			for (size_t k = 0; k < cols[c].size(); ++k)
				if (std::abs(cols[c][k].z_hi - h) <= p_.max_step_m + 1e-9 && traversable(c, k))
				{
					reach[c] = static_cast<float>(cols[c][k].z_hi);
					map_.slope_deg[c] = static_cast<float>(cols[c][k].top_slope_deg);
					q.emplace_back(nx, ny);
					break;
				}
		}
	}
	map_.slope_deg[s0] = static_cast<float>(cols[s0][k0].top_slope_deg);
	// 2. Reference height of unreachable cells: that of the nearest reachable cell (BFS order).
	std::vector<float> ref(reach);
	for (int iy = 0; iy < g.height; ++iy)
		for (int ix = 0; ix < g.width; ++ix)
			if (!std::isnan(reach[g.linear(ix, iy)])) q.emplace_back(ix, iy);
	while (!q.empty())
	{
		const auto [x, y] = q.front();
		q.pop_front();
		for (int d = 0; d < 4; ++d)
		{
			const int nx = x + kDx4[d], ny = y + kDy4[d];
			if (!g.contains(nx, ny) || !std::isnan(ref[g.linear(nx, ny)])) continue;
			ref[g.linear(nx, ny)] = ref[g.linear(x, y)];
			q.emplace_back(nx, ny);
		}
	}
	// 3. Labels.
	for (size_t c = 0; c < n; ++c)
	{
		const auto& col = cols[c];
		if (!std::isnan(reach[c]))
		{
			map_.labels[c] = code(Label::Ground);
			map_.height_m[c] = reach[c];
			continue;
		}
		if (col.empty() || std::isnan(ref[c])) continue;  // no matter at all: UNKNOWN
		const double hr = ref[c], band_lo = hr + p_.obstacle_min_height_m, band_hi = hr + clearance;
		Label l = Label::Unknown;
		const ColumnInterval* top = nullptr;
		for (const auto& iv : col)
		{
			if (iv.z_hi >= band_lo && iv.z_lo <= band_hi) l = Label::AboveGround;
			if (iv.z_hi < band_hi) top = &iv;
		}
		if (top) map_.height_m[c] = static_cast<float>(top->z_hi), map_.slope_deg[c] = static_cast<float>(top->top_slope_deg);
		if (l == Label::Unknown && top)
		{
			const double dh = top->z_hi - hr;
			if (dh > p_.max_step_m) l = Label::AboveGround;	 // raised, reachable only over a step
			else if (dh < -p_.max_step_m) l = Label::BelowGround;
			else l = top->top_slope_deg > p_.max_slope_deg ? Label::AboveGround : Label::Ground;  // level, cut off by obstacles
		}
		map_.labels[c] = code(l);
	}
	// 4. Drop-off edges: reachable cells with a 4-neighbour whose highest matter is > drop_min below.
	for (int iy = 0; iy < g.height; ++iy)
		for (int ix = 0; ix < g.width; ++ix)
		{
			const size_t c = g.linear(ix, iy);
			if (std::isnan(reach[c])) continue;
			float drop = 0;
			for (int d = 0; d < 4; ++d)
			{
				const int nx = ix + kDx4[d], ny = iy + kDy4[d];
				if (!g.contains(nx, ny) || cols[g.linear(nx, ny)].empty()) continue;
				drop = std::max(drop, static_cast<float>(reach[c] - cols[g.linear(nx, ny)].back().z_hi));
			}
			if (drop > p_.drop_min_m) map_.labels[c] = code(Label::DropOffEdge), drop_height_[c] = drop;
		}
}

void GroundTruthBuilder::addView(const cv::Mat& pts, const Eigen::Vector3d& cam, int frame)
{
	const double r2 = p_.visible_range_m * p_.visible_range_m;
	for (int r = 0; r < pts.rows; ++r)
		for (int c = 0; c < pts.cols; ++c)
		{
			const cv::Vec3f& p = pts.at<cv::Vec3f>(r, c);
			if (!std::isfinite(p[0])) continue;
			Eigen::Vector3d v(p[0] - cam.x(), p[1] - cam.y(), p[2] - cam.z());
			const double d2 = v.squaredNorm();
			if (d2 > r2) continue;
			// Nudge into the surface so points on a cell boundary (wall faces) land in the solid's cell.
			const Eigen::Vector3d q = Eigen::Vector3d(p[0], p[1], p[2]) + v / std::sqrt(d2) * 0.005;
			const auto cell = map_.geom.cellOf(q.x(), q.y());
			if (!cell) continue;
			const size_t i = map_.geom.linear(cell->ix, cell->iy);
			if (!map_.visible[i]) map_.visible[i] = 1, map_.first_frame[i] = frame;
		}
	map_.frames = std::max(map_.frames, frame + 1);
}
}  // namespace lsm::sim
