// CellReport: the text forms (Table II layout and confusion matrices).
#include <algorithm>
#include <iomanip>
#include <sstream>

#include "lsm/eval/CellReport.h"

namespace lsm::eval
{
namespace
{
struct Column
{
	std::string header;
	CellMetrics metrics;
	PaperStyleMetrics paper;
};

std::vector<Column> columnsOf(const CellReport& r)
{
	std::vector<Column> cols;
	for (const CellRun& run : r.runs())
		cols.push_back({run.name, CellMetrics::fromConfusion(run.eval.confusion),
						PaperStyleMetrics::fromConfusion(run.eval.confusion)});
	if (r.runs().size() > 1)
	{
		const CellConfusion pooled = r.pooled().confusion;
		cols.push_back({"pooled", CellMetrics::fromConfusion(pooled), PaperStyleMetrics::fromConfusion(pooled)});
		cols.push_back({"average", r.averageMetrics(), r.averagePaperStyle()});
	}
	return cols;
}

/** Rows of one metric struct: row name then one right-aligned value per column. */
template <typename M, typename Get>
void writeRows(std::ostream& os, const std::vector<Column>& cols, const std::vector<size_t>& widths, size_t rowWidth, Get get)
{
	for (const auto& f : M::fields())
	{
		os << std::left << std::setw(static_cast<int>(rowWidth)) << f.row << std::right;
		for (size_t c = 0; c < cols.size(); ++c)
			os << std::setw(static_cast<int>(widths[c])) << CellReport::formatPercent(get(cols[c]).*(f.value));
		os << "\n";
	}
}

void writeHeader(std::ostream& os, const std::vector<Column>& cols, const std::vector<size_t>& widths, size_t rowWidth)
{
	os << std::left << std::setw(static_cast<int>(rowWidth)) << "" << std::right;
	for (size_t c = 0; c < cols.size(); ++c) os << std::setw(static_cast<int>(widths[c])) << cols[c].header;
	os << "\n";
}

void writeConfusion(std::ostream& os, const std::string& title, const CellConfusion& c)
{
	const std::string corner = "truth \\ predicted";
	size_t w = 8;
	for (int l = 0; l < kNumLabels; ++l) w = std::max(w, std::string(labelName(static_cast<Label>(l))).size());
	w += 2;
	os << title << " (cells; rows = ground truth, columns = prediction):\n";
	os << std::left << std::setw(static_cast<int>(corner.size() + 2)) << corner << std::right;
	for (int p = 0; p < kNumLabels; ++p) os << std::setw(static_cast<int>(w)) << labelName(static_cast<Label>(p));
	os << "\n";
	for (int t = 0; t < kNumLabels; ++t)
	{
		os << std::left << std::setw(static_cast<int>(corner.size() + 2)) << labelName(static_cast<Label>(t)) << std::right;
		for (int p = 0; p < kNumLabels; ++p)
			os << std::setw(static_cast<int>(w)) << c.at(static_cast<Label>(t), static_cast<Label>(p));
		os << "\n";
	}
}
}  // namespace

std::string CellReport::tableText() const
{
	const std::vector<Column> cols = columnsOf(*this);
	std::vector<size_t> widths;
	for (const Column& c : cols) widths.push_back(std::max<size_t>(8, c.header.size() + 2));
	const size_t rowWidth = 13;
	std::ostringstream os;
	os << "Hazard detection accuracy per cell (2008 paper, Table II), % of scored cells.\n"
	   << "Primary rule: an UNKNOWN prediction on a scored cell counts as marked unsafe.\n";
	writeHeader(os, cols, widths, rowWidth);
	writeRows<CellMetrics>(os, cols, widths, rowWidth, [](const Column& c) -> const CellMetrics& { return c.metrics; });
	os << "\nPaper style: UNKNOWN predictions left out of TP/TN/FP/FN (shown as UNK), PR/RC over labelled cells.\n";
	writeHeader(os, cols, widths, rowWidth);
	writeRows<PaperStyleMetrics>(os, cols, widths, rowWidth,
								 [](const Column& c) -> const PaperStyleMetrics& { return c.paper; });
	return os.str();
}

std::string CellReport::confusionText() const
{
	std::ostringstream os;
	for (const CellRun& r : runs_)
	{
		writeConfusion(os, "Confusion matrix '" + r.name + "'", r.eval.confusion);
		os << "\n";
	}
	if (runs_.size() > 1) writeConfusion(os, "Confusion matrix, pooled", pooled().confusion);
	return os.str();
}

}  // namespace lsm::eval
