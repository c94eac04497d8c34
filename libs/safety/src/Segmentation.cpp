// Step 2 of the safety analysis: regions of equal height, split by slope, least-squares planes.
#include <Eigen/Dense>
#include <cmath>
#include <algorithm>
#include <limits>

#include "AnalysisImpl.h"
#include "GridScan.h"

namespace lsm::safety::detail
{
namespace
{
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
}  // namespace

Analysis::Analysis(const ColumnSurfaces& cols, const SafetyAnalyzer::Parameters& p) : cols_(cols), p_(p), g_(cols.geom) {}

void Analysis::chooseSurfaces()
{
	const double clearance = p_.robot_height_m + p_.clearance_margin_m;
	std::vector<float> raw(g_.cellCount(), kNaN);
	for (size_t c = 0; c < g_.cellCount(); ++c)
		for (const auto& s : cols_.columns[c])
			if (s.gap_above >= clearance)
			{
				raw[c] = s.z_top;
				break;
			}
	// 3x3 median over the observed neighbours within segment_step_m of the cell: removes stereo
	// height noise, keeps steps (cells across a step are not in each other's median).
	h_ = raw;
	const double step = p_.segment_step_m;
	for (int y = 0; y < g_.height; ++y)
		for (int x = 0; x < g_.width; ++x)
		{
			const size_t c = g_.linear(x, y);
			const float h = raw[c];
			if (std::isnan(h)) continue;
			// at most 9 values: insertion sort on the stack, the middle element is the median
			float win[9];
			int n = 0;
			for (int dy = -1; dy <= 1; ++dy)
				for (int dx = -1; dx <= 1; ++dx)
				{
					if (!g_.contains(x + dx, y + dy)) continue;
					const float v = raw[g_.linear(x + dx, y + dy)];
					if (std::isnan(v) || !(std::abs(v - h) <= step)) continue;
					int i = n++;
					for (; i > 0 && win[i - 1] > v; --i) win[i] = win[i - 1];
					win[i] = v;
				}
			h_[c] = win[n / 2];
		}
}

int Analysis::relabelComponents(const std::vector<int>& key, bool bound_level)
{
	// Connected components (4-neighbours) of cells with equal key, joined through steps <= segment_step_m.
	// bound_level: a level component (key % 4 == 0) also keeps its cells within segment_step_m of its
	// running mean height, so a chain of small steps (stereo's blurred lip of a drop) cannot join a
	// lower level to the upper one; a gently tilted floor splits into bands that reachability rejoins.
	std::vector<int> comp(g_.cellCount(), -1);
	std::vector<size_t> queue;
	int n = 0;
	for (int sy = 0; sy < g_.height; ++sy)
		for (int sx = 0; sx < g_.width; ++sx)
		{
			const size_t s = g_.linear(sx, sy);
			if (std::isnan(h_[s]) || comp[s] >= 0) continue;
			queue.assign(1, s);	 // FIFO: the running mean below depends on the visiting order
			comp[s] = n;
			const bool bounded = bound_level && key[s] % 4 == 0;
			double sum_h = h_[s];
			int cnt = 1;
			for (size_t head = 0; head < queue.size(); ++head)
			{
				const size_t c = queue[head];
				const int x = static_cast<int>(c % g_.width), y = static_cast<int>(c / g_.width);
				for (int d = 0; d < 4; ++d)
				{
					const int nx = x + kDx[d], ny = y + kDy[d];
					if (!g_.contains(nx, ny)) continue;
					const size_t nc = g_.linear(nx, ny);
					if (comp[nc] >= 0 || std::isnan(h_[nc]) || key[nc] != key[c] || std::abs(h_[nc] - h_[c]) > p_.segment_step_m) continue;
					if (bounded && std::abs(h_[nc] - sum_h / cnt) > p_.segment_step_m) continue;
					sum_h += h_[nc], ++cnt;
					comp[nc] = n;
					queue.push_back(nc);
				}
			}
			++n;
		}
	region_ = comp;
	return n;
}

void Analysis::segment()
{
	relabelComponents(std::vector<int>(g_.cellCount(), 0));
	std::vector<float> slope;
	localSlopes(slope);
	splitBySlope(slope);
	mergeSmallRegions();
	fitPlanes();
}

void Analysis::localSlopes(std::vector<float>& slope) const
{
	// Least-squares plane over the (2w+1)^2 window of each cell, using the window's cells of the
	// cell's own region. Windows lying wholly inside one region (most of a floor) take their
	// moments from summed-area tables in O(1); the others are summed cell by cell.
	const int w = p_.slope_window_cells, W = g_.width, H = g_.height;
	const double res = g_.resolution_m;
	slope.assign(g_.cellCount(), kNaN);
	auto solve = [&](size_t c, double n, double sx, double sy, double sxx, double sxy, double syy, double sh, double sxh, double syh) {
		// Rows (dx res, dy res, 1) as in the per-cell sum; dx, dy in cells.
		// The symmetric normal equations [a b e; b d f; e f n] (gx, gy, h0) = (r0, r1, r2) by
		// Cramer's rule (only the gradient is needed); Eigen's LDLT where they are near singular.
		const double a = res * res * sxx, b = res * res * sxy, e = res * sx, d = res * res * syy, f = res * sy;
		const double r0 = res * sxh, r1 = res * syh, r2 = sh;
		const double m0 = d * n - f * f, m1 = b * n - f * e, m2 = b * f - d * e;
		const double det = a * m0 - b * m1 + e * m2;
		double gx, gy;
		if (std::abs(det) > 1e-9 * std::abs(a * d * n))
		{
			gx = (r0 * m0 - b * (r1 * n - f * r2) + e * (r1 * f - d * r2)) / det;
			gy = (a * (r1 * n - f * r2) - r0 * m1 + e * (b * r2 - r1 * e)) / det;
		}
		else
		{
			Eigen::Matrix3d A;
			A << a, b, e, b, d, f, e, f, n;
			const Eigen::Vector3d sol = A.ldlt().solve(Eigen::Vector3d(r0, r1, r2));
			gx = sol.x(), gy = sol.y();
		}
		slope[c] = static_cast<float>(std::atan(std::hypot(gx, gy)) * 180 / M_PI);
	};
	// Summed-area tables (one row and column of zeros in front) of the moments of observed cells
	// and of two link indicators: a horizontal (vertical) link is broken when the cell or its
	// right (upper) neighbour is unobserved or the two are in different regions.
	const int SW = W + 1;
	enum { kN, kX, kY, kXX, kXY, kYY, kH, kXH, kYH, kBrokenH, kBrokenV, kSums };
	static thread_local std::vector<double> sat;  // reused: a fresh 3.5 MB table per frame costs page faults
	sat.resize(static_cast<size_t>(SW) * (H + 1) * kSums);
	std::fill(sat.begin(), sat.begin() + static_cast<size_t>(SW) * kSums, 0.0);  // row 0; column 0 below
	auto at = [&](int x, int y, int k) -> double& { return sat[(static_cast<size_t>(y) * SW + x) * kSums + k]; };
	for (int y = 0; y <= H; ++y)
		for (int k = 0; k < kSums; ++k) at(0, y, k) = 0.0;
	for (int y = 0; y < H; ++y)
		for (int x = 0; x < W; ++x)
		{
			const size_t c = g_.linear(x, y);
			double v[kSums] = {};
			const int r = region_[c];
			if (r >= 0)
			{
				const double h = h_[c];
				v[kN] = 1, v[kX] = x, v[kY] = y, v[kXX] = double(x) * x, v[kXY] = double(x) * y, v[kYY] = double(y) * y, v[kH] = h, v[kXH] = x * h, v[kYH] = y * h;
			}
			v[kBrokenH] = x + 1 < W && (r < 0 || region_[c + 1] != r) ? 1 : 0;
			v[kBrokenV] = y + 1 < H && (r < 0 || region_[c + W] != r) ? 1 : 0;
			for (int k = 0; k < kSums; ++k) at(x + 1, y + 1, k) = v[k] + at(x, y + 1, k) + at(x + 1, y, k) - at(x, y, k);
		}
	auto box = [&](int x0, int y0, int x1, int y1, int k) { return at(x1 + 1, y1 + 1, k) - at(x0, y1 + 1, k) - at(x1 + 1, y0, k) + at(x0, y0, k); };
	for (int y = 0; y < H; ++y)
		for (int x = 0; x < W; ++x)
		{
			const size_t c = g_.linear(x, y);
			if (region_[c] < 0) continue;
			const bool inside = x >= w && y >= w && x + w < W && y + w < H;
			if (inside && w > 0 && box(x - w, y - w, x + w - 1, y + w, kBrokenH) == 0 && box(x - w, y - w, x + w, y + w - 1, kBrokenV) == 0)
			{
				// One region throughout: moments about the cell from the tables.
				auto win = [&](int k) { return box(x - w, y - w, x + w, y + w, k); };
				const double n = win(kN), Sx = win(kX), Sy = win(kY), Sh = win(kH);
				const double sxx = win(kXX) - 2 * x * Sx + n * x * x;
				const double syy = win(kYY) - 2 * y * Sy + n * y * y;
				const double sxy = win(kXY) - x * Sy - y * Sx + n * x * y;
				const double sxh = win(kXH) - x * Sh, syh = win(kYH) - y * Sh;
				solve(c, n, Sx - n * x, Sy - n * y, sxx, sxy, syy, Sh, sxh, syh);
				continue;
			}
			double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0, sh = 0, sxh = 0, syh = 0;
			for (int dy = -w; dy <= w; ++dy)
				for (int dx = -w; dx <= w; ++dx)
				{
					if (!g_.contains(x + dx, y + dy)) continue;
					const size_t nc = g_.linear(x + dx, y + dy);
					if (region_[nc] != region_[c]) continue;
					const double h = h_[nc];
					n += 1, sx += dx, sy += dy, sxx += dx * dx, sxy += dx * dy, syy += dy * dy, sh += h, sxh += dx * h, syh += dy * h;
				}
			if (n < 6) continue;
			solve(c, n, sx, sy, sxx, sxy, syy, sh, sxh, syh);
		}
}

void Analysis::splitBySlope(const std::vector<float>& slope)
{
	// Slope class per cell: 0 level, 1 traversable incline, 2 steep. Noisy local slopes are cleaned
	// by a 3x3 level-vs-incline majority vote within the coarse region (two passes), so a ramp does
	// not break into terraces; steep cells never change class, so the riser of a step (often one
	// or two cells of mixed heights) keeps the levels apart.
	const int n = static_cast<int>(g_.cellCount());
	std::vector<int> cls(n, -1);
	for (int c = 0; c < n; ++c)
	{
		if (region_[c] < 0 || std::isnan(slope[c])) continue;
		const float s = slope[c];
		cls[c] = s < p_.level_slope_deg ? 0 : s <= p_.max_slope_deg ? 1 : 2;
	}
	for (int pass = 0; pass < 2; ++pass)
	{
		std::vector<int> next = cls;
		for (int y = 0; y < g_.height; ++y)
			for (int x = 0; x < g_.width; ++x)
			{
				const size_t c = g_.linear(x, y);
				if (region_[c] < 0 || cls[c] == 2) continue;	 // steep cells stay steep: a thin riser must not vanish
				int votes[3] = {0, 0, 0};
				for (int dy = -1; dy <= 1; ++dy)
					for (int dx = -1; dx <= 1; ++dx)
					{
						if (!g_.contains(x + dx, y + dy)) continue;
						const size_t nc = g_.linear(x + dx, y + dy);
						if (region_[nc] == region_[c] && cls[nc] >= 0) ++votes[cls[nc]];
					}
				const int best = votes[1] > votes[0] ? 1 : 0;  // level vs incline only
				if (votes[0] + votes[1] > 0) next[c] = best;
			}
		cls.swap(next);
	}
	std::vector<int> key(g_.cellCount(), -1);
	for (size_t c = 0; c < g_.cellCount(); ++c)
		if (region_[c] >= 0) key[c] = region_[c] * 4 + (cls[c] < 0 ? 3 : cls[c]);
	relabelComponents(key, true);
}
}  // namespace lsm::safety::detail
