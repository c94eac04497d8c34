// Fusion of the motion drop-off grid into a stereo safety map (2008 paper §VI-2), and the motion
// grid's drop-off instances.
#include "lsm/safety/MotionFusion.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <nlohmann/json.hpp>

#include "lsm/core/FileUtils.h"

namespace lsm::safety
{
namespace
{
constexpr double kOverlapEps = 1e-6;

/** Calls fn(ix, iy) for every cell of `g` whose square overlaps the square [x0, x1] x [y0, y1]. */
template <typename F>
void forOverlappingCells(const GridGeometry& g, double x0, double y0, double x1, double y1, F&& fn)
{
	const double r = g.resolution_m;
	const int ix0 = std::max(0, static_cast<int>(std::floor((x0 + kOverlapEps - g.origin_x_m) / r)));
	const int iy0 = std::max(0, static_cast<int>(std::floor((y0 + kOverlapEps - g.origin_y_m) / r)));
	const int ix1 = std::min(g.width - 1, static_cast<int>(std::ceil((x1 - kOverlapEps - g.origin_x_m) / r)) - 1);
	const int iy1 = std::min(g.height - 1, static_cast<int>(std::ceil((y1 - kOverlapEps - g.origin_y_m) / r)) - 1);
	for (int iy = iy0; iy <= iy1; ++iy)
		for (int ix = ix0; ix <= ix1; ++ix) fn(ix, iy);
}

/** Calls fn(x0, y0, x1, y1) for the square of every drop-off cell of the motion grid. */
template <typename F>
void forDropOffSquares(const CMotionDropOffGrid& motion, F&& fn)
{
	const auto& mg = motion.geometry();
	const double r = mg.resolution_m;
	for (int iy = 0; iy < mg.height; ++iy)
		for (int ix = 0; ix < mg.width; ++ix)
			if (motion.isDropOff(ix, iy))
			{
				const double x0 = mg.origin_x_m + ix * r, y0 = mg.origin_y_m + iy * r;
				fn(x0, y0, x0 + r, y0 + r);
			}
}
}  // namespace

size_t fuseMotionDropOffs(SafetyMapData& safety, const CMotionDropOffGrid& motion)
{
	size_t changed = 0;
	forDropOffSquares(motion, [&](double x0, double y0, double x1, double y1) {
		forOverlappingCells(safety.geom, x0, y0, x1, y1, [&](int ix, int iy) {
			uint8_t& l = safety.labels[safety.geom.linear(ix, iy)];
			if (l == code(Label::Ground)) l = code(Label::DropOffEdge), ++changed;
		});
	});
	return changed;
}

size_t fuseMotionDropOffs(CSafetyGridMap& safety, const CMotionDropOffGrid& motion, int frame)
{
	std::vector<CellIndex> cells;
	const auto& d = safety.data();
	forDropOffSquares(motion, [&](double x0, double y0, double x1, double y1) {
		forOverlappingCells(d.geom, x0, y0, x1, y1, [&](int ix, int iy) {
			if (d.labelAt(ix, iy) == Label::Ground) cells.push_back({ix, iy});
		});
	});
	std::sort(cells.begin(), cells.end(), [](const CellIndex& a, const CellIndex& b) { return a.iy != b.iy ? a.iy < b.iy : a.ix < b.ix; });
	cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
	const GridGeometry g = d.geom;	// setCell does not grow the grid for cells inside it
	for (const auto& c : cells)
	{
		const size_t i = g.linear(c.ix, c.iy);
		const float h = safety.data().height_m.empty() ? std::numeric_limits<float>::quiet_NaN() : safety.data().height_m[i];
		const float s = safety.data().slope_deg.empty() ? std::numeric_limits<float>::quiet_NaN() : safety.data().slope_deg[i];
		safety.setCell(g.centreX(c.ix), g.centreY(c.iy), Label::DropOffEdge, h, s, frame);
	}
	return cells.size();
}

double MotionDropOffInstance::distanceTo(const Eigen::Vector2d& p) const
{
	double best = std::numeric_limits<double>::infinity();
	for (const auto& c : cell_centres) best = std::min(best, (c - p).norm());
	return best;
}

namespace
{
MotionDropOffInstance describe(const std::vector<CellIndex>& cells, const CMotionDropOffGrid& motion)
{
	const auto& g = motion.geometry();
	MotionDropOffInstance d;
	d.cells = static_cast<int>(cells.size());
	d.min = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
	d.max = -d.min;
	for (const auto& c : cells)
	{
		const Eigen::Vector2d p(g.centreX(c.ix), g.centreY(c.iy)), half = Eigen::Vector2d::Constant(0.5 * g.resolution_m);
		d.cell_centres.push_back(p);
		d.centre += p;
		d.min = d.min.cwiseMin(p - half), d.max = d.max.cwiseMax(p + half);
		d.max_count = std::max<int>(d.max_count, motion.count(c.ix, c.iy));
	}
	d.centre /= static_cast<double>(cells.size());
	Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
	for (const auto& p : d.cell_centres) cov += (p - d.centre) * (p - d.centre).transpose();
	const Eigen::Vector2d axis = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(cov).eigenvectors().col(1);
	std::vector<double> proj;
	for (const auto& p : d.cell_centres) proj.push_back((p - d.centre).dot(axis));
	const double lo = *std::min_element(proj.begin(), proj.end()), hi = *std::max_element(proj.begin(), proj.end());
	d.length_m = hi - lo + g.resolution_m;
	const int bins = std::max(1, static_cast<int>(std::ceil((hi - lo) / 0.25)));
	std::vector<Eigen::Vector2d> sum(bins + 1, Eigen::Vector2d::Zero());
	std::vector<int> cnt(bins + 1, 0);
	for (size_t i = 0; i < proj.size(); ++i)
	{
		const int b = std::clamp(static_cast<int>((proj[i] - lo) / 0.25), 0, bins);
		sum[b] += d.cell_centres[i], ++cnt[b];
	}
	for (int b = 0; b <= bins; ++b)
		if (cnt[b]) d.polyline.push_back(sum[b] / cnt[b]);
	return d;
}
}  // namespace

std::vector<MotionDropOffInstance> motionDropOffInstances(const CMotionDropOffGrid& motion, int min_cells)
{
	const auto& g = motion.geometry();
	std::vector<uint8_t> seen(g.cellCount(), 0);
	std::vector<MotionDropOffInstance> out;
	for (int sy = 0; sy < g.height; ++sy)
		for (int sx = 0; sx < g.width; ++sx)
		{
			if (seen[g.linear(sx, sy)] || !motion.isDropOff(sx, sy)) continue;
			std::vector<CellIndex> cells;
			std::deque<CellIndex> q{{sx, sy}};
			seen[g.linear(sx, sy)] = 1;
			while (!q.empty())
			{
				const CellIndex c = q.front();
				q.pop_front();
				cells.push_back(c);
				for (int dy = -1; dy <= 1; ++dy)
					for (int dx = -1; dx <= 1; ++dx)
					{
						const int x = c.ix + dx, y = c.iy + dy;
						if (!g.contains(x, y) || seen[g.linear(x, y)] || !motion.isDropOff(x, y)) continue;
						seen[g.linear(x, y)] = 1;
						q.push_back({x, y});
					}
			}
			if (static_cast<int>(cells.size()) < min_cells) continue;
			out.push_back(describe(cells, motion));
			out.back().id = static_cast<int>(out.size());
		}
	return out;
}

void writeMotionDropOffs(const std::string& path, const std::vector<MotionDropOffInstance>& instances)
{
	auto r3 = [](double v) { return std::round(v * 1000) / 1000; };
	nlohmann::json j = nlohmann::json::array();
	for (const auto& d : instances)
	{
		nlohmann::json poly = nlohmann::json::array();
		for (const auto& p : d.polyline) poly.push_back({r3(p.x()), r3(p.y())});
		j.push_back({{"id", d.id},
					 {"cells", d.cells},
					 {"length_m", r3(d.length_m)},
					 {"centre", {r3(d.centre.x()), r3(d.centre.y())}},
					 {"min", {r3(d.min.x()), r3(d.min.y())}},
					 {"max", {r3(d.max.x()), r3(d.max.y())}},
					 {"max_count", d.max_count},
					 {"polyline", poly}});
	}
	writeTextFileAtomically(path, nlohmann::json({{"dropoffs", j}}).dump(2) + "\n");
}
}  // namespace lsm::safety
