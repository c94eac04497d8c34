#include "lsm/maps/CMotionDropOffGrid.h"

#include <mrpt/config/CConfigFileBase.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "MapWindows.h"
#include "lsm/core/Params.h"

namespace lsm
{
MAP_DEFINITION_REGISTER("lsm::CMotionDropOffGrid,motionDropOffGrid", lsm::CMotionDropOffGrid)

CMotionDropOffGrid::TMapDefinition::TMapDefinition() = default;

void CMotionDropOffGrid::TMapDefinition::loadFromConfigFile_map_specific(const mrpt::config::CConfigFileBase& cfg, const std::string& prefix)
{
	detail::loadGridExtent(cfg, prefix + "_creationOpts", resolution_m, min_x, max_x, min_y, max_y);
	insertionOpts.loadFromConfigFile(cfg, prefix + "_insertOpts");
}

void CMotionDropOffGrid::TMapDefinition::dumpToTextStream_map_specific(std::ostream& out) const
{
	out << "resolution_m = " << resolution_m << "\nmin_x = " << min_x << "\nmax_x = " << max_x << "\nmin_y = " << min_y << "\nmax_y = " << max_y << "\n";
	insertionOpts.dumpToTextStream(out);
}

mrpt::maps::CMetricMap* CMotionDropOffGrid::internal_CreateFromMapDefinition(const mrpt::maps::TMetricMapInitializer& _def)
{
	const auto& d = dynamic_cast<const CMotionDropOffGrid::TMapDefinition&>(_def);
	auto* m = new CMotionDropOffGrid(d.resolution_m, d.min_x, d.max_x, d.min_y, d.max_y);
	m->insertionOptions = d.insertionOpts;
	return m;
}

IMPLEMENTS_SERIALIZABLE(CMotionDropOffGrid, CMetricMap, lsm)

void CMotionDropOffGrid::TInsertionOptions::loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section)
{
	requireKnownKeys(cfg, section, {"increment", "drop_off_threshold", "max_edge_length_m"});
	LSM_LOAD_PARAM(increment);
	LSM_LOAD_PARAM(drop_off_threshold);
	LSM_LOAD_PARAM(max_edge_length_m);
	requireInRange(section, "increment", increment, 1, 1000);
	requireInRange(section, "drop_off_threshold", drop_off_threshold, 1, 65535);
	requirePositive(section, "max_edge_length_m", max_edge_length_m);
}

void CMotionDropOffGrid::TInsertionOptions::saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const
{
	MRPT_SAVE_CONFIG_VAR_COMMENT(increment, "added to each cell an occluding edge passes through (once per edge per frame)");
	MRPT_SAVE_CONFIG_VAR_COMMENT(drop_off_threshold, "cells with count >= this are potential drop-offs");
	MRPT_SAVE_CONFIG_VAR_COMMENT(max_edge_length_m, "longer ground segments are ignored [m]");
}

std::vector<CellIndex> cellsOnSegment(const GridGeometry& g, double x0, double y0, double x1, double y1)
{
	std::vector<CellIndex> out;
	const double r = g.resolution_m;
	const double fx0 = (x0 - g.origin_x_m) / r, fy0 = (y0 - g.origin_y_m) / r, fx1 = (x1 - g.origin_x_m) / r, fy1 = (y1 - g.origin_y_m) / r;
	if (!std::isfinite(fx0) || !std::isfinite(fy0) || !std::isfinite(fx1) || !std::isfinite(fy1)) return out;
	int ix = static_cast<int>(std::floor(fx0)), iy = static_cast<int>(std::floor(fy0));
	const int ex = static_cast<int>(std::floor(fx1)), ey = static_cast<int>(std::floor(fy1));
	const double dx = fx1 - fx0, dy = fy1 - fy0, inf = std::numeric_limits<double>::infinity();
	const int sx = dx > 0 ? 1 : dx < 0 ? -1 : 0, sy = dy > 0 ? 1 : dy < 0 ? -1 : 0;
	double t_max_x = sx > 0 ? (ix + 1 - fx0) / dx : sx < 0 ? (fx0 - ix) / -dx : inf;
	double t_max_y = sy > 0 ? (iy + 1 - fy0) / dy : sy < 0 ? (fy0 - iy) / -dy : inf;
	const double t_dx = sx ? 1.0 / std::abs(dx) : inf, t_dy = sy ? 1.0 / std::abs(dy) : inf;
	const int steps = std::abs(ex - ix) + std::abs(ey - iy);
	for (int k = 0; k <= steps; ++k)
	{
		if (g.contains(ix, iy)) out.push_back({ix, iy});
		if (k == steps) break;
		if (t_max_x < t_max_y)
			ix += sx, t_max_x += t_dx;
		else
			iy += sy, t_max_y += t_dy;
	}
	return out;
}

CMotionDropOffGrid::CMotionDropOffGrid(double res, double x_min, double x_max, double y_min, double y_max)
{
	geom_ = GridGeometry::covering(std::floor(x_min / res) * res, std::floor(y_min / res) * res, x_max, y_max, res);
	internal_clear();
}

void CMotionDropOffGrid::internal_clear()
{
	counts_.assign(geom_.cellCount(), 0);
	frames_ = 0;
}

uint16_t CMotionDropOffGrid::countAt(double x, double y) const
{
	const auto c = geom_.cellOf(x, y);
	return c ? count(c->ix, c->iy) : 0;
}

size_t CMotionDropOffGrid::dropOffCellCount() const
{
	return static_cast<size_t>(std::count_if(counts_.begin(), counts_.end(), [&](uint16_t c) { return c >= insertionOptions.drop_off_threshold; }));
}

void CMotionDropOffGrid::ensureCovers(double x0, double y0, double x1, double y1)
{
	const auto& g = geom_;
	const double gx1 = g.origin_x_m + g.width * g.resolution_m, gy1 = g.origin_y_m + g.height * g.resolution_m;
	if (x0 >= g.origin_x_m && y0 >= g.origin_y_m && x1 < gx1 && y1 < gy1) return;
	const double margin = 5.0, r = g.resolution_m;
	const int add_l = x0 < g.origin_x_m ? static_cast<int>(std::ceil((g.origin_x_m - x0 + margin) / r)) : 0;
	const int add_b = y0 < g.origin_y_m ? static_cast<int>(std::ceil((g.origin_y_m - y0 + margin) / r)) : 0;
	const int add_r = x1 >= gx1 ? static_cast<int>(std::ceil((x1 - gx1 + margin) / r)) : 0;
	const int add_t = y1 >= gy1 ? static_cast<int>(std::ceil((y1 - gy1 + margin) / r)) : 0;
	GridGeometry n = g;
	n.width += add_l + add_r, n.height += add_b + add_t;
	n.origin_x_m -= add_l * r, n.origin_y_m -= add_b * r;
	std::vector<uint16_t> c(n.cellCount(), 0);
	for (int iy = 0; iy < g.height; ++iy)
		for (int ix = 0; ix < g.width; ++ix) c[n.linear(ix + add_l, iy + add_b)] = counts_[g.linear(ix, iy)];
	geom_ = n;
	counts_.swap(c);
}

size_t CMotionDropOffGrid::insertEdges(const std::vector<mrpt::math::TSegment2D>& edges)
{
	size_t increments = 0;
	for (const auto& e : edges)
	{
		const auto &a = e.point1, &b = e.point2;
		const double len = std::hypot(b.x - a.x, b.y - a.y);
		if (!std::isfinite(len) || len > insertionOptions.max_edge_length_m) continue;
		ensureCovers(std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y));
		for (const auto& c : cellsOnSegment(geom_, a.x, a.y, b.x, b.y))
		{
			uint16_t& v = counts_[geom_.linear(c.ix, c.iy)];
			v = static_cast<uint16_t>(std::min<int>(65535, v + insertionOptions.increment));
			++increments;
		}
	}
	++frames_;
	return increments;
}

SafetyMapData CMotionDropOffGrid::asLabelMap() const
{
	SafetyMapData m;
	m.geom = geom_;
	m.labels.assign(geom_.cellCount(), code(Label::Unknown));
	for (size_t i = 0; i < counts_.size(); ++i)
		if (counts_[i] >= insertionOptions.drop_off_threshold) m.labels[i] = code(Label::DropOffEdge);
	m.method = "md";
	m.frames = frames_;
	return m;
}

bool CMotionDropOffGrid::isEmpty() const
{
	return std::all_of(counts_.begin(), counts_.end(), [](uint16_t c) { return c == 0; });
}

std::string CMotionDropOffGrid::asString() const
{
	return mrpt::format("CMotionDropOffGrid %dx%d cells of %.3f m, origin (%.2f, %.2f), %zu drop-off cells (count >= %d) after %d frames", geom_.width,
						geom_.height, geom_.resolution_m, geom_.origin_x_m, geom_.origin_y_m, dropOffCellCount(), insertionOptions.drop_off_threshold, frames_);
}
}  // namespace lsm
