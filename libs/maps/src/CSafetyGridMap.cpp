#include "lsm/maps/CSafetyGridMap.h"

#include <mrpt/config/CConfigFileBase.h>

#include <cmath>
#include <stdexcept>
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
	votes_.assign(vote_decay_ > 0 ? n : 0, std::array<float, 5>{});
}

uint8_t CSafetyGridMap::vote(std::array<float, 5>& v, uint8_t label) const
{
	const float d = static_cast<float>(vote_decay_);
	for (float& x : v) x *= d;
	v[label] += 1.0f;
	uint8_t best = label;  // a tie keeps the window's label
	for (uint8_t k = 1; k < 5; ++k)
		if (v[k] > v[best]) best = k;
	return best;
}

void CSafetyGridMap::setLabelVoteDecay(double d)
{
	if (!(d >= 0.0 && d < 1.0)) throw std::invalid_argument("CSafetyGridMap::setLabelVoteDecay: the decay must be in [0, 1)");
	vote_decay_ = d;
	votes_.assign(d > 0 ? data_.geom.cellCount() : 0, std::array<float, 5>{});	// votes start afresh
}

void CSafetyGridMap::ensureCovers(double x0, double y0, double x1, double y1)
{
	const auto& g = data_.geom;
	if (g.covers(x0, y0, x1, y1)) return;
	int ax = 0, ay = 0;
	const GridGeometry n = g.grownToCover(x0, y0, x1, y1, 5.0, ax, ay);  // 5 m margin: few regrowths along a route
	data_.labels = regridLayer(data_.labels, g, n, ax, ay, code(Label::Unknown));
	data_.height_m = regridLayer(data_.height_m, g, n, ax, ay, kNaN);
	data_.slope_deg = regridLayer(data_.slope_deg, g, n, ax, ay, kNaN);
	data_.first_frame = regridLayer(data_.first_frame, g, n, ax, ay, int32_t{-1});
	last_frame_ = regridLayer(last_frame_, g, n, ax, ay, int32_t{-1});
	if (!votes_.empty()) votes_ = regridLayer(votes_, g, n, ax, ay, std::array<float, 5>{});
	data_.geom = n;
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
			data_.labels[i] = votes_.empty() ? local.labels[li] : vote(votes_[i], local.labels[li]);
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
