#include "lsm/safety/ReachMemory.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lsm/safety/SafetyAnalyzer.h"

namespace lsm::safety
{
namespace
{
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
}

void ReachMemory::record(const SafetyAnalysis& a)
{
	const GridGeometry& w = a.map.geom;
	if (a.reachable.size() != w.cellCount() || w.cellCount() == 0) return;
	const double x0 = w.origin_x_m, y0 = w.origin_y_m, x1 = x0 + w.width * w.resolution_m, y1 = y0 + w.height * w.resolution_m;
	if (count_.empty())
	{
		g_ = w;
		count_.assign(g_.cellCount(), 0);
		height_.assign(g_.cellCount(), kNaN);
	}
	else if (!g_.covers(x0, y0, x1, y1))
	{
		int ax = 0, ay = 0;
		const GridGeometry n = g_.grownToCover(x0, y0, x1, y1, 5.0, ax, ay);
		count_ = regridLayer(count_, g_, n, ax, ay, int8_t{0});
		height_ = regridLayer(height_, g_, n, ax, ay, kNaN);
		g_ = n;
	}
	for (int iy = 0; iy < w.height; ++iy)
		for (int ix = 0; ix < w.width; ++ix)
		{
			const size_t li = w.linear(ix, iy);
			const uint8_t v = a.reachable[li];
			if (v != SafetyAnalysis::kNotReached && v != SafetyAnalysis::kReached) continue;
			const auto c = g_.cellOf(w.centreX(ix), w.centreY(iy));
			if (!c) continue;
			const size_t i = g_.linear(c->ix, c->iy);
			if (v == SafetyAnalysis::kReached)
			{
				count_[i] = static_cast<int8_t>(std::min<int>(count_[i] + 1, max_));
				if (li < a.map.height_m.size()) height_[i] = a.map.height_m[li];
			}
			else
				count_[i] = static_cast<int8_t>(std::max<int>(count_[i] - 1, -max_));
		}
}

ReachMemory::Cell ReachMemory::at(double x, double y) const
{
	const auto c = count_.empty() ? std::nullopt : g_.cellOf(x, y);
	if (!c) return {0, kNaN};
	const size_t i = g_.linear(c->ix, c->iy);
	return {count_[i], height_[i]};
}
}  // namespace lsm::safety
