// CSafetyGridMap: the DESIGN §2 files, the ROS costmap, serialization and 3D visualization.
#include <mrpt/img/CImage.h>
#include <mrpt/opengl/CSetOfObjects.h>
#include <mrpt/opengl/CTexturedPlane.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt/serialization/stl_serialization.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <stdexcept>

#include "lsm/core/FileUtils.h"
#include "lsm/core/ImageFiles.h"
#include "lsm/maps/CSafetyGridMap.h"

namespace lsm
{
void writeCostmap(const std::string& dir, const SafetyMapData& m)
{
	const auto& g = m.geom;
	cv::Mat img(g.height, g.width, CV_8UC1);
	for (int iy = 0; iy < g.height; ++iy)
		for (int ix = 0; ix < g.width; ++ix)
		{
			const Label l = m.labelAt(ix, iy);
			img.at<uint8_t>(g.height - 1 - iy, ix) = l == Label::Ground ? 254 : l == Label::Unknown ? 205 : 0;
		}
	const std::string pgm = (std::filesystem::path(dir) / "costmap.pgm").string();
	writeImageAtomically(pgm, img);
	std::ostringstream y;
	y.precision(9);
	y << "# ROS map_server occupancy map of an lsm safety map: ground free, unknown 205, hazards occupied\n"
	  << "image: costmap.pgm\nmode: trinary\nresolution: " << g.resolution_m << "\norigin: [" << g.origin_x_m << ", " << g.origin_y_m
	  << ", 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
	writeTextFileAtomically((std::filesystem::path(dir) / "costmap.yaml").string(), y.str());
}

void CSafetyGridMap::writeFiles(const std::string& dir, const std::string& method, int frames, const TimedPoses& path) const
{
	SafetyMapData m = data_;
	m.method = method;
	m.frames = frames;
	m.first_frame.clear();	// first-labelled frames are reported in report.json, not as a layer
	writeSafetyMap(dir, m);
	std::vector<std::pair<double, double>> xy;
	for (const auto& p : path) xy.emplace_back(p.pose.x(), p.pose.y());
	writeSafetyMapPng((std::filesystem::path(dir) / "safety_map.png").string(), m, xy);
	writeCostmap(dir, m);
}

void CSafetyGridMap::saveMetricMapRepresentationToFile(const std::string& prefix) const { writeFiles(prefix + "_safety_map", data_.method, data_.frames, {}); }

uint8_t CSafetyGridMap::serializeGetVersion() const { return 0; }

void CSafetyGridMap::serializeTo(mrpt::serialization::CArchive& out) const
{
	const auto& g = data_.geom;
	out << g.width << g.height << g.resolution_m << g.origin_x_m << g.origin_y_m;
	out << data_.labels << data_.height_m << data_.slope_deg << data_.first_frame << last_frame_ << data_.method << data_.frames;
	out << genericMapParams;
}

void CSafetyGridMap::serializeFrom(mrpt::serialization::CArchive& in, uint8_t version)
{
	if (version != 0) MRPT_THROW_UNKNOWN_SERIALIZATION_VERSION(version);
	auto& g = data_.geom;
	in >> g.width >> g.height >> g.resolution_m >> g.origin_x_m >> g.origin_y_m;
	in >> data_.labels >> data_.height_m >> data_.slope_deg >> data_.first_frame >> last_frame_ >> data_.method >> data_.frames;
	in >> genericMapParams;
	const size_t n = g.cellCount();
	if (data_.labels.size() != n || data_.height_m.size() != n || data_.slope_deg.size() != n || data_.first_frame.size() != n || last_frame_.size() != n)
		throw std::runtime_error("CSafetyGridMap: serialized layers do not match the grid size");
}

void CSafetyGridMap::getVisualizationInto(mrpt::opengl::CSetOfObjects& o) const
{
	if (!genericMapParams.enableSaveAs3DObject) return;
	const auto& g = data_.geom;
	cv::Mat img(g.height, g.width, CV_8UC3);
	for (int iy = 0; iy < g.height; ++iy)
		for (int ix = 0; ix < g.width; ++ix)
		{
			const Rgb c = labelColour(data_.labelAt(ix, iy));
			img.at<cv::Vec3b>(iy, ix) = cv::Vec3b(c.b, c.g, c.r);  // CTexturedPlane: image row 0 at y_min
		}
	auto plane = mrpt::opengl::CTexturedPlane::Create();
	plane->setPlaneCorners(g.origin_x_m, g.origin_x_m + g.width * g.resolution_m, g.origin_y_m, g.origin_y_m + g.height * g.resolution_m);
	plane->assignImage(mrpt::img::CImage(img, mrpt::img::DEEP_COPY));
	plane->setLocation(0, 0, 0.002);
	o.insert(plane);
}
}  // namespace lsm
