#include "lsm/eval/CellMetrics.h"

#include "MetricAverage.h"

namespace lsm::eval
{
double percentOrNaN(uint64_t num, uint64_t den)
{
	return den == 0 ? CellMetrics::kUndefined : 100.0 * static_cast<double>(num) / static_cast<double>(den);
}

const std::array<CellMetrics::Field, 7>& CellMetrics::fields()
{
	static const std::array<Field, 7> f = {{
		{"tp_pct", "TP", &CellMetrics::tp_pct},
		{"tn_pct", "TN", &CellMetrics::tn_pct},
		{"fp_pct", "FP", &CellMetrics::fp_pct},
		{"fn_pct", "FN", &CellMetrics::fn_pct},
		{"pr_pct", "PR", &CellMetrics::pr_pct},
		{"rc_pct", "RC", &CellMetrics::rc_pct},
		{"coverage_pct", "Coverage", &CellMetrics::coverage_pct},
	}};
	return f;
}

CellMetrics CellMetrics::fromConfusion(const CellConfusion& c)
{
	using P = PredictionClass;
	const uint64_t unsafe = c.count(TruthClass::Unsafe);
	const uint64_t safe = c.count(TruthClass::Safe);
	// Conservative rule: UNKNOWN predictions count as marked unsafe.
	const uint64_t tp = c.count(TruthClass::Unsafe, P::Hazard) + c.count(TruthClass::Unsafe, P::Unknown);
	const uint64_t fn = c.count(TruthClass::Unsafe, P::Safe);
	const uint64_t tn = c.count(TruthClass::Safe, P::Safe);
	const uint64_t fp = c.count(TruthClass::Safe, P::Hazard) + c.count(TruthClass::Safe, P::Unknown);

	CellMetrics m;
	m.tp_pct = percentOrNaN(tp, unsafe);
	m.fn_pct = percentOrNaN(fn, unsafe);
	m.tn_pct = percentOrNaN(tn, safe);
	m.fp_pct = percentOrNaN(fp, safe);
	m.pr_pct = percentOrNaN(tp, tp + fp);
	m.rc_pct = percentOrNaN(tp, tp + fn);
	m.coverage_pct = percentOrNaN(c.labelled(), c.total());
	return m;
}

CellMetrics CellMetrics::average(const std::vector<CellMetrics>& runs) { return detail::averageDefined(runs); }

}  // namespace lsm::eval
