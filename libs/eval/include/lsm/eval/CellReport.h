#pragma once
/** @file CellReport.h
 * Results of `lsm-eval cells` over one or more sequences: per-run metrics, the two aggregates, and
 * their text (the 2008 paper's Table II layout) and JSON forms.
 *
 * Aggregates over the runs:
 * - pooled: the runs' confusion matrices summed, then metrics computed (every cell weighs the same);
 * - average: each metric averaged over the runs where it is defined (every sequence weighs the
 *   same; the paper's Table II is "averaged across four environments").
 *
 * JSON (jsonText / writeJson), keys in this order:
 * `tool`, `labels` (code -> name), `confusion_layout`, `rule`,
 * `runs`: [{`name`, `map`, `gt`, `counts`, `confusion` (5x5, rows = truth code, columns = predicted
 * code), `metrics` (CellMetrics.h), `paper_style` (PaperStyleMetrics.h)}],
 * `pooled`: {`runs`, `counts`, `confusion`, `metrics`, `paper_style`},
 * `average`: {`runs`, `metrics`, `paper_style`}.
 * Percentages are numbers in [0, 100]; an undefined metric (empty denominator) is `null`.
 * `counts` = {scored, truth_unsafe, truth_safe, tp, fn, tn, fp (tp and fp include UNKNOWN
 * predictions, the primary rule), unsafe_predicted_unknown, safe_predicted_unknown, labelled,
 * outside_map, skipped_not_visible, skipped_truth_unknown}.
 *
 * Plain value type; not synchronised.
 */
#include <string>
#include <vector>

#include "lsm/eval/CellEvaluation.h"
#include "lsm/eval/CellMetrics.h"
#include "lsm/eval/PaperStyleMetrics.h"

namespace lsm::eval
{
/** One evaluated sequence: a predicted map against its ground truth. */
struct CellRun
{
	std::string name;  //!< column header in the table
	std::string map_dir;  //!< folder of the predicted map
	std::string gt_dir;	 //!< folder of the ground truth
	CellEvaluation eval;
};

class CellReport
{
   public:
	void add(CellRun run) { runs_.push_back(std::move(run)); }
	const std::vector<CellRun>& runs() const { return runs_; }

	/** @name Aggregates (see the file comment)
	 * @{ */
	CellEvaluation pooled() const;
	CellMetrics averageMetrics() const;
	PaperStyleMetrics averagePaperStyle() const;
	/** @} */

	/** @name Text and JSON
	 * @{ */
	/** Table II layout: rows TP TN FP FN PR RC Coverage, one column per run (plus "pooled" and
	 * "average" with two runs or more), percent with one decimal, "-" when undefined; then the
	 * paper-style table. */
	std::string tableText() const;
	/** The 5x5 confusion matrix of every run (and the pooled one with two runs or more). */
	std::string confusionText() const;
	/** The JSON document described in the file comment, indented. */
	std::string jsonText() const;
	/** Writes jsonText() atomically to `path` (parent folder created); throws naming the file. */
	void writeJson(const std::string& path) const;
	/** @} */

	/** One decimal ("84.0"), or "-" for NaN. */
	static std::string formatPercent(double pct);
	/** Header of a run named after its map folder: the folder's last component. */
	static std::string defaultRunName(const std::string& map_dir);

   private:
	std::vector<CellRun> runs_;
};

}  // namespace lsm::eval
