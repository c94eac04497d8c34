#pragma once
// Private to libs/maps: what the maps share — the voxel windows (CLogOddsVoxelMap, CEvidenceVoxelMap)
// their .ini creation block and the scrolling of a window that follows the robot; the growing 2D grids
// (CSafetyGridMap, CMotionDropOffGrid) their extent block.
#include <mrpt/config/CConfigFileBase.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <type_traits>
#include <ostream>
#include <string>
#include <vector>

#include "lsm/core/Params.h"
#include "lsm/maps/CLogOddsVoxelMap.h"	// VoxelGridGeometry

namespace lsm::detail
{
/** The [<prefix>_creationOpts] keys of a voxel window, validated (ConfigError names section and key). */
inline void loadVoxelWindow(const mrpt::config::CConfigFileBase& cfg, const std::string& section, double& size_x_m, double& size_y_m, double& size_z_m,
							double& z_min_m, double& resolution_m)
{
	requireKnownKeys(cfg, section, {"size_x_m", "size_y_m", "size_z_m", "z_min_m", "resolution_m"});
	LSM_LOAD_PARAM(size_x_m);
	LSM_LOAD_PARAM(size_y_m);
	LSM_LOAD_PARAM(size_z_m);
	LSM_LOAD_PARAM(z_min_m);
	LSM_LOAD_PARAM(resolution_m);
	requireInRange(section, "resolution_m", resolution_m, 0.005, 1.0);
	requireInRange(section, "size_x_m", size_x_m, resolution_m, 200);
	requireInRange(section, "size_y_m", size_y_m, resolution_m, 200);
	requireInRange(section, "size_z_m", size_z_m, resolution_m, 50);
}

/** The [<prefix>_creationOpts] keys of a 2D grid that grows (CSafetyGridMap, CMotionDropOffGrid). */
inline void loadGridExtent(const mrpt::config::CConfigFileBase& cfg, const std::string& section, double& resolution_m, double& min_x, double& max_x,
						   double& min_y, double& max_y)
{
	requireKnownKeys(cfg, section, {"resolution_m", "min_x", "max_x", "min_y", "max_y"});
	LSM_LOAD_PARAM(resolution_m);
	LSM_LOAD_PARAM(min_x);
	LSM_LOAD_PARAM(max_x);
	LSM_LOAD_PARAM(min_y);
	LSM_LOAD_PARAM(max_y);
	requireInRange(section, "resolution_m", resolution_m, 0.005, 2.0);
	if (!(max_x > min_x)) throwConfigError(section, "max_x", "must be > min_x");
	if (!(max_y > min_y)) throwConfigError(section, "max_y", "must be > min_y");
}

inline void dumpVoxelWindow(std::ostream& out, double size_x_m, double size_y_m, double size_z_m, double z_min_m, double resolution_m)
{
	out << "size_x_m = " << size_x_m << "\nsize_y_m = " << size_y_m << "\nsize_z_m = " << size_z_m << "\nz_min_m = " << z_min_m
		<< "\nresolution_m = " << resolution_m << "\n";
}

/** The whole-voxel shift (sx, sy) that brings (x, y) to the window's centre; false (no move) while
 * the point is less than `min_move_m` from it along both axes (a negative value: a quarter window,
 * the amortized default). */
inline bool windowShift(const VoxelGridGeometry& g, double x, double y, double min_move_m, int& sx, int& sy)
{
	sx = static_cast<int>(std::lround((x - (g.x0 + 0.5 * g.nx * g.resolution_m)) / g.resolution_m));
	sy = static_cast<int>(std::lround((y - (g.y0 + 0.5 * g.ny * g.resolution_m)) / g.resolution_m));
	if (sx == 0 && sy == 0) return false;
	if (min_move_m < 0) return std::abs(sx) >= g.nx / 4 || std::abs(sy) >= g.ny / 4;
	const int step = std::max(1, static_cast<int>(std::lround(min_move_m / g.resolution_m)));
	return std::abs(sx) >= step || std::abs(sy) >= step;
}

/** Moves one per-voxel array (`per_voxel` entries per voxel) by (sx, sy) voxels: new voxel ix takes
 * old voxel ix + sx; voxels that come in start as `fill`. In place, row runs moved with memmove in
 * the order that reads every source row before it is overwritten (no new 10-32 MB array per move:
 * its page faults made a move cost ~50 ms). */
template <typename T>
void shiftVoxels(std::vector<T>& a, const VoxelGridGeometry& g, int sx, int sy, size_t per_voxel = 1, const T& fill = T{})
{
	static_assert(std::is_trivially_copyable_v<T>, "shiftVoxels moves bytes");
	const int x_lo = std::max(0, -sx), x_hi = std::min(g.nx, g.nx - sx);
	const size_t row_len = per_voxel * static_cast<size_t>(g.nx);
	auto moveRow = [&](int iz, int iy) {
		T* row = a.data() + per_voxel * g.linear(0, iy, iz);
		const int oy = iy + sy;
		if (oy < 0 || oy >= g.ny || x_lo >= x_hi)
		{
			std::fill(row, row + row_len, fill);
			return;
		}
		std::memmove(row + per_voxel * x_lo, a.data() + per_voxel * g.linear(x_lo + sx, oy, iz), per_voxel * (x_hi - x_lo) * sizeof(T));
		std::fill(row, row + per_voxel * x_lo, fill);
		std::fill(row + per_voxel * x_hi, row + row_len, fill);
	};
	// Source = destination + sy rows + sx voxels within the same z slice: with a forward offset the
	// rows are moved in ascending order, with a backward one in descending order.
	const bool forward = static_cast<long>(sy) * g.nx + sx >= 0;
	for (int iz = 0; iz < g.nz; ++iz)
		for (int k = 0; k < g.ny; ++k) moveRow(iz, forward ? k : g.ny - 1 - k);
}
}  // namespace lsm::detail
