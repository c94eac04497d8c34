// Step 1 of the safety analysis: voxel columns (log-odds map or the two evidence grids) -> vertical runs of occupied cells.
#include <algorithm>

#include "lsm/maps/CEvidenceVoxelMap.h"
#include "lsm/maps/CLogOddsVoxelMap.h"
#include "lsm/safety/SafetyAnalyzer.h"

namespace lsm::safety
{
namespace
{
constexpr int kSurfaceWindow = 2;  //!< voxels above and below a run's top voxel that give its surface height

ColumnSurfaces emptyColumns(const VoxelGridGeometry& vg)
{
	ColumnSurfaces out;
	out.geom.width = vg.nx;
	out.geom.height = vg.ny;
	out.geom.resolution_m = vg.resolution_m;
	out.geom.origin_x_m = vg.x0;
	out.geom.origin_y_m = vg.y0;
	out.columns.assign(out.geom.cellCount(), {});
	return out;
}

/** Runs of matter(iz) in one column (a gap of two or more free cells starts a new run); close(lo, top) per run. */
template <typename Matter, typename Close>
void forEachRun(int nz, Matter matter, Close close)
{
	int run_start = -1, last = -2;
	for (int iz = 0; iz < nz; ++iz)
	{
		if (!matter(iz)) continue;
		if (iz > last + 2)
		{
			if (run_start >= 0) close(run_start, last);
			run_start = iz;
		}
		last = iz;
	}
	if (run_start >= 0) close(run_start, last);
}
}  // namespace

ColumnSurfaces SafetyAnalyzer::extractColumns(const CEvidenceVoxelMap& map)
{
	const auto& vg = map.geometry();
	ColumnSurfaces out = emptyColumns(vg);
	const float r = static_cast<float>(vg.resolution_m);
	const auto H = EvidenceGrid::Horizontal;
	for (int iy = 0; iy < vg.ny; ++iy)
		for (int ix = 0; ix < vg.nx; ++ix)
		{
			auto& col = out.columns[out.geom.linear(ix, iy)];
			forEachRun(
				vg.nz, [&](int iz) { return map.isOccupiedAny(ix, iy, iz); },
				[&](int lo, int top) {
					const float zc = static_cast<float>(vg.centreZ(top));
					float zt = zc;
					if (map.isOccupied(H, ix, iy, top))
					{
						// Sub-cell height from the horizontal evidence of the top cell and its two neighbours.
						double w = 0, wz = 0;
						for (int iz = std::max(0, top - 1); iz <= std::min(vg.nz - 1, top + 1); ++iz)
						{
							const double e = map.evidence(H, ix, iy, iz);
							w += e, wz += e * vg.centreZ(iz);
						}
						if (w > 0) zt = std::clamp(static_cast<float>(wz / w), zc - r / 2, zc + r / 2);
					}
					Surface s;
					s.z_lo = static_cast<float>(vg.centreZ(lo)) - r / 2;
					s.z_top = zt;
					s.x = static_cast<float>(vg.centreX(ix)), s.y = static_cast<float>(vg.centreY(iy));
					if (!col.empty()) col.back().gap_above = s.z_lo - col.back().z_top;
					col.push_back(s);
				});
		}
	return out;
}

ColumnSurfaces SafetyAnalyzer::extractColumns(const CLogOddsVoxelMap& map)
{
	const auto& vg = map.geometry();
	ColumnSurfaces out = emptyColumns(vg);
	const float r = static_cast<float>(vg.resolution_m);
	std::vector<uint64_t> bits;
	int words = 0;
	map.occupiedColumnBits(bits, words);
	const size_t columns = out.geom.cellCount();
	for (int iy = 0; iy < vg.ny; ++iy)
		for (int ix = 0; ix < vg.nx; ++ix)
		{
			const size_t c = out.geom.linear(ix, iy);
			bool any = false;
			for (int k = 0; k < words; ++k) any = any || bits[k * columns + c] != 0;
			if (!any) continue;
			auto& col = out.columns[c];
			forEachRun(
				vg.nz, [&](int iz) { return (bits[(iz / 64) * columns + c] >> (iz % 64)) & 1u; },
				[&](int lo, int top) {
					const auto p = map.voxelPoint(ix, iy, top);
					// The surface height: the densest voxel of point weight around the top voxel
					// (free or not), refined by the weighted mean of its and its neighbours' mean
					// points; not the top voxel's own mean point. Stereo noise spreads a surface's
					// points over several voxels, so one voxel's mean sits near its centre and a ramp
					// becomes 5 cm terraces; the point weights (range^-4) let the near, precise views
					// decide, and the densest voxel (not a mean over all) keeps a drop's lip sharp
					// where far views mix the upper and lower surfaces in one column.
					const int z0 = std::max(lo, top - kSurfaceWindow), z1 = std::min(vg.nz - 1, top + kSurfaceWindow);
					int best = top;
					for (int iz = z0; iz <= z1; ++iz)
						if (map.pointWeight(ix, iy, iz) > map.pointWeight(ix, iy, best)) best = iz;
					double w = 0, wz = 0;
					for (int iz = std::max(z0, best - 1); iz <= std::min(z1, best + 1); ++iz)
					{
						const double e = map.pointWeight(ix, iy, iz);
						w += e, wz += e * map.voxelPoint(ix, iy, iz).z;
					}
					const float zc = static_cast<float>(vg.centreZ(top));
					const float zt = w > 0 ? std::clamp(static_cast<float>(wz / w), zc - 1.5f * r, zc + 0.5f * r) : p.z;
					Surface s;
					s.z_lo = static_cast<float>(vg.centreZ(lo)) - r / 2;
					s.z_top = zt;
					s.x = p.x, s.y = p.y;
					if (!col.empty()) col.back().gap_above = s.z_lo - col.back().z_top;
					col.push_back(s);
				});
		}
	return out;
}
}  // namespace lsm::safety
