#pragma once
/** @file ColumnSurfaces.h
 * Step 1 of the 2009 safety analysis: the occupied voxels of each (x, y) column of the 3D model
 * as vertical runs ("surfaces": a run's top with the free gap above it), plus the points of each
 * run's top voxel for plane fitting. A pure data structure with index math; no MRPT types.
 */
#include <cstdint>
#include <vector>

#include "lsm/core/GridGeometry.h"

namespace lsm::safety
{
struct Surface
{
	float z_lo = 0;	 //!< bottom of the run [m]
	float z_top = 0;  //!< top of the run (mean hit height of its top voxel) [m]
	float gap_above = 1e9f;	 //!< free space to the next run above [m] (1e9 = none)
	float x = 0, y = 0;	 //!< mean point of the top voxel (for plane fits) [m]
};

struct ColumnSurfaces
{
	GridGeometry geom;	//!< the xy footprint of the voxel window
	std::vector<std::vector<Surface>> columns;	//!< geom.cellCount() columns, runs bottom-up

	const std::vector<Surface>& at(int ix, int iy) const { return columns[geom.linear(ix, iy)]; }
	bool empty(int ix, int iy) const { return columns[geom.linear(ix, iy)].empty(); }
};

}  // namespace lsm::safety
