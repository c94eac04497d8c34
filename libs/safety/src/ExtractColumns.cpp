// Step 1 of the safety analysis: voxel columns -> vertical runs of occupied voxels.
#include <algorithm>

#include "lsm/maps/CLogOddsVoxelMap.h"
#include "lsm/safety/SafetyAnalyzer.h"

namespace lsm::safety
{
ColumnSurfaces SafetyAnalyzer::extractColumns(const CLogOddsVoxelMap& map)
{
	const auto& vg = map.geometry();
	ColumnSurfaces out;
	out.geom.width = vg.nx;
	out.geom.height = vg.ny;
	out.geom.resolution_m = vg.resolution_m;
	out.geom.origin_x_m = vg.x0;
	out.geom.origin_y_m = vg.y0;
	out.columns.assign(out.geom.cellCount(), {});
	const float r = static_cast<float>(vg.resolution_m);
	for (int iy = 0; iy < vg.ny; ++iy)
		for (int ix = 0; ix < vg.nx; ++ix)
		{
			auto& col = out.columns[out.geom.linear(ix, iy)];
			int run_start = -1, last = -2;
			auto close = [&](int top) {
				const auto p = map.voxelPoint(ix, iy, top);
				const float zt = std::clamp(p.z, static_cast<float>(vg.centreZ(top)) - r / 2, static_cast<float>(vg.centreZ(top)) + r / 2);
				Surface s;
				s.z_lo = static_cast<float>(vg.centreZ(run_start)) - r / 2;
				s.z_top = zt;
				s.x = p.x, s.y = p.y;
				if (!col.empty()) col.back().gap_above = s.z_lo - col.back().z_top;
				col.push_back(s);
			};
			for (int iz = 0; iz < vg.nz; ++iz)
			{
				if (!map.isOccupied(ix, iy, iz)) continue;
				if (iz > last + 2)	// a gap of two or more free voxels starts a new run
				{
					if (run_start >= 0) close(last);
					run_start = iz;
				}
				last = iz;
			}
			if (run_start >= 0) close(last);
		}
	return out;
}
}  // namespace lsm::safety
