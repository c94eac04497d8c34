#include "lsm/eval/CellReport.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace lsm::eval
{
CellEvaluation CellReport::pooled() const
{
	CellEvaluation sum;
	for (const CellRun& r : runs_) sum += r.eval;
	return sum;
}

CellMetrics CellReport::averageMetrics() const
{
	std::vector<CellMetrics> all;
	for (const CellRun& r : runs_) all.push_back(CellMetrics::fromConfusion(r.eval.confusion));
	return CellMetrics::average(all);
}

PaperStyleMetrics CellReport::averagePaperStyle() const
{
	std::vector<PaperStyleMetrics> all;
	for (const CellRun& r : runs_) all.push_back(PaperStyleMetrics::fromConfusion(r.eval.confusion));
	return PaperStyleMetrics::average(all);
}

std::string CellReport::formatPercent(double pct)
{
	if (!std::isfinite(pct)) return "-";
	char buf[32];
	std::snprintf(buf, sizeof(buf), "%.1f", pct);
	return buf;
}

std::string CellReport::defaultRunName(const std::string& map_dir)
{
	std::string d = map_dir;
	while (d.size() > 1 && d.back() == '/') d.pop_back();
	const std::string name = std::filesystem::path(d).filename().string();
	return name.empty() || name == "." || name == ".." ? map_dir : name;
}

}  // namespace lsm::eval
