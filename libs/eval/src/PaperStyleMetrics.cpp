#include "lsm/eval/PaperStyleMetrics.h"

#include "MetricAverage.h"
#include "lsm/eval/CellMetrics.h"

namespace lsm::eval
{
const std::array<PaperStyleMetrics::Field, 8>& PaperStyleMetrics::fields()
{
	using M = PaperStyleMetrics;
	static const std::array<Field, 8> f = {{
		{"tp_pct", "TP", &M::tp_pct},
		{"tn_pct", "TN", &M::tn_pct},
		{"fp_pct", "FP", &M::fp_pct},
		{"fn_pct", "FN", &M::fn_pct},
		{"unknown_unsafe_pct", "UNK(unsafe)", &M::unknown_unsafe_pct},
		{"unknown_safe_pct", "UNK(safe)", &M::unknown_safe_pct},
		{"pr_pct", "PR", &M::pr_pct},
		{"rc_pct", "RC", &M::rc_pct},
	}};
	return f;
}

PaperStyleMetrics PaperStyleMetrics::fromConfusion(const CellConfusion& c)
{
	using P = PredictionClass;
	const uint64_t unsafe = c.count(TruthClass::Unsafe);
	const uint64_t safe = c.count(TruthClass::Safe);
	const uint64_t tp = c.count(TruthClass::Unsafe, P::Hazard);
	const uint64_t fn = c.count(TruthClass::Unsafe, P::Safe);
	const uint64_t tn = c.count(TruthClass::Safe, P::Safe);
	const uint64_t fp = c.count(TruthClass::Safe, P::Hazard);

	PaperStyleMetrics m;
	m.tp_pct = percentOrNaN(tp, unsafe);
	m.fn_pct = percentOrNaN(fn, unsafe);
	m.unknown_unsafe_pct = percentOrNaN(c.count(TruthClass::Unsafe, P::Unknown), unsafe);
	m.tn_pct = percentOrNaN(tn, safe);
	m.fp_pct = percentOrNaN(fp, safe);
	m.unknown_safe_pct = percentOrNaN(c.count(TruthClass::Safe, P::Unknown), safe);
	m.pr_pct = percentOrNaN(tp, tp + fp);
	m.rc_pct = percentOrNaN(tp, tp + fn);
	return m;
}

PaperStyleMetrics PaperStyleMetrics::average(const std::vector<PaperStyleMetrics>& runs)
{
	return detail::averageDefined(runs);
}

}  // namespace lsm::eval
