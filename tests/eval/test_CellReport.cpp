// CellReport: aggregates, Table II text, JSON (nulls for undefined metrics).
#include <gtest/gtest.h>

#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>

#include "EvalTestMaps.h"
#include "lsm/core/FileUtils.h"
#include "lsm/eval/CellReport.h"

namespace lsm::eval
{
namespace
{
using test::handPrediction;
using test::handTruth;
using test::makeMap;
constexpr double kTol = 1e-9;

/** Run "hand" (the hand-made maps) and run "flat": truth all GROUND (4 cells), predicted GROUND,
 * so TP, FN, PR, RC are undefined there. */
CellReport twoRuns()
{
	CellReport r;
	r.add({"hand", "maps/hand", "gt/hand", evaluateCells(handPrediction(), handTruth())});
	r.add({"flat", "maps/flat/", "gt/flat", evaluateCells(makeMap({"11", "11"}), makeMap({"11", "11"}))});
	return r;
}
}  // namespace

TEST(CellReport, FormatPercent)
{
	EXPECT_EQ(CellReport::formatPercent(84.04), "84.0");
	EXPECT_EQ(CellReport::formatPercent(300.0 / 7.0), "42.9");
	EXPECT_EQ(CellReport::formatPercent(100.0), "100.0");
	EXPECT_EQ(CellReport::formatPercent(CellMetrics::kUndefined), "-");
}

TEST(CellReport, DefaultRunNameIsTheMapFolderName)
{
	EXPECT_EQ(CellReport::defaultRunName("out/curb_cs"), "curb_cs");
	EXPECT_EQ(CellReport::defaultRunName("out/curb_cs//"), "curb_cs");
	EXPECT_EQ(CellReport::defaultRunName("."), ".");
	EXPECT_EQ(CellReport::defaultRunName("/"), "/");
}

TEST(CellReport, AggregatesOfTwoRuns)
{
	const CellReport r = twoRuns();
	// Pooled: hand (unsafe 4: tp 3, fn 1; safe 8: tn 4, fp 4) + flat (safe 4: tn 4):
	// TP 75, TN 8/12 = 66.667, PR 3/7.
	const CellEvaluation pooled = r.pooled();
	EXPECT_EQ(pooled.confusion.total(), 16u);
	EXPECT_EQ(pooled.skipped_not_visible, 2u);
	const CellMetrics p = CellMetrics::fromConfusion(pooled.confusion);
	EXPECT_NEAR(p.tp_pct, 75.0, kTol);
	EXPECT_NEAR(p.tn_pct, 200.0 / 3.0, kTol);
	EXPECT_NEAR(p.pr_pct, 300.0 / 7.0, kTol);
	// Average: TN (50 + 100) / 2 = 75; TP only defined in "hand" -> 75; coverage (75 + 100) / 2.
	const CellMetrics a = r.averageMetrics();
	EXPECT_NEAR(a.tn_pct, 75.0, kTol);
	EXPECT_NEAR(a.tp_pct, 75.0, kTol);
	EXPECT_NEAR(a.pr_pct, 300.0 / 7.0, kTol);
	EXPECT_NEAR(a.coverage_pct, 87.5, kTol);
}

TEST(CellReport, TableTextHasTableIIRowsAndColumns)
{
	const std::string t = twoRuns().tableText();
	for (const char* s : {"hand", "flat", "pooled", "average", "TP", "TN", "FP", "FN", "PR", "RC", "Coverage", "UNK(unsafe)"})
		EXPECT_NE(t.find(s), std::string::npos) << s << "\n" << t;
	// Row TP: hand 75.0, flat undefined, pooled 75.0, average 75.0.
	const size_t row = t.find("\nTP");
	ASSERT_NE(row, std::string::npos);
	const std::string tpRow = t.substr(row + 1, t.find('\n', row + 1) - row - 1);
	EXPECT_EQ(tpRow.find("TP"), 0u);
	std::istringstream is(tpRow.substr(2));
	std::vector<std::string> cells{std::istream_iterator<std::string>(is), {}};
	EXPECT_EQ(cells, (std::vector<std::string>{"75.0", "-", "75.0", "75.0"})) << tpRow;
}

TEST(CellReport, ConfusionTextNamesTheLabels)
{
	const std::string t = twoRuns().confusionText();
	for (const char* s : {"'hand'", "'flat'", "pooled", "UNKNOWN", "GROUND", "ABOVE_GROUND", "BELOW_GROUND", "DROP_OFF_EDGE"})
		EXPECT_NE(t.find(s), std::string::npos) << s << "\n" << t;
}

TEST(CellReport, JsonLayoutAndNulls)
{
	const nlohmann::json j = nlohmann::json::parse(twoRuns().jsonText());
	ASSERT_EQ(j.at("runs").size(), 2u);
	const auto& hand = j["runs"][0];
	EXPECT_EQ(hand.at("name"), "hand");
	EXPECT_EQ(hand.at("map"), "maps/hand");
	EXPECT_EQ(hand.at("gt"), "gt/hand");
	EXPECT_EQ(hand.at("counts").at("scored"), 12);
	EXPECT_EQ(hand["counts"].at("tp"), 3);
	EXPECT_EQ(hand["counts"].at("fp"), 4);
	EXPECT_EQ(hand["counts"].at("safe_predicted_unknown"), 2);
	EXPECT_EQ(hand.at("confusion").size(), 5u);
	EXPECT_EQ(hand["confusion"][1][0], 2);	// GROUND predicted UNKNOWN
	EXPECT_EQ(hand["confusion"][3][0], 1);	// BELOW_GROUND predicted UNKNOWN
	EXPECT_NEAR(hand.at("metrics").at("pr_pct").get<double>(), 300.0 / 7.0, kTol);
	EXPECT_NEAR(hand.at("paper_style").at("rc_pct").get<double>(), 200.0 / 3.0, kTol);

	const auto& flat = j["runs"][1];
	EXPECT_TRUE(flat["metrics"].at("tp_pct").is_null());
	EXPECT_TRUE(flat["metrics"].at("pr_pct").is_null());
	EXPECT_NEAR(flat["metrics"].at("tn_pct").get<double>(), 100.0, kTol);
	EXPECT_TRUE(flat["paper_style"].at("rc_pct").is_null());

	EXPECT_EQ(j.at("pooled").at("counts").at("scored"), 16);
	EXPECT_NEAR(j["pooled"].at("metrics").at("tn_pct").get<double>(), 200.0 / 3.0, kTol);
	EXPECT_EQ(j.at("average").at("runs"), 2);
	EXPECT_NEAR(j["average"].at("metrics").at("tn_pct").get<double>(), 75.0, kTol);
	EXPECT_EQ(j.at("labels").at("4"), "DROP_OFF_EDGE");
}

TEST(CellReport, EmptyReportIsValidJson)
{
	const nlohmann::json j = nlohmann::json::parse(CellReport().jsonText());
	EXPECT_TRUE(j.at("runs").empty());
	EXPECT_TRUE(j["average"]["metrics"].at("tp_pct").is_null());
	EXPECT_NO_THROW(CellReport().tableText());
}

class CellReportFiles : public test::TempDirTest
{
};

TEST_F(CellReportFiles, WriteJsonCreatesTheFolder)
{
	const std::string p = path("sub/dir/metrics.json");
	twoRuns().writeJson(p);
	const nlohmann::json j = nlohmann::json::parse(readTextFile(p));
	EXPECT_EQ(j.at("runs").size(), 2u);
}

}  // namespace lsm::eval
