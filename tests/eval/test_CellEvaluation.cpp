// evaluateCells(): scoring mask, alignment through the grid geometry, resolution differences.
#include <gtest/gtest.h>

#include "EvalTestMaps.h"
#include "lsm/eval/CellEvaluation.h"
#include "lsm/eval/CellMetrics.h"

namespace lsm::eval
{
namespace
{
using test::handPrediction;
using test::handTruth;
using test::makeMap;
using L = Label;
constexpr double kTol = 1e-9;

void expectSameConfusion(const CellConfusion& a, const CellConfusion& b)
{
	for (int t = 0; t < kNumLabels; ++t)
		for (int p = 0; p < kNumLabels; ++p)
			EXPECT_EQ(a.at(static_cast<L>(t), static_cast<L>(p)), b.at(static_cast<L>(t), static_cast<L>(p)))
				<< "truth " << t << " predicted " << p;
}
}  // namespace

TEST(CellEvaluation, HandMapsConfusionAndSkips)
{
	const CellEvaluation e = evaluateCells(handPrediction(), handTruth());
	EXPECT_EQ(e.skipped_not_visible, 2u);  // (0,0) and (3,0)
	EXPECT_EQ(e.skipped_truth_unknown, 2u);	 // (3,1) and (2,0)
	EXPECT_EQ(e.outside_map, 0u);
	const CellConfusion& c = e.confusion;
	EXPECT_EQ(c.total(), 12u);
	EXPECT_EQ(c.at(L::AboveGround, L::AboveGround), 1u);  // (0,3)
	EXPECT_EQ(c.at(L::AboveGround, L::Ground), 1u);	 // (1,3)
	EXPECT_EQ(c.at(L::BelowGround, L::Unknown), 1u);  // (0,2)
	EXPECT_EQ(c.at(L::DropOffEdge, L::DropOffEdge), 1u);  // (1,2)
	EXPECT_EQ(c.at(L::Ground, L::Ground), 4u);
	EXPECT_EQ(c.at(L::Ground, L::AboveGround), 1u);	 // (3,3)
	EXPECT_EQ(c.at(L::Ground, L::BelowGround), 1u);	 // (2,1)
	EXPECT_EQ(c.at(L::Ground, L::Unknown), 2u);	 // (3,2), (1,0)
	// Not scored: (0,0) is not visible although predicted DROP_OFF_EDGE; (2,0) is UNKNOWN in the
	// truth although predicted ABOVE_GROUND.
	EXPECT_EQ(c.at(L::Ground, L::DropOffEdge), 0u);
	for (int p = 0; p < kNumLabels; ++p) EXPECT_EQ(c.at(L::Unknown, static_cast<L>(p)), 0u);

	const CellMetrics m = CellMetrics::fromConfusion(c);
	EXPECT_NEAR(m.tp_pct, 75.0, kTol);	// 3 of 4 unsafe marked unsafe (one by UNKNOWN)
	EXPECT_NEAR(m.fn_pct, 25.0, kTol);
	EXPECT_NEAR(m.tn_pct, 50.0, kTol);
	EXPECT_NEAR(m.fp_pct, 50.0, kTol);
	EXPECT_NEAR(m.pr_pct, 300.0 / 7.0, kTol);
	EXPECT_NEAR(m.rc_pct, 75.0, kTol);
	EXPECT_NEAR(m.coverage_pct, 75.0, kTol);
}

TEST(CellEvaluation, NoVisibleLayerScoresEveryLabelledCell)
{
	SafetyMapData gt = handTruth();
	gt.visible.clear();
	const CellEvaluation e = evaluateCells(handPrediction(), gt);
	// 16 cells - 3 UNKNOWN in the truth = 13 scored; (0,0) now counts: GROUND -> DROP_OFF_EDGE.
	EXPECT_EQ(e.confusion.total(), 13u);
	EXPECT_EQ(e.skipped_not_visible, 0u);
	EXPECT_EQ(e.skipped_truth_unknown, 3u);
	EXPECT_EQ(e.confusion.at(L::Ground, L::DropOffEdge), 1u);
}

TEST(CellEvaluation, OffsetOriginAndLargerExtentGiveTheSameNumbers)
{
	// The hand prediction embedded in a 7x6 grid whose origin is 2 cells west and 1 cell south of
	// the truth's (1.0, 2.0); the extra cells are ABOVE_GROUND and lie outside the truth.
	const SafetyMapData small = handPrediction();
	SafetyMapData big = makeMap(std::vector<std::string>(6, "2222222"), 0.05, 1.0 - 2 * 0.05, 2.0 - 1 * 0.05);
	for (int iy = 0; iy < 4; ++iy)
		for (int ix = 0; ix < 4; ++ix) big.labels[big.geom.linear(ix + 2, iy + 1)] = small.labels[small.geom.linear(ix, iy)];
	const CellEvaluation aligned = evaluateCells(small, handTruth());
	const CellEvaluation shifted = evaluateCells(big, handTruth());
	expectSameConfusion(aligned.confusion, shifted.confusion);
	EXPECT_EQ(shifted.outside_map, 0u);
}

TEST(CellEvaluation, TruthCellOutsideThePredictedMapIsPredictedUnknown)
{
	// Prediction cropped to ix = 1..3 (origin one cell east, width 3). Scored cells of column 0:
	// (0,3) ABOVE_GROUND (was hazard), (0,2) BELOW_GROUND (was UNKNOWN), (0,1) GROUND (was GROUND):
	// all three become predicted UNKNOWN.
	SafetyMapData cropped = makeMap({"112", "410", "131", "021"}, 0.05, 1.05, 2.0);
	const CellEvaluation e = evaluateCells(cropped, handTruth());
	EXPECT_EQ(e.outside_map, 3u);
	const CellConfusion& c = e.confusion;
	EXPECT_EQ(c.at(L::AboveGround, L::AboveGround), 0u);
	EXPECT_EQ(c.at(L::AboveGround, L::Unknown), 1u);
	EXPECT_EQ(c.at(L::Ground, L::Ground), 3u);
	EXPECT_EQ(c.at(L::Ground, L::Unknown), 3u);
	// unsafe 4: marked unsafe 3 -> TP 75; safe 8: GROUND 3 -> TN 37.5, FP 62.5;
	// PR = 3 / (3 + 5) = 37.5; coverage = (12 - 5 UNKNOWN) / 12.
	const CellMetrics m = CellMetrics::fromConfusion(c);
	EXPECT_NEAR(m.tp_pct, 75.0, kTol);
	EXPECT_NEAR(m.tn_pct, 37.5, kTol);
	EXPECT_NEAR(m.fp_pct, 62.5, kTol);
	EXPECT_NEAR(m.pr_pct, 37.5, kTol);
	EXPECT_NEAR(m.coverage_pct, 700.0 / 12.0, kTol);
}

TEST(CellEvaluation, NoOverlapAtAll)
{
	const SafetyMapData far = makeMap({"11", "11"}, 0.05, 50.0, 50.0);
	const CellEvaluation e = evaluateCells(far, handTruth());
	EXPECT_EQ(e.outside_map, 12u);
	EXPECT_EQ(e.confusion.labelled(), 0u);
	EXPECT_NEAR(CellMetrics::fromConfusion(e.confusion).coverage_pct, 0.0, kTol);
}

TEST(CellEvaluation, CoarserPredictionIsANearestCellLookup)
{
	// Truth 4x4 GROUND at 5 cm, no visible layer; prediction 2x2 at 10 cm over the same square:
	// north-west ABOVE_GROUND, north-east GROUND, south-west GROUND, south-east UNKNOWN.
	// Each 10 cm cell holds 4 truth-cell centres.
	const SafetyMapData gt = makeMap({"1111", "1111", "1111", "1111"}, 0.05, -1.0, 0.5);
	const SafetyMapData coarse = makeMap({"21", "10"}, 0.10, -1.0, 0.5);
	const CellConfusion c = evaluateCells(coarse, gt).confusion;
	EXPECT_EQ(c.at(L::Ground, L::AboveGround), 4u);
	EXPECT_EQ(c.at(L::Ground, L::Ground), 8u);
	EXPECT_EQ(c.at(L::Ground, L::Unknown), 4u);
}

TEST(CellEvaluation, FinerPredictionIsSampledAtTruthCentres)
{
	// Prediction at 5/3 cm: each truth cell covers 3x3 fine cells and its centre falls in the middle
	// one. Middle cells hold the hand prediction, every other fine cell ABOVE_GROUND (must not count).
	const SafetyMapData coarse = handPrediction();
	SafetyMapData fine = makeMap(std::vector<std::string>(12, "222222222222"), 0.05 / 3, 1.0, 2.0);
	for (int iy = 0; iy < 4; ++iy)
		for (int ix = 0; ix < 4; ++ix)
			fine.labels[fine.geom.linear(3 * ix + 1, 3 * iy + 1)] = coarse.labels[coarse.geom.linear(ix, iy)];
	expectSameConfusion(evaluateCells(fine, handTruth()).confusion, evaluateCells(coarse, handTruth()).confusion);
}

TEST(CellEvaluation, EmptyScoringGivesZerosNotACrash)
{
	const SafetyMapData allUnknown = makeMap({"00", "00"});
	const CellEvaluation e = evaluateCells(handPrediction(), allUnknown);
	EXPECT_EQ(e.confusion.total(), 0u);
	EXPECT_EQ(e.skipped_truth_unknown, 4u);
	EXPECT_TRUE(std::isnan(CellMetrics::fromConfusion(e.confusion).tp_pct));
	EXPECT_EQ(evaluateCells(SafetyMapData{}, SafetyMapData{}).confusion.total(), 0u);
}

TEST(CellEvaluation, BadLayersThrowNamingTheMap)
{
	SafetyMapData badCode = handPrediction();
	badCode.labels[5] = 7;
	try
	{
		evaluateCells(badCode, handTruth());
		FAIL() << "expected an exception";
	}
	catch (const std::invalid_argument& e)
	{
		EXPECT_NE(std::string(e.what()).find("predicted map"), std::string::npos) << e.what();
		EXPECT_NE(std::string(e.what()).find("7"), std::string::npos) << e.what();
	}
	SafetyMapData badVisible = handTruth();
	badVisible.visible.resize(3);
	EXPECT_THROW(evaluateCells(handPrediction(), badVisible), std::invalid_argument);
}

}  // namespace lsm::eval
