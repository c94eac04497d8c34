#include "lsm/eval/CellEvaluation.h"

#include <stdexcept>
#include <string>

namespace lsm::eval
{
namespace
{
void requireConsistent(const SafetyMapData& m, const char* which)
{
	const size_t n = m.geom.cellCount();
	if (m.labels.size() != n)
		throw std::invalid_argument(std::string(which) + ": label layer has " + std::to_string(m.labels.size()) +
									" cells but the grid is " + std::to_string(m.geom.width) + "x" +
									std::to_string(m.geom.height));
	if (!m.visible.empty() && m.visible.size() != n)
		throw std::invalid_argument(std::string(which) + ": visible layer has " + std::to_string(m.visible.size()) +
									" cells but the grid has " + std::to_string(n));
	if (!(m.geom.resolution_m > 0)) throw std::invalid_argument(std::string(which) + ": resolution must be > 0");
	for (size_t i = 0; i < n; ++i)
		if (m.labels[i] >= kNumLabels)
			throw std::invalid_argument(std::string(which) + ": cell (" + std::to_string(i % m.geom.width) + "," +
										std::to_string(i / m.geom.width) + ") has label code " +
										std::to_string(m.labels[i]) + ", not 0..4");
}
}  // namespace

CellEvaluation& CellEvaluation::operator+=(const CellEvaluation& o)
{
	confusion += o.confusion;
	skipped_not_visible += o.skipped_not_visible;
	skipped_truth_unknown += o.skipped_truth_unknown;
	outside_map += o.outside_map;
	return *this;
}

CellEvaluation evaluateCells(const SafetyMapData& predicted, const SafetyMapData& truth)
{
	requireConsistent(predicted, "predicted map");
	requireConsistent(truth, "ground-truth map");
	const GridGeometry& g = truth.geom;
	const bool hasVisible = !truth.visible.empty();
	CellEvaluation e;
	for (int iy = 0; iy < g.height; ++iy)
		for (int ix = 0; ix < g.width; ++ix)
		{
			const size_t i = g.linear(ix, iy);
			if (hasVisible && !truth.visible[i])
			{
				++e.skipped_not_visible;
				continue;
			}
			const Label t = static_cast<Label>(truth.labels[i]);
			if (t == Label::Unknown)
			{
				++e.skipped_truth_unknown;
				continue;
			}
			const auto cell = predicted.geom.cellOf(g.centreX(ix), g.centreY(iy));
			if (!cell) ++e.outside_map;
			e.confusion.add(t, cell ? predicted.labelAt(cell->ix, cell->iy) : Label::Unknown);
		}
	return e;
}

}  // namespace lsm::eval
