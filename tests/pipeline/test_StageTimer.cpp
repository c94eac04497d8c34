// StageTimer statistics on hand-made samples: median of odd and even counts, nearest-rank p95
// (rank ceil(0.95 n)), mean and max worked out by hand; Scope measures wall-clock time.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "lsm/pipeline/StageTimer.h"

namespace lsm::pipeline
{
namespace
{
constexpr double kTol = 1e-12;
}

TEST(StageTimer, OddCount)
{
	StageTimer t;
	for (const double v : {5.0, 1.0, 4.0, 2.0, 3.0}) t.add("disparity", v);
	const StageStats s = t.stats("disparity");
	EXPECT_EQ(s.count, 5u);
	EXPECT_NEAR(s.median_ms, 3.0, kTol);  // sorted 1 2 [3] 4 5
	EXPECT_NEAR(s.mean_ms, 15.0 / 5, kTol);
	EXPECT_NEAR(s.p95_ms, 5.0, kTol);  // rank ceil(4.75) = 5
	EXPECT_NEAR(s.max_ms, 5.0, kTol);
}

TEST(StageTimer, EvenCountMedianIsTheMeanOfTheMiddlePair)
{
	StageTimer t;
	for (const double v : {20.0, 3.0, 1.0, 10.0, 4.0, 2.0}) t.add("safety", v);
	const StageStats s = t.stats("safety");
	EXPECT_EQ(s.count, 6u);
	EXPECT_NEAR(s.median_ms, 3.5, kTol);  // sorted 1 2 [3 4] 10 20
	EXPECT_NEAR(s.mean_ms, 40.0 / 6, kTol);
	EXPECT_NEAR(s.p95_ms, 20.0, kTol);	// rank ceil(5.7) = 6
	EXPECT_NEAR(s.max_ms, 20.0, kTol);
}

TEST(StageTimer, P95IsNearestRank)
{
	// 1..20 in shuffled order: nearest rank ceil(0.95 * 20) = 19 -> 19 (linear interpolation
	// would give 19.05, index floor(0.95 n) = 19 would give 20).
	StageTimer t;
	for (const int v : {7, 19, 3, 12, 20, 1, 15, 9, 4, 18, 11, 2, 16, 6, 14, 8, 17, 5, 13, 10}) t.add("points", v);
	const StageStats s = t.stats("points");
	EXPECT_EQ(s.count, 20u);
	EXPECT_NEAR(s.p95_ms, 19.0, kTol);
	EXPECT_NEAR(s.median_ms, 10.5, kTol);
	EXPECT_NEAR(s.mean_ms, 10.5, kTol);	 // 210 / 20
	// 1..21: rank ceil(19.95) = 20.
	t.add("points", 21);
	EXPECT_NEAR(t.stats("points").p95_ms, 20.0, kTol);
	EXPECT_NEAR(t.stats("points").median_ms, 11.0, kTol);
}

TEST(StageTimer, SingleSample)
{
	StageTimer t;
	t.add("rectify", 2.5);
	const StageStats s = t.stats("rectify");
	EXPECT_EQ(s.count, 1u);
	EXPECT_NEAR(s.median_ms, 2.5, kTol);
	EXPECT_NEAR(s.p95_ms, 2.5, kTol);
	EXPECT_NEAR(s.mean_ms, 2.5, kTol);
}

TEST(StageTimer, UnknownStageIsAllZeros)
{
	StageTimer t;
	t.add("a", 1.0);
	const StageStats s = t.stats("b");
	EXPECT_EQ(s.count, 0u);
	EXPECT_EQ(s.median_ms, 0.0);
	EXPECT_EQ(s.p95_ms, 0.0);
	EXPECT_EQ(s.mean_ms, 0.0);
	EXPECT_EQ(s.max_ms, 0.0);
}

TEST(StageTimer, StagesAreListedOnceEach)
{
	StageTimer t;
	t.add("voxel_insert", 1);
	t.add("disparity", 1);
	t.add("voxel_insert", 2);
	EXPECT_EQ(t.stages(), (std::vector<std::string>{"disparity", "voxel_insert"}));
	EXPECT_EQ(t.stats("voxel_insert").count, 2u);
}

TEST(StageTimer, ScopeTimesItsLifetime)
{
	StageTimer t;
	{
		StageTimer::Scope s(t, "sleep");
		std::this_thread::sleep_for(std::chrono::milliseconds(30));
	}
	const StageStats s = t.stats("sleep");
	ASSERT_EQ(s.count, 1u);
	EXPECT_GE(s.median_ms, 30.0);
	EXPECT_LT(s.median_ms, 2000.0);
}

}  // namespace lsm::pipeline
