// `lsm-eval disparity`: the text tables and the JSON form.
//
// JSON (Middlebury): {"form": "middlebury", "source": ..., "threshold_px": 1, "scenes": [{"scene",
// "width", "height", "ndisp", "time_ms" (null for estimate files), "nonocc" | "all" | "disc":
// {"bad_percent", "mae_px", "bias_px", "coverage_percent", "evaluated", "bad", "missing"}}], "mean": {
// "nonocc_bad_percent", "all_bad_percent", "disc_bad_percent", "time_ms"}} (means over scenes).
// JSON (KITTI): {"form": "kitti", ..., "images": [{"image", "width", "height", "all": {...},
// "noc": {...} | null}], "pooled": {"all": {...}, "noc": {...} | null}} (pooled over all pixels).
#include <cstdio>
#include <nlohmann/json.hpp>

#include "DisparityCommand.h"
#include "lsm/core/FileUtils.h"

namespace lsm::eval
{
namespace
{
using Json = nlohmann::ordered_json;

std::string fmt(const char* f, double v)
{
	char buf[64];
	std::snprintf(buf, sizeof(buf), f, v);
	return buf;
}

std::string cell(const std::string& s, int w)
{
	return s.size() >= static_cast<size_t>(w) ? s + " " : s + std::string(static_cast<size_t>(w) - s.size(), ' ');
}

Json scoreJson(const DisparityScore& s)
{
	return Json{{"bad_percent", s.badPercent()},
				{"mae_px", s.meanAbsErrorPx()},
				{"bias_px", s.meanSignedErrorPx()},
				{"coverage_percent", s.coveragePercent()},
				{"evaluated", s.evaluated},
				{"bad", s.bad},
				{"missing", s.missing}};
}
}  // namespace

void DisparityCommand::printMiddlebury(std::ostream& out, const std::vector<SceneRow>& rows)
{
	out << "\n"
		<< cell("scene", 12) << cell("size", 10) << cell("ndisp", 7) << cell("time_ms", 9) << cell("nonocc%", 9) << cell("all%", 9) << cell("disc%", 9)
		<< cell("mae_px", 8) << cell("bias_px", 9) << "coverage%   (mae, bias, coverage: nonocc)\n";
	double sum[4] = {0, 0, 0, 0};
	for (const SceneRow& r : rows)
	{
		const MiddleburyScores& s = r.run.scores;
		out << cell(r.run.scene, 12) << cell(std::to_string(r.run.width) + "x" + std::to_string(r.run.height), 10) << cell(std::to_string(r.run.ndisp), 7)
			<< cell(r.time_ms ? fmt("%.1f", *r.time_ms) : "-", 9) << cell(fmt("%.2f", s.nonocc.badPercent()), 9) << cell(fmt("%.2f", s.all.badPercent()), 9)
			<< cell(fmt("%.2f", s.disc.badPercent()), 9) << cell(fmt("%.3f", s.nonocc.meanAbsErrorPx()), 8)
			<< cell(fmt("%+.3f", s.nonocc.meanSignedErrorPx()), 9) << fmt("%.1f", s.nonocc.coveragePercent()) << "\n";
		sum[0] += s.nonocc.badPercent(), sum[1] += s.all.badPercent(), sum[2] += s.disc.badPercent(), sum[3] += r.time_ms.value_or(0);
	}
	const double n = static_cast<double>(rows.size());
	out << cell("mean", 29) << cell(rows.front().time_ms ? fmt("%.1f", sum[3] / n) : "-", 9) << cell(fmt("%.2f", sum[0] / n), 9) << cell(fmt("%.2f", sum[1] / n), 9)
		<< cell(fmt("%.2f", sum[2] / n), 9) << "\n";
}

void DisparityCommand::writeMiddleburyJson(const std::vector<SceneRow>& rows)
{
	Json j;
	j["form"] = "middlebury";
	j["source"] = sourceText();
	if (method_.isSet()) j["method"] = method_.getValue(), j["config"] = config_.getValue(), j["section"] = section_used_;
	j["threshold_px"] = threshold_.getValue();
	Json scenes = Json::array();
	double sum[4] = {0, 0, 0, 0};
	for (const SceneRow& r : rows)
	{
		const MiddleburyScores& s = r.run.scores;
		scenes.push_back(Json{{"scene", r.run.scene},
							  {"width", r.run.width},
							  {"height", r.run.height},
							  {"ndisp", r.run.ndisp},
							  {"time_ms", r.time_ms ? Json(*r.time_ms) : Json(nullptr)},
							  {"nonocc", scoreJson(s.nonocc)},
							  {"all", scoreJson(s.all)},
							  {"disc", scoreJson(s.disc)}});
		sum[0] += s.nonocc.badPercent(), sum[1] += s.all.badPercent(), sum[2] += s.disc.badPercent(), sum[3] += r.time_ms.value_or(0);
	}
	const double n = static_cast<double>(rows.size());
	j["scenes"] = scenes;
	j["mean"] = Json{{"nonocc_bad_percent", sum[0] / n},
					 {"all_bad_percent", sum[1] / n},
					 {"disc_bad_percent", sum[2] / n},
					 {"time_ms", rows.front().time_ms ? Json(sum[3] / n) : Json(nullptr)}};
	writeTextFileAtomically(json_.getValue(), j.dump(2) + "\n");
}

void DisparityCommand::printKitti(std::ostream& out, const std::vector<KittiRow>& rows)
{
	out << "\n" << cell("image", 16) << cell("size", 11) << cell("D1-all%", 9) << cell("D1-noc%", 9) << cell("mae_px", 8) << "coverage%   (mae, coverage: all)\n";
	DisparityScore all, noc;
	const auto line = [&](const std::string& name, const std::string& size, const DisparityScore& a, const DisparityScore& o) {
		out << cell(name, 16) << cell(size, 11) << cell(fmt("%.2f", a.badPercent()), 9) << cell(o.evaluated ? fmt("%.2f", o.badPercent()) : "-", 9)
			<< cell(fmt("%.3f", a.meanAbsErrorPx()), 8) << fmt("%.1f", a.coveragePercent()) << "\n";
	};
	for (const KittiRow& r : rows)
	{
		line(r.name, std::to_string(r.width) + "x" + std::to_string(r.height), r.scores.all, r.scores.noc);
		all.add(r.scores.all), noc.add(r.scores.noc);
	}
	if (rows.size() > 1) line("pooled", "", all, noc);
}

void DisparityCommand::writeKittiJson(const std::vector<KittiRow>& rows)
{
	Json j;
	j["form"] = "kitti";
	j["source"] = sourceText();
	j["d1_abs_px"] = eval_.params.d1_abs_px;
	j["d1_rel"] = eval_.params.d1_rel;
	Json images = Json::array();
	DisparityScore all, noc;
	for (const KittiRow& r : rows)
	{
		images.push_back(Json{{"image", r.name},
							  {"width", r.width},
							  {"height", r.height},
							  {"all", scoreJson(r.scores.all)},
							  {"noc", r.scores.noc.evaluated ? scoreJson(r.scores.noc) : Json(nullptr)}});
		all.add(r.scores.all), noc.add(r.scores.noc);
	}
	j["images"] = images;
	j["pooled"] = Json{{"all", scoreJson(all)}, {"noc", noc.evaluated ? scoreJson(noc) : Json(nullptr)}};
	writeTextFileAtomically(json_.getValue(), j.dump(2) + "\n");
}

}  // namespace lsm::eval
