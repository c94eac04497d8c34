#pragma once
// Private: scanning a 2D grid outwards from a cell (shared by the analysis and the projection rules).
#include <cstddef>
#include <optional>

#include "lsm/core/GridGeometry.h"

namespace lsm::safety::detail
{
/** The 4 directions: +x, -x, +y, -y. */
constexpr int kDx[4] = {1, -1, 0, 0}, kDy[4] = {0, 0, 1, -1};

/** From cell (x, y) in direction d (0..3), the first cell within `reach` steps for which
 * `skip(linear index)` is false, as its linear index; nullopt if every cell up to `reach` (or up
 * to the grid's edge) is skipped. */
template <typename Skip>
std::optional<size_t> firstOutwards(const GridGeometry& g, int x, int y, int d, int reach, Skip skip)
{
	for (int k = 1; k <= reach; ++k)
	{
		const int nx = x + kDx[d] * k, ny = y + kDy[d] * k;
		if (!g.contains(nx, ny)) return std::nullopt;
		const size_t nc = g.linear(nx, ny);
		if (!skip(nc)) return nc;
	}
	return std::nullopt;
}
/** Calls f(linear index) for each of the up to 8 neighbours of cell c that lie in the grid. */
template <typename F>
void forEachNeighbour8(const GridGeometry& g, size_t c, F&& f)
{
	const int x = static_cast<int>(c % g.width), y = static_cast<int>(c / g.width);
	for (int dy = -1; dy <= 1; ++dy)
		for (int dx = -1; dx <= 1; ++dx)
			if ((dx != 0 || dy != 0) && g.contains(x + dx, y + dy)) f(g.linear(x + dx, y + dy));
}
}  // namespace lsm::safety::detail
