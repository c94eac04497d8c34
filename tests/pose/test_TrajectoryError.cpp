// ATE and trajectory alignment, against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>

#include "lsm/pose/TrajectoryError.h"

namespace
{
using lsm::TimedPoses;
using mrpt::poses::CPose3D;

TimedPoses line3() { return {{0.0, CPose3D(0, 0, 0, 0, 0, 0)}, {1.0, CPose3D(1, 0, 0, 0, 0, 0)}, {2.0, CPose3D(2, 0, 0, 0, 0, 0)}}; }

TEST(TrajectoryError, AteOfThreePosesByHand)
{
	// Errors 0, 1 (y) and 0.5 (x): rmse = sqrt((0 + 1 + 0.25) / 3), mean = 1.5 / 3, max = 1.
	const TimedPoses truth = {{0.0, CPose3D(0, 0, 0, 0, 0, 0)}, {1.0, CPose3D(1, 1, 0, 0, 0, 0)}, {2.0, CPose3D(2.5, 0, 0, 0, 0, 0)}};
	const auto a = lsm::pose::ate(line3(), truth);
	EXPECT_EQ(a.n, 3u);
	EXPECT_NEAR(a.rmse_m, std::sqrt(1.25 / 3), 1e-12);
	EXPECT_NEAR(a.mean_m, 0.5, 1e-12);
	EXPECT_NEAR(a.max_m, 1.0, 1e-12);
}

TEST(TrajectoryError, InterpolatesTheEstimateAndSkipsTruthOutsideIt)
{
	// Truth at t = 0.5 lies 0.3 m beside the estimate's interpolated (0.5, 0); t = 3 is not covered.
	const TimedPoses truth = {{0.5, CPose3D(0.5, 0.3, 0, 0, 0, 0)}, {3.0, CPose3D(9, 9, 0, 0, 0, 0)}};
	const auto a = lsm::pose::ate(line3(), truth);
	EXPECT_EQ(a.n, 1u);
	EXPECT_NEAR(a.rmse_m, 0.3, 1e-12);
	EXPECT_EQ(lsm::pose::ate(line3(), {{5.0, CPose3D()}}).n, 0u);
}

TEST(TrajectoryError, PlanarIgnoresHeight)
{
	const TimedPoses truth = {{1.0, CPose3D(1, 0, 0.4, 0, 0, 0)}};
	EXPECT_NEAR(lsm::pose::ate(line3(), truth, true).rmse_m, 0.0, 1e-12);
	EXPECT_NEAR(lsm::pose::ate(line3(), truth, false).rmse_m, 0.4, 1e-12);
}

TEST(TrajectoryError, FirstPoseAlignmentRemovesTheStartOffset)
{
	// The estimate is the truth seen from a frame rotated by 90 deg and shifted: aligning the first
	// pose recovers it exactly.
	const CPose3D offset(3, -2, 0, M_PI / 2, 0, 0);
	TimedPoses truth = line3(), est;
	for (const auto& tp : truth) est.push_back({tp.t, offset + tp.pose});
	EXPECT_GT(lsm::pose::ate(est, truth).rmse_m, 1.0);
	const auto aligned = lsm::pose::alignToFirstPose(est, truth);
	EXPECT_NEAR(lsm::pose::ate(aligned, truth).max_m, 0.0, 1e-9);
	EXPECT_NEAR(aligned[2].pose.yaw(), 0.0, 1e-9);
}

TEST(TrajectoryError, RigidAlignmentFindsTheLeastSquaresTransform)
{
	// Truth on an L; the estimate is rotated by 30 deg and shifted, plus a first-pose error that a
	// first-pose alignment would spread over the whole path but a rigid fit averages out.
	const TimedPoses truth = {{0, CPose3D(0, 0, 0, 0, 0, 0)}, {1, CPose3D(1, 0, 0, 0, 0, 0)}, {2, CPose3D(2, 0, 0, 0, 0, 0)}, {3, CPose3D(2, 1, 0, 0, 0, 0)}};
	const CPose3D T(1, 2, 0, 30 * M_PI / 180, 0, 0);
	TimedPoses est;
	for (const auto& tp : truth) est.push_back({tp.t, T + tp.pose});
	EXPECT_NEAR(lsm::pose::ate(lsm::pose::alignRigid(est, truth), truth).max_m, 0.0, 1e-9);
	EXPECT_NEAR(lsm::pose::ate(lsm::pose::alignRigid(est, truth, false), truth).max_m, 0.0, 1e-9);
	est[0].pose = T + CPose3D(0.2, 0, 0, 0.1, 0, 0);
	const double rigid = lsm::pose::ate(lsm::pose::alignRigid(est, truth), truth).rmse_m;
	const double first = lsm::pose::ate(lsm::pose::alignToFirstPose(est, truth), truth).rmse_m;
	EXPECT_LT(rigid, first);
	EXPECT_LT(rigid, 0.2);
}

}  // namespace
