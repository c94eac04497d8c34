// CEvidenceVoxelMap: serialization (sparse: only cells with evidence), text export, 3D visualization.
#include <mrpt/opengl/CPointCloudColoured.h>
#include <mrpt/opengl/CSetOfObjects.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt/serialization/stl_serialization.h>

#include <sstream>
#include <stdexcept>

#include "lsm/core/FileUtils.h"
#include "lsm/maps/CEvidenceVoxelMap.h"

namespace lsm
{
uint8_t CEvidenceVoxelMap::serializeGetVersion() const { return 0; }

void CEvidenceVoxelMap::serializeTo(mrpt::serialization::CArchive& out) const
{
	out << geom_.nx << geom_.ny << geom_.nz << geom_.resolution_m << geom_.x0 << geom_.y0 << geom_.z0;
	const auto& o = insertionOptions;
	out << o.increment << o.occupied_threshold << o.decay_per_frame << o.max_evidence << static_cast<uint8_t>(o.general_points);
	out << frame_;
	for (const auto* grid : {&horizontal_, &vertical_})
	{
		std::vector<uint32_t> index, frames;
		std::vector<float> evidence;
		for (size_t v = 0; v < grid->size(); ++v)
			if ((*grid)[v].evidence > 0) index.push_back(static_cast<uint32_t>(v)), evidence.push_back((*grid)[v].evidence), frames.push_back((*grid)[v].frame);
		out << index << evidence << frames;
	}
	out << genericMapParams;
}

void CEvidenceVoxelMap::serializeFrom(mrpt::serialization::CArchive& in, uint8_t version)
{
	if (version > 0) MRPT_THROW_UNKNOWN_SERIALIZATION_VERSION(version);
	in >> geom_.nx >> geom_.ny >> geom_.nz >> geom_.resolution_m >> geom_.x0 >> geom_.y0 >> geom_.z0;
	if (geom_.nx <= 0 || geom_.ny <= 0 || geom_.nz <= 0 || !(geom_.resolution_m > 0))
		throw std::runtime_error("CEvidenceVoxelMap: serialized grid size is not positive");
	auto& o = insertionOptions;
	uint8_t general = 0;
	in >> o.increment >> o.occupied_threshold >> o.decay_per_frame >> o.max_evidence >> general;
	if (general > 3) throw std::runtime_error("CEvidenceVoxelMap: serialized general_points code " + std::to_string(general) + " is not 0..3");
	o.general_points = static_cast<GeneralPoints>(general);
	in >> frame_;
	for (auto* grid : {&horizontal_, &vertical_})
	{
		std::vector<uint32_t> index, frames;
		std::vector<float> evidence;
		in >> index >> evidence >> frames;
		if (evidence.size() != index.size() || frames.size() != index.size())
			throw std::runtime_error("CEvidenceVoxelMap: serialized cell arrays differ in length");
		grid->assign(geom_.count(), Cell{});
		for (size_t k = 0; k < index.size(); ++k)
		{
			if (index[k] >= grid->size()) throw std::runtime_error("CEvidenceVoxelMap: serialized cell index outside the grid");
			(*grid)[index[k]] = Cell{evidence[k], frames[k]};
		}
	}
	in >> genericMapParams;
}

void CEvidenceVoxelMap::saveMetricMapRepresentationToFile(const std::string& prefix) const
{
	std::ostringstream f;
	f << "# occupied evidence cells: x y z (cell centre, map frame, m) grid (H = horizontal planes, V = vertical) evidence\n";
	for (const EvidenceGrid g : {EvidenceGrid::Horizontal, EvidenceGrid::Vertical})
		forEachOccupied(g, [&](int ix, int iy, int iz) {
			f << geom_.centreX(ix) << ' ' << geom_.centreY(iy) << ' ' << geom_.centreZ(iz) << (g == EvidenceGrid::Horizontal ? " H " : " V ")
			  << evidence(g, ix, iy, iz) << '\n';
		});
	writeTextFileAtomically(prefix + "_evidence_cells.txt", f.str());
}

void CEvidenceVoxelMap::getVisualizationInto(mrpt::opengl::CSetOfObjects& o) const
{
	if (!genericMapParams.enableSaveAs3DObject) return;
	struct Style
	{
		EvidenceGrid grid;
		const char* name;
		float r, g, b;
	};
	for (const Style& s : {Style{EvidenceGrid::Horizontal, "evidence_horizontal", 0.15f, 0.45f, 1.0f}, Style{EvidenceGrid::Vertical, "evidence_vertical", 1.0f, 0.55f, 0.0f}})
	{
		auto cloud = mrpt::opengl::CPointCloudColoured::Create();
		cloud->setName(s.name);
		cloud->setPointSize(3.0f);
		forEachOccupied(s.grid, [&](int ix, int iy, int iz) {
			cloud->push_back(static_cast<float>(geom_.centreX(ix)), static_cast<float>(geom_.centreY(iy)), static_cast<float>(geom_.centreZ(iz)), s.r, s.g, s.b);
		});
		o.insert(cloud);
	}
}
}  // namespace lsm
