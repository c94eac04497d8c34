// SafetyAnalyzer::extractColumns on the two evidence grids of segmentation stereo: hand-made grids
// (heights worked out from the cell layout by hand), then the 2009 analysis on such a grid.
#include <gtest/gtest.h>

#include <vector>

#include "lsm/maps/CEvidenceVoxelMap.h"
#include "lsm/safety/SafetyAnalyzer.h"

namespace
{
using lsm::CEvidenceVoxelMap;
using lsm::Label;
using lsm::safety::ColumnSurfaces;
using lsm::safety::SafetyAnalyzer;
using P = mrpt::math::TPoint3Df;

constexpr uint8_t kH = lsm::kPointHorizontal, kV = lsm::kPointVertical;

/** 2 m x 2 m x 2 m from z = -1, 5 cm cells: cell iz spans [-1 + 0.05 iz, -1 + 0.05 (iz + 1)). */
CEvidenceVoxelMap smallMap() { return CEvidenceVoxelMap(2.0, 2.0, 2.0, -1.0, 0.05); }

/** `frames` frames of one point of kind `kind` at (x, y, z): that cell's evidence becomes `frames`. */
void add(CEvidenceVoxelMap& m, float x, float y, float z, uint8_t kind, int frames)
{
	for (int f = 0; f < frames; ++f) m.insertFrame(std::vector<P>{{x, y, z}}, std::vector<uint8_t>{kind});
}

std::vector<lsm::safety::Surface> columnAt(const ColumnSurfaces& c, double x, double y)
{
	const auto cell = c.geom.cellOf(x, y);
	EXPECT_TRUE(cell.has_value());
	return c.at(cell->ix, cell->iy);
}

TEST(SafetyEvidenceColumns, GeometryIsTheGridFootprint)
{
	const auto m = smallMap();
	const ColumnSurfaces c = SafetyAnalyzer::extractColumns(m);
	EXPECT_EQ(c.geom.width, 40);
	EXPECT_EQ(c.geom.height, 40);
	EXPECT_DOUBLE_EQ(c.geom.origin_x_m, -1.0);
	EXPECT_DOUBLE_EQ(c.geom.resolution_m, 0.05);
	for (const auto& col : c.columns) EXPECT_TRUE(col.empty());
}

TEST(SafetyEvidenceColumns, HorizontalCellAloneGetsItsCentreAndCellCentreXY)
{
	auto m = smallMap();
	add(m, 0.31f, -0.42f, 0.01f, kH, 5);  // cell [0, 0.05), centre 0.025
	const auto col = columnAt(SafetyAnalyzer::extractColumns(m), 0.31, -0.42);
	ASSERT_EQ(col.size(), 1u);
	EXPECT_NEAR(col[0].z_lo, 0.0, 1e-5);
	EXPECT_NEAR(col[0].z_top, 0.025, 1e-5);
	EXPECT_NEAR(col[0].x, 0.325, 1e-5);	 // centre of [0.30, 0.35)
	EXPECT_NEAR(col[0].y, -0.425, 1e-5);  // centre of [-0.45, -0.40)
	EXPECT_GT(col[0].gap_above, 1e8);
}

TEST(SafetyEvidenceColumns, PlaneSplitOnACellBoundaryGetsTheBoundary)
{
	// A floor at z = 0 whose points fall on both sides of the boundary: equal evidence below and above.
	auto m = smallMap();
	add(m, 0.0f, 0.0f, -0.001f, kH, 4);
	add(m, 0.0f, 0.0f, 0.001f, kH, 4);
	const auto col = columnAt(SafetyAnalyzer::extractColumns(m), 0.0, 0.0);
	ASSERT_EQ(col.size(), 1u);
	EXPECT_NEAR(col[0].z_lo, -0.05, 1e-5);
	EXPECT_NEAR(col[0].z_top, 0.0, 1e-5);  // mean of the centres -0.025 and 0.025
}

TEST(SafetyEvidenceColumns, WeakEvidenceAboveRaisesTheHeightWithinTheCell)
{
	// 6 frames in [0.10, 0.15) (centre 0.125), 2 below the occupied threshold (2) in the cell above (0.175):
	// (6 * 0.125 + 2 * 0.175) / 8 = 0.1375.
	auto m = smallMap();
	add(m, 0.5f, 0.5f, 0.12f, kH, 6);
	add(m, 0.5f, 0.5f, 0.16f, kH, 2);
	const auto col = columnAt(SafetyAnalyzer::extractColumns(m), 0.5, 0.5);
	ASSERT_EQ(col.size(), 1u);	// the weak cell is no matter
	EXPECT_NEAR(col[0].z_lo, 0.10, 1e-5);
	EXPECT_NEAR(col[0].z_top, 0.1375, 1e-5);
}

TEST(SafetyEvidenceColumns, StrongerEvidenceBelowClampsToTheTopCellsBottom)
{
	// 10 frames in [0, 0.05) and 3 in [0.05, 0.10): the run's top cell is the upper one; the mean
	// (10 * 0.025 + 3 * 0.075) / 13 = 0.0365 lies below it, so the top is its bottom, 0.05.
	auto m = smallMap();
	add(m, 0.5f, 0.5f, 0.02f, kH, 10);
	add(m, 0.5f, 0.5f, 0.07f, kH, 3);
	const auto col = columnAt(SafetyAnalyzer::extractColumns(m), 0.5, 0.5);
	ASSERT_EQ(col.size(), 1u);
	EXPECT_NEAR(col[0].z_top, 0.05, 1e-5);
}

TEST(SafetyEvidenceColumns, EitherGridIsMatterAndGapsSplitRuns)
{
	auto m = smallMap();
	// floor cell [0, 0.05) (horizontal); a vertical run [0.20, 0.35) (cells 24-26); one free cell
	// (0.35-0.40) bridged; [0.40, 0.45) vertical; then two free cells and a horizontal top [0.55, 0.60).
	add(m, 0.0f, 0.0f, 0.02f, kH, 3);
	for (float z : {0.22f, 0.27f, 0.32f, 0.42f}) add(m, 0.0f, 0.0f, z, kV, 3);
	add(m, 0.0f, 0.0f, 0.57f, kH, 3);
	const auto col = columnAt(SafetyAnalyzer::extractColumns(m), 0.0, 0.0);
	ASSERT_EQ(col.size(), 3u);
	EXPECT_NEAR(col[0].z_lo, 0.0, 1e-5);
	EXPECT_NEAR(col[0].z_top, 0.025, 1e-5);
	EXPECT_NEAR(col[0].gap_above, 0.175, 1e-5);	 // 0.20 - 0.025
	EXPECT_NEAR(col[1].z_lo, 0.20, 1e-5);
	EXPECT_NEAR(col[1].z_top, 0.425, 1e-5);	 // vertical-only top cell: its centre
	EXPECT_NEAR(col[1].gap_above, 0.125, 1e-5);	 // 0.55 - 0.425
	EXPECT_NEAR(col[2].z_lo, 0.55, 1e-5);
	EXPECT_NEAR(col[2].z_top, 0.575, 1e-5);
	// Evidence at the threshold (2 frames, occupied means > 2) is no matter.
	add(m, 0.5f, 0.0f, 0.02f, kH, 2);
	add(m, 0.5f, 0.0f, 0.32f, kV, 2);
	EXPECT_TRUE(columnAt(SafetyAnalyzer::extractColumns(m), 0.5, 0.0).empty());
}

TEST(SafetyEvidenceColumns, AnalysisOnEvidenceGridsFindsBoxStepAndEdge)
{
	// 6 m x 4 m window centred on (0, 0): floor at z = 0.01 for x < 1.5, a lower floor 0.3 m down
	// beyond it, a 0.4 m box (horizontal top, vertical sides) on the upper floor.
	CEvidenceVoxelMap m(6.0, 4.0, 2.0, -1.0, 0.05);
	std::vector<P> pts;
	std::vector<uint8_t> kinds;
	for (float x = -2.99f; x < 3.0f; x += 0.05f)
		for (float y = -1.99f; y < 2.0f; y += 0.05f)
		{
			const bool box = x > -1.0f && x < -0.5f && y > 0.5f && y < 1.0f;
			pts.push_back({x, y, box ? 0.41f : x < 1.5f ? 0.01f : -0.29f});
			kinds.push_back(kH);
			if (!box) continue;
			for (float z = 0.06f; z < 0.4f; z += 0.05f) pts.push_back({x, y, z}), kinds.push_back(kV);
		}
	for (int f = 0; f < 3; ++f) m.insertFrame(pts, kinds);
	SafetyAnalyzer an;
	const auto a = an.analyze(SafetyAnalyzer::extractColumns(m), 0.0, 0.0, 0.0);
	EXPECT_EQ(a.map.labelAtPoint(0.0, 0.0), Label::Ground);
	EXPECT_EQ(a.map.labelAtPoint(1.0, -1.0), Label::Ground);
	EXPECT_EQ(a.map.labelAtPoint(-0.75, 0.75), Label::AboveGround);
	EXPECT_EQ(a.map.labelAtPoint(2.5, 0.0), Label::BelowGround);
	EXPECT_EQ(a.map.labelAtPoint(1.475, 0.0), Label::DropOffEdge);	// the reachable cell along the lip
	EXPECT_NEAR(a.map.height_m[a.map.geom.linear(a.map.geom.cellOf(0.0, 0.0)->ix, a.map.geom.cellOf(0.0, 0.0)->iy)], 0.025, 0.01);
}
}  // namespace
