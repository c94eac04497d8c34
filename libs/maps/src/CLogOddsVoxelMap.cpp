#include "lsm/maps/CLogOddsVoxelMap.h"

#include <vector>  // before CLogOddsGridMapLUT.h, which misses it in MRPT 2.5.8
//
#include <mrpt/maps/CLogOddsGridMapLUT.h>
#include <mrpt/config/CConfigFileBase.h>
#include <mrpt/obs/CObservationPointCloud.h>

#include <algorithm>
#include <limits>
#include <cmath>

#include "MapWindows.h"
#include "lsm/core/Params.h"

namespace lsm
{
MAP_DEFINITION_REGISTER("lsm::CLogOddsVoxelMap,logOddsVoxelMap", lsm::CLogOddsVoxelMap)

CLogOddsVoxelMap::TMapDefinition::TMapDefinition() = default;

void CLogOddsVoxelMap::TMapDefinition::loadFromConfigFile_map_specific(const mrpt::config::CConfigFileBase& cfg, const std::string& prefix)
{
	detail::loadVoxelWindow(cfg, prefix + "_creationOpts", size_x_m, size_y_m, size_z_m, z_min_m, resolution_m);
	insertionOpts.loadFromConfigFile(cfg, prefix + "_insertOpts");
}

void CLogOddsVoxelMap::TMapDefinition::dumpToTextStream_map_specific(std::ostream& out) const
{
	detail::dumpVoxelWindow(out, size_x_m, size_y_m, size_z_m, z_min_m, resolution_m);
	insertionOpts.dumpToTextStream(out);
}

mrpt::maps::CMetricMap* CLogOddsVoxelMap::internal_CreateFromMapDefinition(const mrpt::maps::TMetricMapInitializer& _def)
{
	const auto& def = dynamic_cast<const CLogOddsVoxelMap::TMapDefinition&>(_def);
	auto* m = new CLogOddsVoxelMap(def.size_x_m, def.size_y_m, def.size_z_m, def.z_min_m, def.resolution_m);
	m->insertionOptions = def.insertionOpts;
	m->updateThresholds();
	return m;
}

IMPLEMENTS_SERIALIZABLE(CLogOddsVoxelMap, CMetricMap, lsm)

void CLogOddsVoxelMap::TInsertionOptions::loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section)
{
	requireKnownKeys(cfg, section, {"hit_prob", "miss_prob", "clamp_min_prob", "clamp_max_prob", "occupied_prob", "max_range_m", "decorrelate", "free_margin_m", "free_margin_rel", "vote_ratio", "hit_range_ref_m"});
	LSM_LOAD_PARAM(hit_prob);
	LSM_LOAD_PARAM(miss_prob);
	LSM_LOAD_PARAM(clamp_min_prob);
	LSM_LOAD_PARAM(clamp_max_prob);
	LSM_LOAD_PARAM(occupied_prob);
	LSM_LOAD_PARAM(max_range_m);
	LSM_LOAD_PARAM(decorrelate);
	LSM_LOAD_PARAM(free_margin_m);
	LSM_LOAD_PARAM(free_margin_rel);
	LSM_LOAD_PARAM(vote_ratio);
	LSM_LOAD_PARAM(hit_range_ref_m);
	requireInRange(section, "hit_prob", hit_prob, 0.51, 0.999);
	requireInRange(section, "miss_prob", miss_prob, 0.001, 0.49);
	requireInRange(section, "clamp_min_prob", clamp_min_prob, 0.001, 0.5);
	requireInRange(section, "clamp_max_prob", clamp_max_prob, 0.5, 0.999);
	requireInRange(section, "occupied_prob", occupied_prob, 0.5, clamp_max_prob);
	requirePositive(section, "max_range_m", max_range_m);
	requireInRange(section, "free_margin_m", free_margin_m, 0, 5);
	requireInRange(section, "free_margin_rel", free_margin_rel, 0, 1);
	requireInRange(section, "vote_ratio", vote_ratio, 0, 1000);
	requireInRange(section, "hit_range_ref_m", hit_range_ref_m, 0, 1000);
}

void CLogOddsVoxelMap::TInsertionOptions::saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const
{
	MRPT_SAVE_CONFIG_VAR_COMMENT(hit_prob, "P(occupied | a point ends in the voxel)");
	MRPT_SAVE_CONFIG_VAR_COMMENT(miss_prob, "P(occupied | a ray passes through)");
	MRPT_SAVE_CONFIG_VAR_COMMENT(clamp_min_prob, "lower probability clamp");
	MRPT_SAVE_CONFIG_VAR_COMMENT(clamp_max_prob, "upper probability clamp");
	MRPT_SAVE_CONFIG_VAR_COMMENT(occupied_prob, "occupied above this probability");
	MRPT_SAVE_CONFIG_VAR_COMMENT(max_range_m, "ignore points farther than this [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(decorrelate, "one point per voxel per time step");
	MRPT_SAVE_CONFIG_VAR_COMMENT(free_margin_m, "free space ends this far before a point [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(free_margin_rel, "plus this fraction of the range");
	MRPT_SAVE_CONFIG_VAR_COMMENT(vote_ratio, "per-step vote: a hit voxel is missed when its rays carry > ratio x its points (0 = off)");
	MRPT_SAVE_CONFIG_VAR_COMMENT(hit_range_ref_m, "beyond this range a hit adds log-odds(hit_prob) * (ref / range)^2 (0 = off) [m]");
}

mrpt::maps::CLogOddsGridMapLUT<int8_t>& CLogOddsVoxelMap::lut()
{
	static mrpt::maps::CLogOddsGridMapLUT<int8_t> t;
	return t;
}

CLogOddsVoxelMap::CLogOddsVoxelMap(double sx, double sy, double sz, double z_min, double res)
{
	geom_.resolution_m = res;
	geom_.nx = std::max(1, static_cast<int>(std::lround(sx / res)));
	geom_.ny = std::max(1, static_cast<int>(std::lround(sy / res)));
	geom_.nz = std::max(1, static_cast<int>(std::lround(sz / res)));
	geom_.x0 = -0.5 * geom_.nx * res;
	geom_.y0 = -0.5 * geom_.ny * res;
	geom_.z0 = z_min;
	internal_clear();
	updateThresholds();
}

void CLogOddsVoxelMap::updateThresholds()
{
	// Exact conversion in the LUT's units (1/16 per log-odds unit); its p2l table is coarser.
	auto p2l = [](double p) { return static_cast<int>(std::lround(16.0 * std::log(p / (1.0 - p)))); };
	hit_inc_ = static_cast<int8_t>(std::max(1, p2l(insertionOptions.hit_prob)));
	miss_dec_ = static_cast<int8_t>(std::max(1, -p2l(insertionOptions.miss_prob)));
	clamp_min_ = static_cast<int8_t>(p2l(insertionOptions.clamp_min_prob));
	clamp_max_ = static_cast<int8_t>(p2l(insertionOptions.clamp_max_prob));
	occ_threshold_ = static_cast<int8_t>(p2l(insertionOptions.occupied_prob));
}

void CLogOddsVoxelMap::internal_clear()
{
	const size_t n = geom_.count();
	cells_.assign(n, 0);
	weights_.assign(n, 0);
	offsets_.assign(3 * n, 0);
	stamp_.assign(n, 0);
	step_slot_.assign(n, std::numeric_limits<uint32_t>::max());	// insertion scratch (any value is valid)
	step_points_.clear();  // allocated by the first insertion that votes
	step_pass_.clear();
	step_ = 0;
}

float CLogOddsVoxelMap::probability(int ix, int iy, int iz) const { return lut().l2p(logOdds(ix, iy, iz)); }

mrpt::math::TPoint3Df CLogOddsVoxelMap::voxelPoint(int ix, int iy, int iz) const
{
	const size_t i = geom_.linear(ix, iy, iz);
	const float k = static_cast<float>(geom_.resolution_m / 256.0);
	return {static_cast<float>(geom_.centreX(ix)) + offsets_[3 * i] * k, static_cast<float>(geom_.centreY(iy)) + offsets_[3 * i + 1] * k,
			static_cast<float>(geom_.centreZ(iz)) + offsets_[3 * i + 2] * k};
}

void CLogOddsVoxelMap::occupiedColumnBits(std::vector<uint64_t>& bits, int& words_per_column) const
{
	const auto& g = geom_;
	const int words = (g.nz + 63) / 64;
	words_per_column = words;
	const size_t columns = static_cast<size_t>(g.nx) * g.ny;
	bits.assign(columns * words, 0);
	const int8_t thr = occ_threshold_;
	constexpr size_t kBlock = 2048;	 // columns per pass: their words stay in cache across the z slices
	for (size_t c0 = 0; c0 < columns; c0 += kBlock)
	{
		const size_t c1 = std::min(columns, c0 + kBlock);
		for (int iz = 0; iz < g.nz; ++iz)
		{
			const int8_t* slice = cells_.data() + g.linear(0, 0, iz);
			uint64_t* word = bits.data() + static_cast<size_t>(iz / 64) * columns;
			const int shift = iz % 64;
			for (size_t c = c0; c < c1; ++c) word[c] |= static_cast<uint64_t>(slice[c] > thr) << shift;	 // branch-free: vectorizes
		}
	}
}

void CLogOddsVoxelMap::forEachOccupied(const std::function<void(int, int, int, const mrpt::math::TPoint3Df&)>& fn) const
{
	for (int iz = 0; iz < geom_.nz; ++iz)
		for (int iy = 0; iy < geom_.ny; ++iy)
		{
			const size_t row = geom_.linear(0, iy, iz);
			for (int ix = 0; ix < geom_.nx; ++ix)
				if (cells_[row + ix] > occ_threshold_) fn(ix, iy, iz, voxelPoint(ix, iy, iz));
		}
}

size_t CLogOddsVoxelMap::countOccupied() const
{
	size_t n = 0;
	for (int8_t c : cells_) n += c > occ_threshold_;
	return n;
}

size_t CLogOddsVoxelMap::memoryBytes() const
{
	return cells_.size() + weights_.size() * sizeof(float) + offsets_.size() + stamp_.size() * sizeof(uint16_t) + step_points_.size() + step_pass_.size() * sizeof(uint16_t) +
		   step_slot_.size() * sizeof(uint32_t) + step_voxels_.capacity() * sizeof(StepVoxel);
}

bool CLogOddsVoxelMap::isEmpty() const { return countOccupied() == 0; }

std::string CLogOddsVoxelMap::asString() const
{
	return mrpt::format("CLogOddsVoxelMap %dx%dx%d voxels of %.3f m, origin (%.2f, %.2f, %.2f), %zu occupied", geom_.nx, geom_.ny, geom_.nz,
						geom_.resolution_m, geom_.x0, geom_.y0, geom_.z0, countOccupied());
}

bool CLogOddsVoxelMap::internal_insertObservation(const mrpt::obs::CObservation& obs, const std::optional<const mrpt::poses::CPose3D>& robotPose)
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
	insertPointCloud(pts, T_map_sensor.translation());
	return true;
}

double CLogOddsVoxelMap::internal_computeObservationLikelihood(const mrpt::obs::CObservation&, const mrpt::poses::CPose3D&) const
{
	return 0.0;	 // not used for localization: lsm takes the pose from laser ICP-SLAM
}
}  // namespace lsm
