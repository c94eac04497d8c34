// CellConfusion, CellMetrics and PaperStyleMetrics on hand-filled confusion matrices.
#include <gtest/gtest.h>

#include <cmath>

#include "lsm/eval/CellMetrics.h"
#include "lsm/eval/PaperStyleMetrics.h"

namespace lsm::eval
{
namespace
{
constexpr double kTol = 1e-9;
using L = Label;

/** The confusion of the hand-made 4x4 maps (EvalTestMaps.h), 12 scored cells:
 * truth ABOVE_GROUND: 1 -> ABOVE_GROUND, 1 -> GROUND; BELOW_GROUND: 1 -> UNKNOWN;
 * DROP_OFF_EDGE: 1 -> DROP_OFF_EDGE; GROUND: 4 -> GROUND, 1 -> ABOVE_GROUND, 1 -> BELOW_GROUND,
 * 2 -> UNKNOWN. */
CellConfusion handConfusion()
{
	CellConfusion c;
	c.add(L::AboveGround, L::AboveGround);
	c.add(L::AboveGround, L::Ground);
	c.add(L::BelowGround, L::Unknown);
	c.add(L::DropOffEdge, L::DropOffEdge);
	c.add(L::Ground, L::Ground, 4);
	c.add(L::Ground, L::AboveGround);
	c.add(L::Ground, L::BelowGround);
	c.add(L::Ground, L::Unknown, 2);
	return c;
}
}  // namespace

TEST(CellConfusion, DerivedCounts)
{
	const CellConfusion c = handConfusion();
	EXPECT_EQ(c.total(), 12u);
	EXPECT_EQ(c.count(TruthClass::Unsafe), 4u);
	EXPECT_EQ(c.count(TruthClass::Safe), 8u);
	EXPECT_EQ(c.count(TruthClass::Unsafe, PredictionClass::Hazard), 2u);
	EXPECT_EQ(c.count(TruthClass::Unsafe, PredictionClass::Safe), 1u);
	EXPECT_EQ(c.count(TruthClass::Unsafe, PredictionClass::Unknown), 1u);
	EXPECT_EQ(c.count(TruthClass::Safe, PredictionClass::Hazard), 2u);
	EXPECT_EQ(c.count(TruthClass::Safe, PredictionClass::Unknown), 2u);
	EXPECT_EQ(c.labelled(), 9u);  // 12 - 3 UNKNOWN predictions
	EXPECT_EQ(c.at(L::Ground, L::Unknown), 2u);
	EXPECT_EQ(c.at(L::Unknown, L::Ground), 0u);
}

TEST(CellConfusion, RefusesTruthUnknown) { EXPECT_THROW(CellConfusion().add(L::Unknown, L::Ground), std::invalid_argument); }

TEST(CellMetrics, HandConfusionUnknownCountsAsMarkedUnsafe)
{
	const CellMetrics m = CellMetrics::fromConfusion(handConfusion());
	// unsafe = 4: marked unsafe = 2 hazards + 1 UNKNOWN = 3 -> TP 75 %, FN = 1 -> 25 %.
	EXPECT_NEAR(m.tp_pct, 75.0, kTol);
	EXPECT_NEAR(m.fn_pct, 25.0, kTol);
	// safe = 8: GROUND 4 -> TN 50 %; marked unsafe 2 hazards + 2 UNKNOWN = 4 -> FP 50 %.
	EXPECT_NEAR(m.tn_pct, 50.0, kTol);
	EXPECT_NEAR(m.fp_pct, 50.0, kTol);
	// PR = 3 / (3 + 4) = 42.857 %, RC = 3 / (3 + 1) = 75 %.
	EXPECT_NEAR(m.pr_pct, 300.0 / 7.0, kTol);
	EXPECT_NEAR(m.rc_pct, 75.0, kTol);
	// coverage = 9 labelled / 12 scored.
	EXPECT_NEAR(m.coverage_pct, 75.0, kTol);
}

TEST(PaperStyleMetrics, HandConfusionUnknownLeftOut)
{
	const PaperStyleMetrics m = PaperStyleMetrics::fromConfusion(handConfusion());
	// unsafe = 4: 2 hazards (50 %), 1 GROUND (25 %), 1 UNKNOWN (25 %).
	EXPECT_NEAR(m.tp_pct, 50.0, kTol);
	EXPECT_NEAR(m.fn_pct, 25.0, kTol);
	EXPECT_NEAR(m.unknown_unsafe_pct, 25.0, kTol);
	// safe = 8: 4 GROUND (50 %), 2 hazards (25 %), 2 UNKNOWN (25 %).
	EXPECT_NEAR(m.tn_pct, 50.0, kTol);
	EXPECT_NEAR(m.fp_pct, 25.0, kTol);
	EXPECT_NEAR(m.unknown_safe_pct, 25.0, kTol);
	// PR = 2 / (2 + 2) = 50 %, RC = 2 / (2 + 1) = 66.667 %.
	EXPECT_NEAR(m.pr_pct, 50.0, kTol);
	EXPECT_NEAR(m.rc_pct, 200.0 / 3.0, kTol);
}

TEST(CellMetrics, EmptyDenominatorsAreNaN)
{
	const CellMetrics empty = CellMetrics::fromConfusion(CellConfusion());
	for (const auto& f : CellMetrics::fields()) EXPECT_TRUE(std::isnan(empty.*(f.value))) << f.key;
	const PaperStyleMetrics emptyP = PaperStyleMetrics::fromConfusion(CellConfusion());
	for (const auto& f : PaperStyleMetrics::fields()) EXPECT_TRUE(std::isnan(emptyP.*(f.value))) << f.key;

	// Only safe cells, all predicted GROUND: no unsafe cells (TP, FN, RC undefined), nothing
	// marked unsafe (PR undefined); TN 100 %, FP 0 %, coverage 100 %.
	CellConfusion safeOnly;
	safeOnly.add(L::Ground, L::Ground, 3);
	const CellMetrics m = CellMetrics::fromConfusion(safeOnly);
	EXPECT_TRUE(std::isnan(m.tp_pct));
	EXPECT_TRUE(std::isnan(m.fn_pct));
	EXPECT_TRUE(std::isnan(m.rc_pct));
	EXPECT_TRUE(std::isnan(m.pr_pct));
	EXPECT_NEAR(m.tn_pct, 100.0, kTol);
	EXPECT_NEAR(m.fp_pct, 0.0, kTol);
	EXPECT_NEAR(m.coverage_pct, 100.0, kTol);
}

namespace
{
/** Sequence A: unsafe 4 = 3 hazards + 1 GROUND; safe 6, all GROUND. */
CellConfusion seqA()
{
	CellConfusion c;
	c.add(L::AboveGround, L::AboveGround, 2);
	c.add(L::DropOffEdge, L::BelowGround);
	c.add(L::BelowGround, L::Ground);
	c.add(L::Ground, L::Ground, 6);
	return c;
}
/** Sequence B: unsafe 1 = 1 UNKNOWN; safe 4 = 1 GROUND + 2 hazards + 1 UNKNOWN. */
CellConfusion seqB()
{
	CellConfusion c;
	c.add(L::AboveGround, L::Unknown);
	c.add(L::Ground, L::Ground);
	c.add(L::Ground, L::AboveGround, 2);
	c.add(L::Ground, L::Unknown);
	return c;
}
}  // namespace

TEST(CellMetrics, PooledVersusAverage)
{
	// A: TP 3/4 = 75, FN 25, TN 100, FP 0, PR 3/3 = 100, RC 75, coverage 10/10 = 100.
	// B: TP 1/1 = 100, FN 0, TN 1/4 = 25, FP 3/4 = 75, PR 1/4 = 25, RC 100, coverage 3/5 = 60.
	const CellMetrics a = CellMetrics::fromConfusion(seqA()), b = CellMetrics::fromConfusion(seqB());
	EXPECT_NEAR(b.pr_pct, 25.0, kTol);
	const CellMetrics avg = CellMetrics::average({a, b});
	EXPECT_NEAR(avg.tp_pct, 87.5, kTol);
	EXPECT_NEAR(avg.fn_pct, 12.5, kTol);
	EXPECT_NEAR(avg.tn_pct, 62.5, kTol);
	EXPECT_NEAR(avg.fp_pct, 37.5, kTol);
	EXPECT_NEAR(avg.pr_pct, 62.5, kTol);
	EXPECT_NEAR(avg.rc_pct, 87.5, kTol);
	EXPECT_NEAR(avg.coverage_pct, 80.0, kTol);

	// Pooled: unsafe 5 (tp 4, fn 1), safe 10 (tn 7, fp 3): TP 80, FN 20, TN 70, FP 30,
	// PR 4/7, RC 80, coverage 13/15.
	CellConfusion pooled = seqA();
	pooled += seqB();
	const CellMetrics p = CellMetrics::fromConfusion(pooled);
	EXPECT_NEAR(p.tp_pct, 80.0, kTol);
	EXPECT_NEAR(p.fn_pct, 20.0, kTol);
	EXPECT_NEAR(p.tn_pct, 70.0, kTol);
	EXPECT_NEAR(p.fp_pct, 30.0, kTol);
	EXPECT_NEAR(p.pr_pct, 400.0 / 7.0, kTol);
	EXPECT_NEAR(p.rc_pct, 80.0, kTol);
	EXPECT_NEAR(p.coverage_pct, 1300.0 / 15.0, kTol);
}

TEST(PaperStyleMetrics, PooledVersusAverageSkipsUndefined)
{
	// A: TP 75, FN 25, UNK 0, TN 100, FP 0, UNK 0, PR 100, RC 75.
	// B: TP 0, FN 0, UNK 100, TN 25, FP 50, UNK 25, PR 0/2 = 0, RC 0/0 undefined.
	const PaperStyleMetrics b = PaperStyleMetrics::fromConfusion(seqB());
	EXPECT_TRUE(std::isnan(b.rc_pct));
	EXPECT_NEAR(b.pr_pct, 0.0, kTol);
	const PaperStyleMetrics avg = PaperStyleMetrics::average({PaperStyleMetrics::fromConfusion(seqA()), b});
	EXPECT_NEAR(avg.tp_pct, 37.5, kTol);
	EXPECT_NEAR(avg.unknown_unsafe_pct, 50.0, kTol);
	EXPECT_NEAR(avg.tn_pct, 62.5, kTol);
	EXPECT_NEAR(avg.fp_pct, 25.0, kTol);
	EXPECT_NEAR(avg.pr_pct, 50.0, kTol);
	EXPECT_NEAR(avg.rc_pct, 75.0, kTol);  // B's undefined RC is left out

	// Pooled: unsafe 5 = 3 hazards + 1 GROUND + 1 UNKNOWN; safe 10 = 7 GROUND + 2 hazards + 1 UNKNOWN.
	CellConfusion pooled = seqA();
	pooled += seqB();
	const PaperStyleMetrics p = PaperStyleMetrics::fromConfusion(pooled);
	EXPECT_NEAR(p.tp_pct, 60.0, kTol);
	EXPECT_NEAR(p.fn_pct, 20.0, kTol);
	EXPECT_NEAR(p.unknown_unsafe_pct, 20.0, kTol);
	EXPECT_NEAR(p.tn_pct, 70.0, kTol);
	EXPECT_NEAR(p.fp_pct, 20.0, kTol);
	EXPECT_NEAR(p.unknown_safe_pct, 10.0, kTol);
	EXPECT_NEAR(p.pr_pct, 60.0, kTol);	// 3 / (3 + 2)
	EXPECT_NEAR(p.rc_pct, 75.0, kTol);	// 3 / (3 + 1)
}

TEST(CellMetrics, AverageOfUndefinedIsUndefined)
{
	const CellMetrics avg = CellMetrics::average({CellMetrics{}, CellMetrics{}});
	EXPECT_TRUE(std::isnan(avg.tp_pct));
	EXPECT_TRUE(std::isnan(CellMetrics::average({}).pr_pct));
}

}  // namespace lsm::eval
