#pragma once
/** @file GridGeometry.h
 * Index math of every 2D lsm grid (ground truth, safety map, motion grid).
 *
 * Conventions (written once, see README "Conventions"):
 * - cell (ix, iy): ix along +x (east), iy along +y (north); iy = 0 is the southern-most row;
 * - `origin_x_m, origin_y_m` is the lower-left *corner* of cell (0, 0) (ROS map_server origin);
 * - the centre of cell (ix, iy) is origin + (ix + 0.5, iy + 0.5) * resolution;
 * - images are written north up: image row r holds iy = height - 1 - r.
 */
#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

namespace lsm
{
struct CellIndex
{
	int ix = 0, iy = 0;
	bool operator==(const CellIndex& o) const { return ix == o.ix && iy == o.iy; }
};

struct GridGeometry
{
	int width = 0;	//!< cells along x
	int height = 0;	 //!< cells along y
	double resolution_m = 0.05;	 //!< cell side [m]
	double origin_x_m = 0.0;  //!< x of the lower-left corner of cell (0,0) [m]
	double origin_y_m = 0.0;  //!< y of the lower-left corner of cell (0,0) [m]

	/** Grid covering [x0,x1] x [y0,y1] (extended to whole cells). */
	static GridGeometry covering(double x0, double y0, double x1, double y1, double res_m)
	{
		GridGeometry g;
		g.resolution_m = res_m;
		g.origin_x_m = x0;
		g.origin_y_m = y0;
		g.width = static_cast<int>(std::ceil((x1 - x0) / res_m - 1e-9));
		g.height = static_cast<int>(std::ceil((y1 - y0) / res_m - 1e-9));
		return g;
	}
	size_t cellCount() const { return static_cast<size_t>(width) * static_cast<size_t>(height); }
	bool contains(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width && iy < height; }
	size_t linear(int ix, int iy) const { return static_cast<size_t>(iy) * width + ix; }
	double centreX(int ix) const { return origin_x_m + (ix + 0.5) * resolution_m; }
	double centreY(int iy) const { return origin_y_m + (iy + 0.5) * resolution_m; }
	/** Cell that contains the point, or nullopt outside the grid. */
	std::optional<CellIndex> cellOf(double x, double y) const
	{
		const int ix = static_cast<int>(std::floor((x - origin_x_m) / resolution_m));
		const int iy = static_cast<int>(std::floor((y - origin_y_m) / resolution_m));
		if (!contains(ix, iy)) return std::nullopt;
		return CellIndex{ix, iy};
	}
	/** Whether [x0,x1] x [y0,y1] lies inside the grid. */
	bool covers(double x0, double y0, double x1, double y1) const
	{
		return x0 >= origin_x_m && y0 >= origin_y_m && x1 <= origin_x_m + width * resolution_m && y1 <= origin_y_m + height * resolution_m;
	}
	/** The grid grown by whole cells (same lattice) so it covers [x0,x1] x [y0,y1] with margin_m
	 * to spare on each side it grows; add_x, add_y = cells added on the west and south sides. */
	GridGeometry grownToCover(double x0, double y0, double x1, double y1, double margin_m, int& add_x, int& add_y) const
	{
		const double r = resolution_m, gx1 = origin_x_m + width * r, gy1 = origin_y_m + height * r;
		auto cells = [&](double d) { return d > 0 ? static_cast<int>(std::ceil((d + margin_m) / r)) : 0; };
		add_x = cells(origin_x_m - x0), add_y = cells(origin_y_m - y0);
		GridGeometry n = *this;
		n.width += add_x + cells(x1 - gx1), n.height += add_y + cells(y1 - gy1);
		n.origin_x_m -= add_x * r, n.origin_y_m -= add_y * r;
		return n;
	}
};

/** A layer of grid `from` copied into the grown grid `to` (GridGeometry::grownToCover), new cells
 * set to `fill`. */
template <class T>
std::vector<T> regridLayer(const std::vector<T>& v, const GridGeometry& from, const GridGeometry& to, int add_x, int add_y, T fill)
{
	std::vector<T> out(to.cellCount(), fill);
	if (v.size() != from.cellCount()) return out;
	for (int iy = 0; iy < from.height; ++iy)
		for (int ix = 0; ix < from.width; ++ix) out[to.linear(ix + add_x, iy + add_y)] = v[from.linear(ix, iy)];
	return out;
}

}  // namespace lsm
