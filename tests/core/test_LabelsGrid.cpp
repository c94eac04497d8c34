// Labels (names, codes, colours) and GridGeometry index math, checked against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>

#include "lsm/core/GridGeometry.h"
#include "lsm/core/Labels.h"

namespace lsm
{
TEST(Labels, CodesAndNamesRoundTrip)
{
	// The documented codes (Labels.h, DESIGN §4): the pixel values of labels.png.
	const struct
	{
		int code;
		const char* name;
		Label label;
		bool unsafe;
	} table[] = {{0, "UNKNOWN", Label::Unknown, false},
				 {1, "GROUND", Label::Ground, false},
				 {2, "ABOVE_GROUND", Label::AboveGround, true},
				 {3, "BELOW_GROUND", Label::BelowGround, true},
				 {4, "DROP_OFF_EDGE", Label::DropOffEdge, true}};
	for (const auto& e : table)
	{
		SCOPED_TRACE(e.name);
		EXPECT_EQ(code(e.label), e.code);
		ASSERT_TRUE(labelFromCode(e.code).has_value());
		EXPECT_EQ(*labelFromCode(e.code), e.label);
		EXPECT_STREQ(labelName(e.label), e.name);
		ASSERT_TRUE(labelFromName(e.name).has_value());
		EXPECT_EQ(*labelFromName(e.name), e.label);
		EXPECT_EQ(isUnsafe(e.label), e.unsafe);
	}
	EXPECT_EQ(kNumLabels, 5);
}

TEST(Labels, ParsersRejectWhatIsNotALabel)
{
	EXPECT_FALSE(labelFromCode(-1).has_value());
	EXPECT_FALSE(labelFromCode(5).has_value());
	EXPECT_FALSE(labelFromCode(255).has_value());
	EXPECT_FALSE(labelFromName("").has_value());
	EXPECT_FALSE(labelFromName("GRASS").has_value());
	EXPECT_FALSE(labelFromName("DROP_OFF").has_value());
	// Names are case-insensitive.
	ASSERT_TRUE(labelFromName("drop_off_edge").has_value());
	EXPECT_EQ(*labelFromName("drop_off_edge"), Label::DropOffEdge);
	ASSERT_TRUE(labelFromName("Below_Ground").has_value());
	EXPECT_EQ(*labelFromName("Below_Ground"), Label::BelowGround);
}

TEST(Labels, ColoursFollowTheFig5Scheme)
{
	// White ground, black above ground; the other three are greys with
	// below ground darker than drop-off edge darker than unknown.
	auto isGrey = [](Rgb c) { return c.r == c.g && c.g == c.b; };
	const Rgb ground = labelColour(Label::Ground), above = labelColour(Label::AboveGround);
	const Rgb below = labelColour(Label::BelowGround), edge = labelColour(Label::DropOffEdge), unknown = labelColour(Label::Unknown);
	EXPECT_EQ(ground.r, 255);
	EXPECT_TRUE(isGrey(ground));
	EXPECT_EQ(above.r, 0);
	EXPECT_TRUE(isGrey(above));
	EXPECT_TRUE(isGrey(below));
	EXPECT_TRUE(isGrey(edge));
	EXPECT_TRUE(isGrey(unknown));
	EXPECT_GT(below.r, above.r);
	EXPECT_LT(below.r, edge.r);
	EXPECT_LT(edge.r, unknown.r);
	EXPECT_LT(unknown.r, ground.r);
}

TEST(GridGeometry, CoveringRoundsUpToWholeCells)
{
	// [-1, 0.5] x [2, 2.3] at 0.1 m: 1.5 / 0.1 = 15 cells (exactly, despite 15.000000000000002 in
	// floating point) and 0.3 / 0.1 = 3 cells (despite 2.9999999999999996).
	const GridGeometry g = GridGeometry::covering(-1.0, 2.0, 0.5, 2.3, 0.1);
	EXPECT_EQ(g.width, 15);
	EXPECT_EQ(g.height, 3);
	EXPECT_EQ(g.cellCount(), 45u);
	EXPECT_DOUBLE_EQ(g.origin_x_m, -1.0);
	EXPECT_DOUBLE_EQ(g.origin_y_m, 2.0);
	// A range that is not a whole number of cells gets one more: 1.04 / 0.1 -> 11.
	EXPECT_EQ(GridGeometry::covering(0, 0, 1.04, 0.1, 0.1).width, 11);
}

TEST(GridGeometry, CellOfAndCentreByHand)
{
	const GridGeometry g = GridGeometry::covering(-1.0, 2.0, 0.5, 2.3, 0.1);
	// Lower-left corner belongs to cell (0,0); its centre is origin + half a cell.
	ASSERT_TRUE(g.cellOf(-1.0, 2.0).has_value());
	EXPECT_EQ(*g.cellOf(-1.0, 2.0), (CellIndex{0, 0}));
	EXPECT_EQ(*g.cellOf(-0.96, 2.04), (CellIndex{0, 0}));
	// x = -0.63 -> (0.37 / 0.1) = 3.7 -> ix 3; y = 2.27 -> 2.7 -> iy 2.
	ASSERT_TRUE(g.cellOf(-0.63, 2.27).has_value());
	EXPECT_EQ(*g.cellOf(-0.63, 2.27), (CellIndex{3, 2}));
	EXPECT_NEAR(g.centreX(3), -0.65, 1e-12);
	EXPECT_NEAR(g.centreY(2), 2.25, 1e-12);
	EXPECT_NEAR(g.centreX(14), 0.45, 1e-12);
	// The centre of every cell maps back to that cell.
	for (int iy = 0; iy < g.height; ++iy)
		for (int ix = 0; ix < g.width; ++ix)
		{
			const auto c = g.cellOf(g.centreX(ix), g.centreY(iy));
			ASSERT_TRUE(c.has_value());
			EXPECT_EQ(*c, (CellIndex{ix, iy}));
		}
	// Row-major, iy = 0 first.
	EXPECT_EQ(g.linear(2, 1), 17u);
	EXPECT_EQ(g.linear(14, 2), 44u);
	// Outside: left of, below, and at/after the far edges.
	EXPECT_FALSE(g.cellOf(-1.0001, 2.1).has_value());
	EXPECT_FALSE(g.cellOf(-0.5, 1.9999).has_value());
	EXPECT_FALSE(g.cellOf(0.51, 2.1).has_value());
	EXPECT_FALSE(g.cellOf(0.0, 2.31).has_value());
	EXPECT_TRUE(g.contains(14, 2));
	EXPECT_FALSE(g.contains(15, 2));
	EXPECT_FALSE(g.contains(0, -1));
}
}  // namespace lsm
