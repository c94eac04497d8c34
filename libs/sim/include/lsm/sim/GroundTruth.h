#pragma once
/** @file GroundTruth.h
 * Ground-truth safety labels of a scene (README "Ground-truth labels"): the 2009 paper's
 * reachability with the 2008 paper's thresholds, computed exactly from the scene's solids on
 * a 5 cm grid, plus camera visibility accumulated frame by frame and the list of drop-offs.
 */
#include <mrpt/poses/CPose2D.h>

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "lsm/core/SafetyMapFiles.h"
#include "lsm/sim/SceneIndex.h"
#include "lsm/sim/SimParameters.h"

namespace lsm::sim
{
/** One drop-off instance: a connected run of DROP_OFF_EDGE cells. */
struct DropOffInstance
{
	int id = 0;
	double height_m = 0;  //!< median drop below the lip [m]
	double length_m = 0;
	int cells = 0;
	std::vector<Eigen::Vector2d> polyline;	//!< along the lip, map frame [m]
};

/** Solid matter of one grid column: merged z-intervals, each with the slope of its top. */
struct ColumnInterval
{
	double z_lo, z_hi;
	double top_slope_deg;
};

class GroundTruthBuilder
{
   public:
	GroundTruthBuilder(const SceneIndex& index, const GroundTruthParams& params, const std::array<double, 4>& extent);

	/** Labels, slope and height of every cell; `start` is the robot's first true pose. Throws if
	 * the robot does not start on traversable ground. */
	void computeLabels(const mrpt::poses::CPose2D& start);
	/** Marks the cells whose surface the camera saw within visible_range_m in this frame. */
	void addView(const cv::Mat& points_map, const Eigen::Vector3d& camera_centre_map, int frame);

	const SafetyMapData& map() const { return map_; }
	/** Connected drop-off edges (8-connected), each with its lip polyline and drop height. */
	std::vector<DropOffInstance> dropOffs() const;
	/** Solid column at the cell (3x3 sub-samples, merged), exposed for tests. */
	std::vector<ColumnInterval> column(int ix, int iy) const;

   private:
	const SceneIndex& index_;
	GroundTruthParams p_;
	SafetyMapData map_;
	std::vector<float> drop_height_;  //!< per DROP_OFF_EDGE cell
};

/** Writes dropoffs.json: [{id, height_m, length_m, cells, polyline: [[x, y], ...]}]. */
void writeDropOffs(const std::string& path, const std::vector<DropOffInstance>& d);
/** Reads dropoffs.json; throws naming the file. */
std::vector<DropOffInstance> readDropOffs(const std::string& path);

}  // namespace lsm::sim
