// CMotionDropOffGrid: files (PNG + yaml), serialization and 3D visualization.
#include <mrpt/img/CImage.h>
#include <mrpt/opengl/CSetOfObjects.h>
#include <mrpt/opengl/CTexturedPlane.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt/serialization/stl_serialization.h>

#include <algorithm>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <stdexcept>

#include "lsm/core/FileUtils.h"
#include "lsm/core/ImageFiles.h"
#include "lsm/maps/CMotionDropOffGrid.h"

namespace lsm
{
namespace
{
/** BGR colour of a cell: light grey = 0, yellow -> orange below the threshold, red at or above. */
cv::Vec3b cellColour(uint16_t c, int threshold)
{
	if (c == 0) return cv::Vec3b(200, 200, 200);
	if (c >= threshold) return cv::Vec3b(0, 0, 220);
	const double f = threshold > 1 ? (c - 1.0) / (threshold - 1.0) : 0.0;
	return cv::Vec3b(0, static_cast<uint8_t>(230 - 100 * f), 255);
}

/** Colour image of the grid; `north_up` puts the largest y in row 0 (files), else row 0 = y_min
 * (CTexturedPlane). */
cv::Mat colourImage(const GridGeometry& g, const std::vector<uint16_t>& counts, int threshold, bool north_up)
{
	cv::Mat img(g.height, g.width, CV_8UC3);
	for (int iy = 0; iy < g.height; ++iy)
		for (int ix = 0; ix < g.width; ++ix) img.at<cv::Vec3b>(north_up ? g.height - 1 - iy : iy, ix) = cellColour(counts[g.linear(ix, iy)], threshold);
	return img;
}

}  // namespace

void CMotionDropOffGrid::writeFiles(const std::string& dir) const
{
	ensureWritableDirectory(dir);
	const std::filesystem::path d(dir);
	const int thr = insertionOptions.drop_off_threshold;
	writeImageAtomically((d / "motion_grid.png").string(), colourImage(geom_, counts_, thr, true));
	cv::Mat raw(geom_.height, geom_.width, CV_16UC1);
	for (int iy = 0; iy < geom_.height; ++iy)
		for (int ix = 0; ix < geom_.width; ++ix) raw.at<uint16_t>(geom_.height - 1 - iy, ix) = counts_[geom_.linear(ix, iy)];
	writeImageAtomically((d / "motion_counts.png").string(), raw);
	std::ostringstream y;
	y.precision(9);
	y << "# lsm motion drop-off grid (2008 paper §V): cell count = occluding edges that passed through it\n"
	  << "image: motion_grid.png\ncounts: motion_counts.png\nresolution: " << geom_.resolution_m << "\norigin: [" << geom_.origin_x_m << ", "
	  << geom_.origin_y_m << ", 0.0]\ndrop_off_threshold: " << thr << "\nincrement: " << insertionOptions.increment << "\nframes: " << frames_
	  << "\ndrop_off_cells: " << dropOffCellCount() << "\n";
	writeTextFileAtomically((d / "motion_grid.yaml").string(), y.str());
}

void CMotionDropOffGrid::saveMetricMapRepresentationToFile(const std::string& prefix) const { writeFiles(prefix + "_motion_grid"); }

uint8_t CMotionDropOffGrid::serializeGetVersion() const { return 0; }

void CMotionDropOffGrid::serializeTo(mrpt::serialization::CArchive& out) const
{
	out << geom_.width << geom_.height << geom_.resolution_m << geom_.origin_x_m << geom_.origin_y_m;
	out << insertionOptions.increment << insertionOptions.drop_off_threshold << insertionOptions.max_edge_length_m;
	out << counts_ << frames_;
	out << genericMapParams;
}

void CMotionDropOffGrid::serializeFrom(mrpt::serialization::CArchive& in, uint8_t version)
{
	if (version != 0) MRPT_THROW_UNKNOWN_SERIALIZATION_VERSION(version);
	in >> geom_.width >> geom_.height >> geom_.resolution_m >> geom_.origin_x_m >> geom_.origin_y_m;
	in >> insertionOptions.increment >> insertionOptions.drop_off_threshold >> insertionOptions.max_edge_length_m;
	in >> counts_ >> frames_;
	in >> genericMapParams;
	if (counts_.size() != geom_.cellCount()) throw std::runtime_error("CMotionDropOffGrid: serialized counts do not match the grid size");
}

void CMotionDropOffGrid::getVisualizationInto(mrpt::opengl::CSetOfObjects& o) const
{
	if (!genericMapParams.enableSaveAs3DObject) return;
	auto plane = mrpt::opengl::CTexturedPlane::Create();
	plane->setPlaneCorners(geom_.origin_x_m, geom_.origin_x_m + geom_.width * geom_.resolution_m, geom_.origin_y_m,
						   geom_.origin_y_m + geom_.height * geom_.resolution_m);
	plane->assignImage(mrpt::img::CImage(colourImage(geom_, counts_, insertionOptions.drop_off_threshold, false), mrpt::img::DEEP_COPY));
	plane->setLocation(0, 0, 0.003);
	o.insert(plane);
}
}  // namespace lsm
