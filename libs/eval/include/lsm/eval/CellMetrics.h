#pragma once
/** @file CellMetrics.h
 * The 2008 paper's per-cell hazard-detection metrics (§VII-1, Table II) under the issue's
 * conservative rule — the primary numbers of `lsm-eval cells`.
 *
 * Scored cells: ground-truth cells that are visible (GT `visible` layer; without one, every GT
 * cell) and not UNKNOWN in the ground truth (CellEvaluation.h). Truth unsafe = {2, 3, 4}, truth
 * safe = {1}. A prediction "marks a cell unsafe" when it is 2, 3, 4 **or UNKNOWN (0)**: a map that
 * says nothing about a cell the cameras saw has not shown it safe. Hence, with counts
 *   TP = unsafe cells marked unsafe,  FN = unsafe cells predicted GROUND,
 *   TN = safe cells predicted GROUND, FP = safe cells marked unsafe,
 * the percentages are
 *   tp_pct = 100 TP / unsafe, fn_pct = 100 FN / unsafe   (tp_pct + fn_pct = 100),
 *   tn_pct = 100 TN / safe,   fp_pct = 100 FP / safe     (tn_pct + fp_pct = 100),
 *   pr_pct = 100 TP / (TP + FP), rc_pct = 100 TP / (TP + FN)  (= tp_pct under this rule),
 *   coverage_pct = 100 (scored cells predicted != UNKNOWN) / scored cells.
 * The paper's own reading, which leaves UNKNOWN predictions out, is PaperStyleMetrics.h.
 *
 * Every value is a percentage in [0, 100], or NaN when its denominator is zero (no unsafe cells,
 * no safe cells, nothing marked unsafe, ...). NaN is written `null` in JSON and "-" in tables.
 */
#include <array>
#include <limits>
#include <vector>

#include "lsm/eval/CellConfusion.h"

namespace lsm::eval
{
struct CellMetrics
{
	static constexpr double kUndefined = std::numeric_limits<double>::quiet_NaN();

	double tp_pct = kUndefined;	 //!< % of truly unsafe cells marked unsafe (hazard or UNKNOWN)
	double tn_pct = kUndefined;	 //!< % of truly safe cells predicted GROUND
	double fp_pct = kUndefined;	 //!< % of truly safe cells marked unsafe (hazard or UNKNOWN)
	double fn_pct = kUndefined;	 //!< % of truly unsafe cells predicted GROUND
	double pr_pct = kUndefined;	 //!< precision: % of cells marked unsafe that are unsafe
	double rc_pct = kUndefined;	 //!< recall: % of unsafe cells marked unsafe
	double coverage_pct = kUndefined;  //!< % of scored cells with a prediction other than UNKNOWN

	/** One metric for tables and JSON: JSON key, table row name, member. */
	struct Field
	{
		const char* key;
		const char* row;
		double CellMetrics::*value;
	};
	/** In the paper's Table II row order (TP, TN, FP, FN, PR, RC), then coverage. */
	static const std::array<Field, 7>& fields();

	static CellMetrics fromConfusion(const CellConfusion& c);
	/** Per-sequence average: each metric is the mean over the runs where it is defined (not NaN);
	 * NaN if it is defined in none. */
	static CellMetrics average(const std::vector<CellMetrics>& runs);
};

/** 100 * num / den, or NaN when den == 0. */
double percentOrNaN(uint64_t num, uint64_t den);

}  // namespace lsm::eval
