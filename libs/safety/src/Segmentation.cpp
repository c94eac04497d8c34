// Step 2 of the safety analysis: regions of equal height, split by slope, least-squares planes.
#include <Eigen/Dense>
#include <cmath>
#include <deque>
#include <limits>

#include "AnalysisImpl.h"

namespace lsm::safety::detail
{
namespace
{
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr int kDx[4] = {1, -1, 0, 0}, kDy[4] = {0, 0, 1, -1};
}  // namespace

Analysis::Analysis(const ColumnSurfaces& cols, const SafetyAnalyzer::Parameters& p) : cols_(cols), p_(p), g_(cols.geom) {}

void Analysis::chooseSurfaces()
{
	const double clearance = p_.robot_height_m + p_.clearance_margin_m;
	h_.assign(g_.cellCount(), kNaN);
	for (size_t c = 0; c < g_.cellCount(); ++c)
		for (const auto& s : cols_.columns[c])
			if (s.gap_above >= clearance)
			{
				h_[c] = s.z_top;
				break;
			}
}

int Analysis::relabelComponents(const std::vector<int>& key)
{
	// Connected components (4-neighbours) of cells with equal key, joined through steps <= max_step.
	std::vector<int> comp(g_.cellCount(), -1);
	int n = 0;
	for (int sy = 0; sy < g_.height; ++sy)
		for (int sx = 0; sx < g_.width; ++sx)
		{
			const size_t s = g_.linear(sx, sy);
			if (std::isnan(h_[s]) || comp[s] >= 0) continue;
			std::deque<std::pair<int, int>> q{{sx, sy}};
			comp[s] = n;
			while (!q.empty())
			{
				const auto [x, y] = q.front();
				q.pop_front();
				const size_t c = g_.linear(x, y);
				for (int d = 0; d < 4; ++d)
				{
					const int nx = x + kDx[d], ny = y + kDy[d];
					if (!g_.contains(nx, ny)) continue;
					const size_t nc = g_.linear(nx, ny);
					if (comp[nc] >= 0 || std::isnan(h_[nc]) || key[nc] != key[c] || std::abs(h_[nc] - h_[c]) > p_.max_step_m) continue;
					comp[nc] = n;
					q.emplace_back(nx, ny);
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
	const int w = p_.slope_window_cells;
	slope.assign(g_.cellCount(), kNaN);
	for (int y = 0; y < g_.height; ++y)
		for (int x = 0; x < g_.width; ++x)
		{
			const size_t c = g_.linear(x, y);
			if (region_[c] < 0) continue;
			Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
			Eigen::Vector3d bvec = Eigen::Vector3d::Zero();
			int n = 0;
			for (int dy = -w; dy <= w; ++dy)
				for (int dx = -w; dx <= w; ++dx)
				{
					if (!g_.contains(x + dx, y + dy)) continue;
					const size_t nc = g_.linear(x + dx, y + dy);
					if (region_[nc] != region_[c]) continue;
					const Eigen::Vector3d row(dx * g_.resolution_m, dy * g_.resolution_m, 1.0);
					A += row * row.transpose();
					bvec += row * h_[nc];
					++n;
				}
			if (n < 6) continue;
			const Eigen::Vector3d sol = A.ldlt().solve(bvec);
			slope[c] = static_cast<float>(std::atan(std::hypot(sol.x(), sol.y())) * 180 / M_PI);
		}
}

void Analysis::splitBySlope(const std::vector<float>& slope)
{
	// key = coarse region * 4 + slope class (0 level, 1 incline, 2 steep, 3 unknown slope)
	std::vector<int> key(g_.cellCount(), -1);
	for (size_t c = 0; c < g_.cellCount(); ++c)
	{
		if (region_[c] < 0) continue;
		const float s = slope[c];
		const int cls = std::isnan(s) ? 3 : s < p_.level_slope_deg ? 0 : s <= p_.max_slope_deg ? 1 : 2;
		key[c] = region_[c] * 4 + cls;
	}
	relabelComponents(key);
}
}  // namespace lsm::safety::detail
