// CellReport: the JSON form (layout in CellReport.h).
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "lsm/core/FileUtils.h"
#include "lsm/eval/CellReport.h"

namespace lsm::eval
{
namespace
{
using Json = nlohmann::ordered_json;

Json numberOrNull(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

template <typename M>
Json metricsJson(const M& m)
{
	Json j = Json::object();
	for (const auto& f : M::fields()) j[f.key] = numberOrNull(m.*(f.value));
	return j;
}

Json confusionJson(const CellConfusion& c)
{
	Json rows = Json::array();
	for (const auto& row : c.matrix()) rows.push_back(Json(row));
	return rows;
}

Json countsJson(const CellEvaluation& e)
{
	using P = PredictionClass;
	using T = TruthClass;
	const CellConfusion& c = e.confusion;
	Json j;
	j["scored"] = c.total();
	j["truth_unsafe"] = c.count(T::Unsafe);
	j["truth_safe"] = c.count(T::Safe);
	j["tp"] = c.count(T::Unsafe, P::Hazard) + c.count(T::Unsafe, P::Unknown);
	j["fn"] = c.count(T::Unsafe, P::Safe);
	j["tn"] = c.count(T::Safe, P::Safe);
	j["fp"] = c.count(T::Safe, P::Hazard) + c.count(T::Safe, P::Unknown);
	j["unsafe_predicted_unknown"] = c.count(T::Unsafe, P::Unknown);
	j["safe_predicted_unknown"] = c.count(T::Safe, P::Unknown);
	j["labelled"] = c.labelled();
	j["outside_map"] = e.outside_map;
	j["skipped_not_visible"] = e.skipped_not_visible;
	j["skipped_truth_unknown"] = e.skipped_truth_unknown;
	return j;
}

Json evaluationJson(const CellEvaluation& e)
{
	Json j;
	j["counts"] = countsJson(e);
	j["confusion"] = confusionJson(e.confusion);
	j["metrics"] = metricsJson(CellMetrics::fromConfusion(e.confusion));
	j["paper_style"] = metricsJson(PaperStyleMetrics::fromConfusion(e.confusion));
	return j;
}

Json headerJson()
{
	Json j;
	j["tool"] = "lsm-eval cells";
	Json labels = Json::object();
	for (int l = 0; l < kNumLabels; ++l) labels[std::to_string(l)] = labelName(static_cast<Label>(l));
	j["labels"] = labels;
	j["confusion_layout"] = "rows = ground-truth label code, columns = predicted label code, values = cells";
	j["rule"] =
		"metrics: UNKNOWN predictions on scored cells count as marked unsafe; paper_style: UNKNOWN predictions "
		"left out of tp/tn/fp/fn (unknown_*_pct) and of pr/rc";
	return j;
}
}  // namespace

std::string CellReport::jsonText() const
{
	Json j = headerJson();
	Json runs = Json::array();
	for (const CellRun& r : runs_)
	{
		Json jr;
		jr["name"] = r.name;
		jr["map"] = r.map_dir;
		jr["gt"] = r.gt_dir;
		jr.update(evaluationJson(r.eval));
		runs.push_back(jr);
	}
	j["runs"] = runs;
	Json pooledJ;
	pooledJ["runs"] = runs_.size();
	pooledJ.update(evaluationJson(pooled()));
	j["pooled"] = pooledJ;
	Json avg;
	avg["runs"] = runs_.size();
	avg["metrics"] = metricsJson(averageMetrics());
	avg["paper_style"] = metricsJson(averagePaperStyle());
	j["average"] = avg;
	return j.dump(2) + "\n";
}

void CellReport::writeJson(const std::string& path) const
{
	const std::filesystem::path parent = std::filesystem::path(path).parent_path();
	if (!parent.empty()) ensureWritableDirectory(parent.string());
	writeTextFileAtomically(path, jsonText());
}

}  // namespace lsm::eval
