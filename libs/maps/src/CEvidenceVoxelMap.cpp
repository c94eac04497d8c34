#include "lsm/maps/CEvidenceVoxelMap.h"

#include <mrpt/config/CConfigFileBase.h>
#include <mrpt/maps/CPointsMap.h>
#include <mrpt/obs/CObservationPointCloud.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "MapWindows.h"
#include "lsm/core/Params.h"

namespace lsm
{
MAP_DEFINITION_REGISTER("lsm::CEvidenceVoxelMap,evidenceVoxelMap", lsm::CEvidenceVoxelMap)

CEvidenceVoxelMap::TMapDefinition::TMapDefinition() = default;

void CEvidenceVoxelMap::TMapDefinition::loadFromConfigFile_map_specific(const mrpt::config::CConfigFileBase& cfg, const std::string& prefix)
{
	detail::loadVoxelWindow(cfg, prefix + "_creationOpts", size_x_m, size_y_m, size_z_m, z_min_m, resolution_m);
	insertionOpts.loadFromConfigFile(cfg, prefix + "_insertOpts");
}

void CEvidenceVoxelMap::TMapDefinition::dumpToTextStream_map_specific(std::ostream& out) const
{
	detail::dumpVoxelWindow(out, size_x_m, size_y_m, size_z_m, z_min_m, resolution_m);
	insertionOpts.dumpToTextStream(out);
}

mrpt::maps::CMetricMap* CEvidenceVoxelMap::internal_CreateFromMapDefinition(const mrpt::maps::TMetricMapInitializer& _def)
{
	const auto& def = dynamic_cast<const CEvidenceVoxelMap::TMapDefinition&>(_def);
	auto* m = new CEvidenceVoxelMap(def.size_x_m, def.size_y_m, def.size_z_m, def.z_min_m, def.resolution_m);
	m->insertionOptions = def.insertionOpts;
	return m;
}

IMPLEMENTS_SERIALIZABLE(CEvidenceVoxelMap, CMetricMap, lsm)

namespace
{
const char* generalName(CEvidenceVoxelMap::GeneralPoints g)
{
	using G = CEvidenceVoxelMap::GeneralPoints;
	return g == G::Both ? "both" : g == G::Horizontal ? "horizontal" : g == G::Vertical ? "vertical" : "ignore";
}
}  // namespace

void CEvidenceVoxelMap::TInsertionOptions::loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section)
{
	requireKnownKeys(cfg, section, {"increment", "occupied_threshold", "decay_per_frame", "max_evidence", "general_points"});
	LSM_LOAD_PARAM(increment);
	LSM_LOAD_PARAM(occupied_threshold);
	LSM_LOAD_PARAM(decay_per_frame);
	LSM_LOAD_PARAM(max_evidence);
	std::string general = generalName(general_points);
	loadValue(cfg, section, "general_points", general);
	if (general == "both") general_points = GeneralPoints::Both;
	else if (general == "horizontal") general_points = GeneralPoints::Horizontal;
	else if (general == "vertical") general_points = GeneralPoints::Vertical;
	else if (general == "ignore") general_points = GeneralPoints::Ignore;
	else throwConfigError(section, "general_points", "'" + general + "' is not one of both, horizontal, vertical, ignore");
	requirePositive(section, "increment", increment);
	requireInRange(section, "occupied_threshold", occupied_threshold, 0, 1e6);
	requireInRange(section, "decay_per_frame", decay_per_frame, 0, 1e6);
	if (!(max_evidence > occupied_threshold))
		throwConfigError(section, "max_evidence", "must be above occupied_threshold (" + std::to_string(occupied_threshold) + ")");
}

void CEvidenceVoxelMap::TInsertionOptions::saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const
{
	MRPT_SAVE_CONFIG_VAR_COMMENT(increment, "evidence a touched cell gains per frame (once per frame)");
	MRPT_SAVE_CONFIG_VAR_COMMENT(occupied_threshold, "occupied when evidence > this");
	MRPT_SAVE_CONFIG_VAR_COMMENT(decay_per_frame, "evidence every cell loses per frame (0 = off)");
	MRPT_SAVE_CONFIG_VAR_COMMENT(max_evidence, "evidence clamp");
	c.write(s, "general_points", std::string(generalName(general_points)), 30, 30, "points of no plane kind: both | horizontal | vertical | ignore");
}

CEvidenceVoxelMap::CEvidenceVoxelMap(double sx, double sy, double sz, double z_min, double res)
{
	geom_.resolution_m = res;
	geom_.nx = std::max(1, static_cast<int>(std::lround(sx / res)));
	geom_.ny = std::max(1, static_cast<int>(std::lround(sy / res)));
	geom_.nz = std::max(1, static_cast<int>(std::lround(sz / res)));
	geom_.x0 = -0.5 * geom_.nx * res;
	geom_.y0 = -0.5 * geom_.ny * res;
	geom_.z0 = z_min;
	internal_clear();
}

void CEvidenceVoxelMap::internal_clear()
{
	horizontal_.assign(geom_.count(), Cell{});
	vertical_.assign(geom_.count(), Cell{});
	frame_ = 0;
}

template <typename GetPoint>
size_t CEvidenceVoxelMap::insertPoints(size_t n, GetPoint get, const std::vector<uint8_t>& kinds)
{
	if (!kinds.empty() && kinds.size() != n)
		throw std::invalid_argument("CEvidenceVoxelMap::insertFrame: " + std::to_string(kinds.size()) + " kinds for " + std::to_string(n) + " points");
	const uint32_t f = ++frame_;
	const auto& o = insertionOptions;
	const float inc = static_cast<float>(o.increment), cap = static_cast<float>(o.max_evidence), decay = static_cast<float>(o.decay_per_frame);
	// Bit 0: horizontal grid, bit 1: vertical grid.
	const uint8_t general = o.general_points == GeneralPoints::Both ? 3 : o.general_points == GeneralPoints::Horizontal ? 1 : o.general_points == GeneralPoints::Vertical ? 2 : 0;
	const uint8_t maskOf[4] = {general, 1, 2, general};
	// Cell of a point exactly as VoxelGridGeometry::toIx/toIy/toIz compute it (double division),
	// so a caller's geometry().toIx(p.x) names the cell p was counted in.
	const double res = geom_.resolution_m, x0 = geom_.x0, y0 = geom_.y0, z0 = geom_.z0;
	const double nx = geom_.nx, ny = geom_.ny, nz = geom_.nz;
	size_t touched = 0;
	const auto touch = [&](Cell& c) {
		if (c.frame == f) return;  // once per frame
		float e = c.evidence;
		if (decay > 0) e = std::max(0.0f, e - decay * static_cast<float>(f - c.frame));
		c.evidence = std::min(cap, e + inc);
		c.frame = f;
		++touched;
	};
	for (size_t i = 0; i < n; ++i)
	{
		const uint8_t k = kinds.empty() ? kPointGeneral : kinds[i];
		const uint8_t mask = k < 4 ? maskOf[k] : general;
		if (!mask) continue;
		float x, y, z;
		get(i, x, y, z);
		const double fx = (x - x0) / res, fy = (y - y0) / res, fz = (z - z0) / res;
		if (!(fx >= 0 && fx < nx && fy >= 0 && fy < ny && fz >= 0 && fz < nz)) continue;  // also NaN
		const size_t v = geom_.linear(static_cast<int>(fx), static_cast<int>(fy), static_cast<int>(fz));
		if (mask & 1) touch(horizontal_[v]);
		if (mask & 2) touch(vertical_[v]);
	}
	return touched;
}

size_t CEvidenceVoxelMap::insertFrame(const std::vector<mrpt::math::TPoint3Df>& pts, const std::vector<uint8_t>& kinds)
{
	return insertPoints(
		pts.size(), [&](size_t i, float& x, float& y, float& z) { x = pts[i].x, y = pts[i].y, z = pts[i].z; }, kinds);
}

size_t CEvidenceVoxelMap::insertFrame(const mrpt::maps::CPointsMap& pts, const std::vector<uint8_t>& kinds)
{
	const auto& xs = pts.getPointsBufferRef_x();
	const auto& ys = pts.getPointsBufferRef_y();
	const auto& zs = pts.getPointsBufferRef_z();
	return insertPoints(
		xs.size(), [&](size_t i, float& x, float& y, float& z) { x = xs[i], y = ys[i], z = zs[i]; }, kinds);
}

void CEvidenceVoxelMap::forEachOccupied(EvidenceGrid g, const std::function<void(int, int, int)>& fn) const
{
	const auto& c = cells(g);
	const float thr = static_cast<float>(insertionOptions.occupied_threshold);
	size_t v = 0;
	for (int iz = 0; iz < geom_.nz; ++iz)
		for (int iy = 0; iy < geom_.ny; ++iy)
			for (int ix = 0; ix < geom_.nx; ++ix, ++v)
				if (c[v].evidence > thr && current(c[v]) > thr) fn(ix, iy, iz);
}

size_t CEvidenceVoxelMap::countOccupied(EvidenceGrid g) const
{
	size_t n = 0;
	forEachOccupied(g, [&](int, int, int) { ++n; });
	return n;
}

size_t CEvidenceVoxelMap::memoryBytes() const { return (horizontal_.size() + vertical_.size()) * sizeof(Cell); }

bool CEvidenceVoxelMap::isEmpty() const { return countOccupied(EvidenceGrid::Horizontal) == 0 && countOccupied(EvidenceGrid::Vertical) == 0; }

std::string CEvidenceVoxelMap::asString() const
{
	return mrpt::format("CEvidenceVoxelMap 2 x %dx%dx%d cells of %.3f m, origin (%.2f, %.2f, %.2f), frame %u, occupied %zu horizontal, %zu vertical",
						geom_.nx, geom_.ny, geom_.nz, geom_.resolution_m, geom_.x0, geom_.y0, geom_.z0, frame_,
						countOccupied(EvidenceGrid::Horizontal), countOccupied(EvidenceGrid::Vertical));
}

bool CEvidenceVoxelMap::recentre(double x, double y, double min_move_m)
{
	auto& g = geom_;
	int sx = 0, sy = 0;
	if (!detail::windowShift(g, x, y, min_move_m, sx, sy)) return false;
	detail::shiftVoxels(horizontal_, g, sx, sy);
	detail::shiftVoxels(vertical_, g, sx, sy);
	g.x0 += sx * g.resolution_m;
	g.y0 += sy * g.resolution_m;
	return true;
}

bool CEvidenceVoxelMap::internal_insertObservation(const mrpt::obs::CObservation& obs, const std::optional<const mrpt::poses::CPose3D>& robotPose)
{
	const auto* pc = dynamic_cast<const mrpt::obs::CObservationPointCloud*>(&obs);
	if (!pc || !pc->pointcloud) return false;
	const mrpt::poses::CPose3D T_map_sensor = (robotPose ? *robotPose : mrpt::poses::CPose3D()) + pc->sensorPose;
	const auto& xs = pc->pointcloud->getPointsBufferRef_x();
	const auto& ys = pc->pointcloud->getPointsBufferRef_y();
	const auto& zs = pc->pointcloud->getPointsBufferRef_z();
	std::vector<mrpt::math::TPoint3Df> pts(xs.size());
	for (size_t i = 0; i < xs.size(); ++i)
	{
		double gx, gy, gz;
		T_map_sensor.composePoint(xs[i], ys[i], zs[i], gx, gy, gz);
		pts[i] = {static_cast<float>(gx), static_cast<float>(gy), static_cast<float>(gz)};
	}
	insertFrame(pts, {});
	return true;
}

double CEvidenceVoxelMap::internal_computeObservationLikelihood(const mrpt::obs::CObservation&, const mrpt::poses::CPose3D&) const
{
	return 0.0;	 // not used for localization: lsm takes the pose from laser ICP-SLAM
}
}  // namespace lsm
