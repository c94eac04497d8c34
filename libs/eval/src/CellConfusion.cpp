#include "lsm/eval/CellConfusion.h"

#include <stdexcept>

namespace lsm::eval
{
namespace
{
bool truthIn(TruthClass t, Label truth)
{
	return t == TruthClass::Safe ? truth == Label::Ground : isUnsafe(truth);
}
}  // namespace

PredictionClass predictionClassOf(Label predicted)
{
	if (predicted == Label::Ground) return PredictionClass::Safe;
	if (isUnsafe(predicted)) return PredictionClass::Hazard;
	return PredictionClass::Unknown;
}

void CellConfusion::add(Label truth, Label predicted, uint64_t n)
{
	if (truth == Label::Unknown) throw std::invalid_argument("CellConfusion::add: ground-truth UNKNOWN cells are not scored");
	if (code(truth) >= kNumLabels || code(predicted) >= kNumLabels)
		throw std::invalid_argument("CellConfusion::add: label code out of range 0..4");
	m_[code(truth)][code(predicted)] += n;
}

CellConfusion& CellConfusion::operator+=(const CellConfusion& o)
{
	for (int t = 0; t < kNumLabels; ++t)
		for (int p = 0; p < kNumLabels; ++p) m_[t][p] += o.m_[t][p];
	return *this;
}

uint64_t CellConfusion::total() const
{
	uint64_t n = 0;
	for (const auto& row : m_)
		for (const uint64_t v : row) n += v;
	return n;
}

uint64_t CellConfusion::count(TruthClass t) const
{
	uint64_t n = 0;
	for (int tr = 0; tr < kNumLabels; ++tr)
		if (truthIn(t, static_cast<Label>(tr)))
			for (const uint64_t v : m_[tr]) n += v;
	return n;
}

uint64_t CellConfusion::count(TruthClass t, PredictionClass p) const
{
	uint64_t n = 0;
	for (int tr = 0; tr < kNumLabels; ++tr)
	{
		if (!truthIn(t, static_cast<Label>(tr))) continue;
		for (int pr = 0; pr < kNumLabels; ++pr)
			if (predictionClassOf(static_cast<Label>(pr)) == p) n += m_[tr][pr];
	}
	return n;
}

uint64_t CellConfusion::labelled() const
{
	uint64_t n = 0;
	for (const auto& row : m_)
		for (int pr = 0; pr < kNumLabels; ++pr)
			if (static_cast<Label>(pr) != Label::Unknown) n += row[pr];
	return n;
}

}  // namespace lsm::eval
