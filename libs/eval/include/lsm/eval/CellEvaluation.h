#pragma once
/** @file CellEvaluation.h
 * Cell-by-cell comparison of a predicted safety map with a ground-truth map (`lsm-eval cells`).
 *
 * Alignment is through the maps' geometry (safety_map.yaml `origin`, `resolution`), so the two
 * grids may differ in origin, extent and resolution:
 * - every ground-truth cell is visited; it is *scored* when it is visible (GT `visible` layer; a
 *   GT without that layer scores every cell) and its ground-truth label is not UNKNOWN;
 * - the prediction for a scored cell is the label of the predicted-map cell that contains the GT
 *   cell's centre (`SafetyMapData::labelAtPoint`), UNKNOWN when that centre is outside the
 *   predicted grid. With equal resolutions and origins offset by whole cells this is an exact
 *   cell-to-cell match; with different resolutions it is a nearest-cell lookup: one sample of the
 *   predicted map per GT cell (a coarser map is repeated, a finer one is subsampled at GT centres).
 *   A GT centre that lies exactly on a predicted-cell border (e.g. a map finer by an even factor)
 *   goes to the cell north/east of it, up to floating-point rounding (GridGeometry::cellOf).
 *
 * Results are in GT cells, so the GT resolution sets the weight of every square metre.
 */
#include <cstdint>

#include "lsm/core/SafetyMapFiles.h"
#include "lsm/eval/CellConfusion.h"

namespace lsm::eval
{
/** What evaluateCells() counted. Summing (+=) pools several sequences. */
struct CellEvaluation
{
	CellConfusion confusion;  //!< scored cells, rows = truth, columns = prediction
	uint64_t skipped_not_visible = 0;  //!< GT cells outside the GT visible mask
	uint64_t skipped_truth_unknown = 0;	 //!< visible GT cells labelled UNKNOWN in the ground truth
	uint64_t outside_map = 0;  //!< scored cells whose centre is outside the predicted grid (predicted UNKNOWN)

	CellEvaluation& operator+=(const CellEvaluation& o);
};

/** Scores `predicted` against `truth` as described in the file comment. Throws
 * std::invalid_argument if a layer's size does not match its grid or a label code is not 0..4
 * (the message says which map and cell). */
CellEvaluation evaluateCells(const SafetyMapData& predicted, const SafetyMapData& truth);

}  // namespace lsm::eval
