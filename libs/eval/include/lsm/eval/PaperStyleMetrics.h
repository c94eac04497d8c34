#pragma once
/** @file PaperStyleMetrics.h
 * Table II metrics the way the 2008 paper evidently computed them: UNKNOWN predictions are left out
 * of every numerator and reported on their own.
 *
 * Evidence: the paper's Table II has TP + FN < 100 (CS: 84 + 7) and TN + FP < 100 (73 + 18), and
 * its RC equals TP / (TP + FN) of those percentages (84 / 91 = 92.3 %, printed 93) — i.e. the
 * missing share is cells the maps left unknown, and recall was taken over labelled predictions.
 *
 * With scored cells as in CellMetrics.h, per truth class the shares of predictions
 *   unsafe cells: tp_pct (predicted 2,3,4) + fn_pct (predicted GROUND) + unknown_unsafe_pct = 100,
 *   safe cells:   tn_pct (predicted GROUND) + fp_pct (predicted 2,3,4) + unknown_safe_pct   = 100,
 * and over labelled predictions only: pr_pct = 100 TP / (TP + FP), rc_pct = 100 TP / (TP + FN).
 * NaN when a denominator is zero. The primary metrics of lsm are CellMetrics (UNKNOWN counts as
 * marked unsafe); these are reported beside them under the JSON key "paper_style".
 */
#include <array>
#include <limits>
#include <vector>

#include "lsm/eval/CellConfusion.h"

namespace lsm::eval
{
struct PaperStyleMetrics
{
	static constexpr double kUndefined = std::numeric_limits<double>::quiet_NaN();

	double tp_pct = kUndefined;	 //!< % of unsafe cells predicted ABOVE/BELOW_GROUND or DROP_OFF_EDGE
	double tn_pct = kUndefined;	 //!< % of safe cells predicted GROUND
	double fp_pct = kUndefined;	 //!< % of safe cells predicted 2, 3 or 4
	double fn_pct = kUndefined;	 //!< % of unsafe cells predicted GROUND
	double unknown_unsafe_pct = kUndefined;	 //!< % of unsafe cells predicted UNKNOWN
	double unknown_safe_pct = kUndefined;  //!< % of safe cells predicted UNKNOWN
	double pr_pct = kUndefined;	 //!< % of hazard predictions that are unsafe
	double rc_pct = kUndefined;	 //!< % of labelled predictions on unsafe cells that are hazards

	/** One metric for tables and JSON: JSON key, table row name, member. */
	struct Field
	{
		const char* key;
		const char* row;
		double PaperStyleMetrics::*value;
	};
	/** Table II order (TP, TN, FP, FN), the two UNKNOWN shares, then PR, RC. */
	static const std::array<Field, 8>& fields();

	static PaperStyleMetrics fromConfusion(const CellConfusion& c);
	/** Mean of each metric over the runs where it is defined (NaN if none). */
	static PaperStyleMetrics average(const std::vector<PaperStyleMetrics>& runs);
};

}  // namespace lsm::eval
