// The 2008 paper's §VI projection rules (ProjectionRules.h): 3D occupied cells -> column labels.
#include "lsm/safety/ProjectionRules.h"

#include <mrpt/config/CConfigFileBase.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "GridScan.h"
#include "lsm/core/Params.h"
#include "lsm/maps/CEvidenceVoxelMap.h"
#include "lsm/maps/CLogOddsVoxelMap.h"

namespace lsm::safety
{
void ProjectionRules::Parameters::loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section)
{
	requireKnownKeys(cfg, section, {"above_ground_min_m", "below_ground_max_m", "ignore_above_m", "majority_fraction", "min_above_cells", "drop_edge_search_m"});
	LSM_LOAD_PARAM(above_ground_min_m);
	LSM_LOAD_PARAM(below_ground_max_m);
	LSM_LOAD_PARAM(ignore_above_m);
	LSM_LOAD_PARAM(majority_fraction);
	LSM_LOAD_PARAM(min_above_cells);
	LSM_LOAD_PARAM(drop_edge_search_m);
	requireInRange(section, "above_ground_min_m", above_ground_min_m, -10, 10);
	if (!(below_ground_max_m < above_ground_min_m))
		throwConfigError(section, "below_ground_max_m", "must be below above_ground_min_m (" + std::to_string(above_ground_min_m) + ")");
	if (!(ignore_above_m > above_ground_min_m))
		throwConfigError(section, "ignore_above_m", "must be above above_ground_min_m (" + std::to_string(above_ground_min_m) + ")");
	if (!(majority_fraction >= 0.5 && majority_fraction < 1.0)) throwConfigError(section, "majority_fraction", "must be in [0.5, 1)");
	requireInRange(section, "min_above_cells", min_above_cells, 0, 1e6);
	requireInRange(section, "drop_edge_search_m", drop_edge_search_m, 0, 5);
}

void ProjectionRules::Parameters::saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const
{
	MRPT_SAVE_CONFIG_VAR_COMMENT(above_ground_min_m, "cells above this height are above ground [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(below_ground_max_m, "cells below this height are below ground [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(ignore_above_m, "cells higher than this are not counted [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(majority_fraction, "'most': more than this fraction of the counted cells");
	MRPT_SAVE_CONFIG_VAR_COMMENT(min_above_cells, "this many above-ground cells block a column (0 = off)");
	MRPT_SAVE_CONFIG_VAR_COMMENT(drop_edge_search_m, "GROUND beside BELOW_GROUND (across this much unknown) -> DROP_OFF_EDGE (0 = off) [m]");
}

void ProjectionRules::markDropEdges(SafetyMapData& m) const
{
	if (params.drop_edge_search_m <= 0) return;
	const auto& g = m.geom;
	const int reach = std::max(1, static_cast<int>(std::lround(params.drop_edge_search_m / g.resolution_m)));
	const auto unknown = [&](size_t n) { return m.labels[n] == code(Label::Unknown); };
	std::vector<size_t> edges;
	for (int iy = 0; iy < g.height; ++iy)
		for (int ix = 0; ix < g.width; ++ix)
		{
			if (m.labels[g.linear(ix, iy)] != code(Label::Ground)) continue;
			for (int d = 0; d < 4; ++d)
			{
				const auto nc = detail::firstOutwards(g, ix, iy, d, reach, unknown);
				if (nc && m.labels[*nc] == code(Label::BelowGround))
				{
					edges.push_back(g.linear(ix, iy));
					break;
				}
			}
		}
	for (size_t c : edges) m.labels[c] = code(Label::DropOffEdge);
}

Label ProjectionRules::classify(const ColumnBands& c) const
{
	const int n = c.total();
	if (n == 0) return Label::Unknown;
	if (c.above == n) return Label::AboveGround;
	if (params.min_above_cells > 0 && c.above >= params.min_above_cells) return Label::AboveGround;
	const double most = params.majority_fraction * n;
	if (c.ground > most) return Label::Ground;
	if (c.below > most) return Label::BelowGround;
	return c.above > 0 ? Label::AboveGround : Label::BelowGround;
}

ColumnBands ProjectionRules::bands(const std::vector<double>& z_m, double z_ground_m) const
{
	ColumnBands c;
	for (const double z : z_m)
	{
		const double h = z - z_ground_m;
		if (h > params.ignore_above_m) continue;
		if (h > params.above_ground_min_m) ++c.above;
		else if (h < params.below_ground_max_m) ++c.below;
		else ++c.ground;
	}
	return c;
}

template <typename IsOccupied>
SafetyMapData ProjectionRules::projectGrid(const VoxelGridGeometry& g, double z_ground_m, IsOccupied occ) const
{
	// Band of each layer (the same for every column), -1 = not counted.
	std::vector<int> band(g.nz, -1);
	for (int iz = 0; iz < g.nz; ++iz)
	{
		const ColumnBands b = bands({g.centreZ(iz)}, z_ground_m);
		band[iz] = b.above ? 0 : b.ground ? 1 : b.below ? 2 : -1;
	}
	const size_t cols = static_cast<size_t>(g.nx) * g.ny;
	std::vector<ColumnBands> counts(cols);
	std::vector<int> top(cols, -1);
	for (int iz = 0; iz < g.nz; ++iz)
	{
		if (band[iz] < 0) continue;
		for (int iy = 0; iy < g.ny; ++iy)
			for (int ix = 0; ix < g.nx; ++ix)
			{
				if (!occ(ix, iy, iz)) continue;
				const size_t col = static_cast<size_t>(iy) * g.nx + ix;
				ColumnBands& c = counts[col];
				(band[iz] == 0 ? c.above : band[iz] == 1 ? c.ground : c.below)++;
				top[col] = iz;
			}
	}
	SafetyMapData m;
	m.geom.width = g.nx, m.geom.height = g.ny, m.geom.resolution_m = g.resolution_m, m.geom.origin_x_m = g.x0, m.geom.origin_y_m = g.y0;
	m.labels.resize(cols);
	m.height_m.assign(cols, std::numeric_limits<float>::quiet_NaN());
	for (size_t col = 0; col < cols; ++col)	 // column index = iy * nx + ix in both grids
	{
		m.labels[col] = code(classify(counts[col]));
		if (top[col] >= 0) m.height_m[col] = static_cast<float>(g.centreZ(top[col]));
	}
	markDropEdges(m);
	return m;
}

SafetyMapData ProjectionRules::project(const CEvidenceVoxelMap& grids, double z_ground_m) const
{
	SafetyMapData m = projectGrid(grids.geometry(), z_ground_m, [&](int ix, int iy, int iz) { return grids.isOccupiedAny(ix, iy, iz); });
	m.method = "ss";
	m.frames = static_cast<int>(grids.frame());
	return m;
}

SafetyMapData ProjectionRules::project(const CLogOddsVoxelMap& voxels, double z_ground_m) const
{
	SafetyMapData m = projectGrid(voxels.geometry(), z_ground_m, [&](int ix, int iy, int iz) { return voxels.isOccupied(ix, iy, iz); });
	m.method = "cs";
	return m;
}

}  // namespace lsm::safety
