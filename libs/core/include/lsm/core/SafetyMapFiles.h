#pragma once
/** @file SafetyMapFiles.h
 * The on-disk grid form of DESIGN §2, shared by lsm-sim (ground truth), lsm-build and lsm-eval:
 *
 * | file | encoding |
 * |---|---|
 * | `labels.png` | 8-bit, value = label code (Labels.h), north up |
 * | `safety_map.yaml` | image, resolution, origin [x, y, yaw], labels legend, method, frames |
 * | `slope_deg.png` | 16-bit, slope in 0.01 deg; 65535 = no data |
 * | `height_cm.png` | 16-bit, value = height_cm + 32768; 0 = no data |
 * | `visible.png` | 8-bit, 255 = seen by a camera (ground truth only) |
 * | `first_visible_frame.png` | 16-bit, frame index + 1 of first sight; 0 = never (ground truth) |
 *
 * Every file is written to a temporary name and renamed, so a failed run never leaves a half file.
 */
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "lsm/core/GridGeometry.h"
#include "lsm/core/Labels.h"

namespace lsm
{
/** A label grid and its optional layers. Vectors are row-major with iy = 0 the southern row;
 * empty optional layers are not written. */
struct SafetyMapData
{
	GridGeometry geom;
	std::vector<uint8_t> labels;  //!< label codes, geom.cellCount() entries
	std::vector<float> slope_deg;  //!< NaN = no data (optional layer)
	std::vector<float> height_m;  //!< NaN = no data (optional layer)
	std::vector<uint8_t> visible;  //!< 0/1 (optional layer)
	std::vector<int32_t> first_frame;  //!< -1 = never (optional layer)
	std::string method = "unknown";	 //!< what produced the map ("ground_truth", "cs", ...)
	int frames = 0;	 //!< stereo frames that went into it

	Label labelAt(int ix, int iy) const { return static_cast<Label>(labels[geom.linear(ix, iy)]); }
	/** Label at a world point; Unknown outside the grid. */
	Label labelAtPoint(double x, double y) const;
};

/** Writes the files of the table above into `dir` (created if missing). Throws std::runtime_error
 * naming the file on failure. */
void writeSafetyMap(const std::string& dir, const SafetyMapData& m);

/** Reads `dir/safety_map.yaml` and the layers present. Throws naming the file and key on a
 * missing file, a bad key, a size mismatch or a pixel value that is not a label code. */
SafetyMapData readSafetyMap(const std::string& dir);

/** Display colour of cell `i` (linear index) in safety_map.png: labelColour(), GROUND tinted
 * towards amber by its slope (from 3 deg, full at 15 deg) when the map has a slope layer. */
Rgb cellDisplayColour(const SafetyMapData& m, size_t i);

/** Colour rendering for people (safety_map.png): Fig. 5 colours, GROUND tinted by slope, and the
 * robot path (map-frame x, y points) drawn in red when given. */
void writeSafetyMapPng(const std::string& path, const SafetyMapData& m, const std::vector<std::pair<double, double>>& path_xy = {});

}  // namespace lsm
