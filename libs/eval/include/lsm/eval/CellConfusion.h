#pragma once
/** @file CellConfusion.h
 * Per-cell confusion matrix of a safety map against ground truth (libs/eval, `lsm-eval cells`).
 *
 * Layout: 5 x 5 cell counts, row = ground-truth label code, column = predicted label code
 * (Labels.h: 0 UNKNOWN, 1 GROUND, 2 ABOVE_GROUND, 3 BELOW_GROUND, 4 DROP_OFF_EDGE). Ground-truth
 * UNKNOWN cells are never scored, so row 0 is always zero; add() refuses them.
 *
 * Classes used by the metrics (CellMetrics.h, PaperStyleMetrics.h):
 * - truth: Safe = {GROUND}, Unsafe = {ABOVE_GROUND, BELOW_GROUND, DROP_OFF_EDGE};
 * - prediction: Safe = {GROUND}, Hazard = {2, 3, 4}, Unknown = {UNKNOWN}.
 *
 * Plain value type; not synchronised (copy it per thread).
 */
#include <array>
#include <cstdint>

#include "lsm/core/Labels.h"

namespace lsm::eval
{
enum class TruthClass
{
	Safe,  //!< truth GROUND
	Unsafe	//!< truth ABOVE_GROUND, BELOW_GROUND or DROP_OFF_EDGE
};

enum class PredictionClass
{
	Safe,  //!< predicted GROUND
	Hazard,	 //!< predicted ABOVE_GROUND, BELOW_GROUND or DROP_OFF_EDGE
	Unknown	 //!< predicted UNKNOWN (or outside the predicted grid)
};

class CellConfusion
{
   public:
	using Matrix = std::array<std::array<uint64_t, kNumLabels>, kNumLabels>;

	/** Counts `n` cells of truth `truth` predicted as `predicted`. Throws std::invalid_argument for
	 * truth UNKNOWN (not scored). */
	void add(Label truth, Label predicted, uint64_t n = 1);
	uint64_t at(Label truth, Label predicted) const { return m_[code(truth)][code(predicted)]; }
	const Matrix& matrix() const { return m_; }
	/** Element-wise sum (pooling of several sequences). */
	CellConfusion& operator+=(const CellConfusion& o);

	/** @name Derived counts
	 * @{ */
	/** Every scored cell (sum of all entries). */
	uint64_t total() const;
	/** Scored cells of one truth class. */
	uint64_t count(TruthClass t) const;
	/** Scored cells of one truth class with one prediction class. */
	uint64_t count(TruthClass t, PredictionClass p) const;
	/** Scored cells with a prediction other than UNKNOWN. */
	uint64_t labelled() const;
	/** @} */

   private:
	Matrix m_{};
};

/** Prediction class of a label code. */
PredictionClass predictionClassOf(Label predicted);

}  // namespace lsm::eval
