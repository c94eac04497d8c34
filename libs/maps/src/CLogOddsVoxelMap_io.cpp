// CLogOddsVoxelMap: serialization, text export and 3D visualization.
#include <mrpt/img/color_maps.h>
#include <mrpt/opengl/CPointCloudColoured.h>
#include <mrpt/opengl/CSetOfObjects.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt/serialization/stl_serialization.h>

#include <fstream>
#include <stdexcept>

#include "lsm/maps/CLogOddsVoxelMap.h"

namespace lsm
{
uint8_t CLogOddsVoxelMap::serializeGetVersion() const { return 4; }

void CLogOddsVoxelMap::serializeTo(mrpt::serialization::CArchive& out) const
{
	out << geom_.nx << geom_.ny << geom_.nz << geom_.resolution_m << geom_.x0 << geom_.y0 << geom_.z0;
	const auto& o = insertionOptions;
	out << o.hit_prob << o.miss_prob << o.clamp_min_prob << o.clamp_max_prob << o.occupied_prob << o.max_range_m << o.decorrelate;
	out << o.free_margin_m << o.free_margin_rel;  // v1
	out << o.vote_ratio;  // v2
	out << cells_ << weights_ << offsets_;  // v3: float point weights (v0-v2: uint8 hit counts)
	out << o.hit_range_ref_m;  // v4
	out << genericMapParams;
}

void CLogOddsVoxelMap::serializeFrom(mrpt::serialization::CArchive& in, uint8_t version)
{
	if (version > 4) MRPT_THROW_UNKNOWN_SERIALIZATION_VERSION(version);
	in >> geom_.nx >> geom_.ny >> geom_.nz >> geom_.resolution_m >> geom_.x0 >> geom_.y0 >> geom_.z0;
	auto& o = insertionOptions;
	in >> o.hit_prob >> o.miss_prob >> o.clamp_min_prob >> o.clamp_max_prob >> o.occupied_prob >> o.max_range_m >> o.decorrelate;
	if (version >= 1) in >> o.free_margin_m >> o.free_margin_rel;
	o.vote_ratio = 0.0;
	if (version >= 2) in >> o.vote_ratio;
	in >> cells_;
	if (version >= 3)
		in >> weights_;
	else
	{
		std::vector<uint8_t> hits;	// hit counts (at most 16): read as points at 2 m
		in >> hits;
		weights_.assign(hits.size(), 0.f);
		for (size_t i = 0; i < hits.size(); ++i) weights_[i] = hits[i] / 16.f;
	}
	in >> offsets_;
	o.hit_range_ref_m = 0.0;
	if (version >= 4) in >> o.hit_range_ref_m;
	in >> genericMapParams;
	if (cells_.size() != geom_.count() || weights_.size() != geom_.count() || offsets_.size() != 3 * geom_.count())
		throw std::runtime_error("CLogOddsVoxelMap: serialized arrays do not match the grid size");
	stamp_.assign(geom_.count(), 0);
	step_points_.assign(geom_.count(), 0);
	step_pass_.assign(geom_.count(), 0);
	step_ = 0;
	updateThresholds();
}

void CLogOddsVoxelMap::saveMetricMapRepresentationToFile(const std::string& prefix) const
{
	const std::string path = prefix + "_occupied_voxels.txt";
	std::ofstream f(path);
	if (!f) throw std::runtime_error("cannot write '" + path + "'");
	f << "# occupied voxels: x y z (mean point, map frame, m) probability\n";
	forEachOccupied([&](int ix, int iy, int iz, const mrpt::math::TPoint3Df& p) { f << p.x << ' ' << p.y << ' ' << p.z << ' ' << probability(ix, iy, iz) << '\n'; });
}

void CLogOddsVoxelMap::getVisualizationInto(mrpt::opengl::CSetOfObjects& o) const
{
	if (!genericMapParams.enableSaveAs3DObject) return;
	auto cloud = mrpt::opengl::CPointCloudColoured::Create();
	cloud->setPointSize(3.0f);
	const double zlo = 0.0, zhi = 2.0;
	forEachOccupied([&](int, int, int, const mrpt::math::TPoint3Df& p) {
		float r, g, b;
		mrpt::img::colormap(mrpt::img::cmJET, static_cast<float>(std::clamp((p.z - zlo) / (zhi - zlo), 0.0, 1.0)), r, g, b);
		cloud->push_back(p.x, p.y, p.z, r, g, b);
	});
	o.insert(cloud);
}
}  // namespace lsm
