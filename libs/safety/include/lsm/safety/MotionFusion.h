#pragma once
/** @file MotionFusion.h
 * Stereo + motion safety maps (2008 paper §VI-2): "cells in the stereo safety map marked on ground
 * are reannotated as drop-off edges if the corresponding cells in the motion grid are marked as
 * drop-off edges", and the motion grid's drop-offs as instances for the per-drop-off evaluation
 * (§VII, algorithm (A)).
 *
 * The two grids may differ in origin, extent and resolution: a safety cell is relabelled when its
 * square overlaps a motion drop-off cell's square by more than 1e-6 m in both axes; cells outside
 * the motion grid are left as they are. Only GROUND cells change (UNKNOWN, ABOVE_GROUND,
 * BELOW_GROUND and DROP_OFF_EDGE stay).
 */
#include <Eigen/Core>
#include <string>
#include <vector>

#include "lsm/core/SafetyMapFiles.h"
#include "lsm/maps/CMotionDropOffGrid.h"
#include "lsm/maps/CSafetyGridMap.h"

namespace lsm::safety
{
/** Relabels GROUND cells of `safety` as DROP_OFF_EDGE under the motion grid's drop-off cells.
 * Returns the number of cells changed. */
size_t fuseMotionDropOffs(SafetyMapData& safety, const CMotionDropOffGrid& motion);
/** The same on the run's safety map; changed cells get last-update frame `frame` (heights and
 * slopes are kept). */
size_t fuseMotionDropOffs(CSafetyGridMap& safety, const CMotionDropOffGrid& motion, int frame);

/** One potential drop-off of the motion grid: an 8-connected set of drop-off cells. Fields mirror
 * the ground truth's dropoffs.json (lsm::sim::DropOffInstance: id, length_m, cells, polyline) so
 * the two can be scored with the same code, plus the centre, bounding box and the cell centres. */
struct MotionDropOffInstance
{
	int id = 0;	 //!< 1-based, in scan order (row iy = 0 first)
	int cells = 0;
	Eigen::Vector2d centre{0, 0};  //!< mean of the cell centres, map frame [m]
	Eigen::Vector2d min{0, 0}, max{0, 0};  //!< bounding box of the cells' squares [m]
	double length_m = 0;  //!< extent along the principal axis (+ one cell) [m]
	std::vector<Eigen::Vector2d> polyline;	//!< bin means every 0.25 m along the principal axis [m]
	std::vector<Eigen::Vector2d> cell_centres;	//!< every cell [m]
	int max_count = 0;	//!< largest cell count in the instance

	/** Smallest distance from `p` to any cell centre [m]. */
	double distanceTo(const Eigen::Vector2d& p) const;
};

/** The drop-off cells of `motion` grouped into 8-connected instances, at least `min_cells` cells
 * each (smaller groups are dropped). */
std::vector<MotionDropOffInstance> motionDropOffInstances(const CMotionDropOffGrid& motion, int min_cells = 1);

/** Writes the instances as JSON ({"dropoffs": [{id, cells, length_m, centre, min, max, max_count,
 * polyline}]}, the layout of the ground truth's dropoffs.json plus fields), atomically. */
void writeMotionDropOffs(const std::string& path, const std::vector<MotionDropOffInstance>& instances);

}  // namespace lsm::safety
