// Step 7 of Algorithm 1: the histogram mode, on hand-made distances.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "lsm/motion/HistogramMode.h"

namespace lsm::motion
{
TEST(HistogramMode, PicksTheFullestBinAndReturnsTheMeanOfItsValues)
{
	// Bins of 1 px: [3, 4) holds 3.1, 3.4, 3.7 (3 values), [10, 11) two, [-2, -1) one.
	const auto m = histogramMode({10.2, 3.1, -1.5, 3.4, 10.9, 3.7}, 1.0);
	ASSERT_TRUE(m);
	EXPECT_NEAR(*m, (3.1 + 3.4 + 3.7) / 3, 1e-12);
}

TEST(HistogramMode, OutliersDoNotMoveTheMode)
{
	// Matched features above an edge: most moved 12 px, a few wrong matches scatter.
	std::vector<double> d{12.1, 12.3, 11.9, 12.2, 12.0, 12.4, 3.0, 25.0, -7.0, 40.0};
	const auto m = histogramMode(d, 0.5);  // [12.0, 12.5): 12.1, 12.3, 12.2, 12.0, 12.4
	ASSERT_TRUE(m);
	EXPECT_NEAR(*m, 12.2, 1e-12);
}

TEST(HistogramMode, TiesGoToTheBinNearestTheMedian)
{
	// [0, 2): 0.5, 1.5; [4, 6): 4.5, 5.5; [20, 22): 21 -> median 4.5, so the [4, 6) bin.
	const auto m = histogramMode({0.5, 1.5, 4.5, 5.5, 21.0}, 2.0);
	ASSERT_TRUE(m);
	EXPECT_DOUBLE_EQ(*m, 5.0);
}

TEST(HistogramMode, NegativeValuesUseFloorBins)
{
	// Bin of -0.2 and -0.4 is [-0.5, 0); 0.1 is in [0, 0.5).
	const auto m = histogramMode({-0.2, -0.4, 0.1}, 0.5);
	ASSERT_TRUE(m);
	EXPECT_NEAR(*m, -0.3, 1e-12);
}

TEST(HistogramMode, EmptyOrNonFiniteGiveNothingAndBadBinThrows)
{
	EXPECT_FALSE(histogramMode({}, 1.0));
	EXPECT_FALSE(histogramMode({std::numeric_limits<double>::quiet_NaN()}, 1.0));
	const auto m = histogramMode({std::numeric_limits<double>::infinity(), 2.2}, 1.0);
	ASSERT_TRUE(m);
	EXPECT_DOUBLE_EQ(*m, 2.2);
	EXPECT_THROW(histogramMode({1.0}, 0.0), std::invalid_argument);
}
}  // namespace lsm::motion
