#include "lsm/maps/CSafetyGridMap.h"

#include <mrpt/config/CConfigFileBase.h>

#include <cmath>
#include <limits>

#include "MapWindows.h"
#include "lsm/core/Params.h"

namespace lsm
{
MAP_DEFINITION_REGISTER("lsm::CSafetyGridMap,safetyGridMap", lsm::CSafetyGridMap)

CSafetyGridMap::TMapDefinition::TMapDefinition() = default;

void CSafetyGridMap::TMapDefinition::loadFromConfigFile_map_specific(const mrpt::config::CConfigFileBase& cfg, const std::string& prefix)
{
	detail::loadGridExtent(cfg, prefix + "_creationOpts", resolution_m, min_x, max_x, min_y, max_y);
}

void CSafetyGridMap::TMapDefinition::dumpToTextStream_map_specific(std::ostream& out) const
{
	out << "resolution_m = " << resolution_m << "\nmin_x = " << min_x << "\nmax_x = " << max_x << "\nmin_y = " << min_y << "\nmax_y = " << max_y << "\n";
}

mrpt::maps::CMetricMap* CSafetyGridMap::internal_CreateFromMapDefinition(const mrpt::maps::TMetricMapInitializer& _def)
{
	const auto& d = dynamic_cast<const CSafetyGridMap::TMapDefinition&>(_def);
	return new CSafetyGridMap(d.resolution_m, d.min_x, d.max_x, d.min_y, d.max_y);
}

IMPLEMENTS_SERIALIZABLE(CSafetyGridMap, CMetricMap, lsm)

namespace
{
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
}

CSafetyGridMap::CSafetyGridMap(double res, double x_min, double x_max, double y_min, double y_max)
{
	data_.geom = GridGeometry::covering(std::floor(x_min / res) * res, std::floor(y_min / res) * res, x_max, y_max, res);
	internal_clear();
}

void CSafetyGridMap::internal_clear()
{
	const size_t n = data_.geom.cellCount();
	data_.labels.assign(n, code(Label::Unknown));
	data_.height_m.assign(n, kNaN);
	data_.slope_deg.assign(n, kNaN);
	data_.first_frame.assign(n, -1);
	last_frame_.assign(n, -1);
}

void CSafetyGridMap::ensureCovers(double x0, double y0, double x1, double y1)
{
	const auto& g = data_.geom;
	const double gx1 = g.origin_x_m + g.width * g.resolution_m, gy1 = g.origin_y_m + g.height * g.resolution_m;
	if (x0 >= g.origin_x_m && y0 >= g.origin_y_m && x1 <= gx1 && y1 <= gy1) return;
	const double margin = 5.0, r = g.resolution_m;
	// Keep the cell lattice: new origin = old origin - whole cells.
	const int add_l = x0 < g.origin_x_m ? static_cast<int>(std::ceil((g.origin_x_m - x0 + margin) / r)) : 0;
	const int add_b = y0 < g.origin_y_m ? static_cast<int>(std::ceil((g.origin_y_m - y0 + margin) / r)) : 0;
	const int add_r = x1 > gx1 ? static_cast<int>(std::ceil((x1 - gx1 + margin) / r)) : 0;
	const int add_t = y1 > gy1 ? static_cast<int>(std::ceil((y1 - gy1 + margin) / r)) : 0;
	SafetyMapData n;
	n.geom = g;
	n.geom.width += add_l + add_r, n.geom.height += add_b + add_t;
	n.geom.origin_x_m -= add_l * r, n.geom.origin_y_m -= add_b * r;
	const size_t cells = n.geom.cellCount();
	n.labels.assign(cells, code(Label::Unknown));
	n.height_m.assign(cells, kNaN);
	n.slope_deg.assign(cells, kNaN);
	n.first_frame.assign(cells, -1);
	std::vector<int32_t> last(cells, -1);
	for (int iy = 0; iy < g.height; ++iy)
		for (int ix = 0; ix < g.width; ++ix)
		{
			const size_t from = g.linear(ix, iy), to = n.geom.linear(ix + add_l, iy + add_b);
			n.labels[to] = data_.labels[from], n.height_m[to] = data_.height_m[from], n.slope_deg[to] = data_.slope_deg[from];
			n.first_frame[to] = data_.first_frame[from], last[to] = last_frame_[from];
		}
	n.method = data_.method, n.frames = data_.frames;
	data_ = std::move(n);
	last_frame_.swap(last);
}

void CSafetyGridMap::setCell(double x, double y, Label l, float height_m, float slope_deg, int frame)
{
	ensureCovers(x, y, x, y);
	const auto c = data_.geom.cellOf(x, y);
	if (!c) return;
	const size_t i = data_.geom.linear(c->ix, c->iy);
	data_.labels[i] = code(l);
	data_.height_m[i] = height_m;
	data_.slope_deg[i] = slope_deg;
	if (l != Label::Unknown && data_.first_frame[i] < 0) data_.first_frame[i] = frame;
	last_frame_[i] = frame;
}

void CSafetyGridMap::update(const SafetyMapData& local, int frame)
{
	const auto& lg = local.geom;
	if (std::abs(lg.resolution_m - resolution()) > 1e-9) throw std::invalid_argument("CSafetyGridMap::update: resolution mismatch");
	ensureCovers(lg.origin_x_m, lg.origin_y_m, lg.origin_x_m + lg.width * lg.resolution_m, lg.origin_y_m + lg.height * lg.resolution_m);
	for (int iy = 0; iy < lg.height; ++iy)
		for (int ix = 0; ix < lg.width; ++ix)
		{
			const size_t li = lg.linear(ix, iy);
			const Label l = static_cast<Label>(local.labels[li]);
			if (l == Label::Unknown) continue;
			const auto c = data_.geom.cellOf(lg.centreX(ix), lg.centreY(iy));
			if (!c) continue;
			const size_t i = data_.geom.linear(c->ix, c->iy);
			data_.labels[i] = local.labels[li];
			data_.height_m[i] = local.height_m.empty() ? kNaN : local.height_m[li];
			data_.slope_deg[i] = local.slope_deg.empty() ? kNaN : local.slope_deg[li];
			if (data_.first_frame[i] < 0) data_.first_frame[i] = frame;
			last_frame_[i] = frame;
		}
	data_.frames = std::max(data_.frames, frame + 1);
}

bool CSafetyGridMap::isEmpty() const
{
	for (uint8_t l : data_.labels)
		if (l != code(Label::Unknown)) return false;
	return true;
}

std::string CSafetyGridMap::asString() const
{
	const auto& g = data_.geom;
	return mrpt::format("CSafetyGridMap %dx%d cells of %.3f m, origin (%.2f, %.2f)", g.width, g.height, g.resolution_m, g.origin_x_m, g.origin_y_m);
}
}  // namespace lsm
