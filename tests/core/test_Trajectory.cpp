// TUM read/write, pose interpolation and the camera mounting of Trajectory.h, by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "TempDirTest.h"
#include "lsm/core/Trajectory.h"

namespace lsm
{
namespace
{
constexpr double kDeg = M_PI / 180.0;
using mrpt::poses::CPose3D;

void expectPoseNear(const CPose3D& a, const CPose3D& b, double tol_m, double tol_rot)
{
	EXPECT_NEAR(a.x(), b.x(), tol_m);
	EXPECT_NEAR(a.y(), b.y(), tol_m);
	EXPECT_NEAR(a.z(), b.z(), tol_m);
	const auto Ra = a.getRotationMatrix(), Rb = b.getRotationMatrix();
	for (int i = 0; i < 3; ++i)
		for (int j = 0; j < 3; ++j) EXPECT_NEAR(Ra(i, j), Rb(i, j), tol_rot) << "R(" << i << "," << j << ")";
}
}  // namespace

class TumFiles : public test::TempDirTest
{
};

TEST_F(TumFiles, WriteReadRoundTrip)
{
	TimedPoses in;
	in.push_back({1767225600.0, CPose3D(0, 0, 0, 0, 0, 0)});
	in.push_back({1767225600.066667, CPose3D(1.25, -3.5, 0.125, 170 * kDeg, 5 * kDeg, -3 * kDeg)});
	in.push_back({1767225601.5, CPose3D(-12.345678, 7.654321, -0.42, -179 * kDeg, -20 * kDeg, 60 * kDeg)});
	const std::string f = path("traj.tum");
	writeTum(f, in);
	const TimedPoses out = readTum(f);
	ASSERT_EQ(out.size(), in.size());
	for (size_t i = 0; i < in.size(); ++i)
	{
		SCOPED_TRACE(i);
		EXPECT_NEAR(out[i].t, in[i].t, 1e-6);  // written with 6 decimals
		expectPoseNear(out[i].pose, in[i].pose, 1e-6, 1e-8);
	}
}

TEST_F(TumFiles, MalformedLineNamesFileAndLine)
{
	const std::string f = writeText("bad.tum", "# t x y z qx qy qz qw\n1.0 0 0 0 0 0 0 1\n2.0 1 2 3 0 0 0\n");
	try
	{
		readTum(f);
		FAIL() << "expected an exception";
	}
	catch (const std::runtime_error& e)
	{
		EXPECT_NE(std::string(e.what()).find(f + ":3"), std::string::npos) << e.what();
	}
}

TEST_F(TumFiles, OtherBadFilesAreRejectedWithTheLine)
{
	const std::string words = writeText("words.tum", "1.0 0 0 0 0 0 0 1\n\n2.0 a 0 0 0 0 0 1\n");
	const std::string backwards = writeText("back.tum", "2.0 0 0 0 0 0 0 1\n1.0 0 0 0 0 0 0 1\n");
	const std::string zeroq = writeText("zeroq.tum", "1.0 0 0 0 0 0 0 0\n");
	for (const auto& [file, line] : {std::pair{words, 3}, std::pair{backwards, 2}, std::pair{zeroq, 1}})
	{
		try
		{
			readTum(file);
			ADD_FAILURE() << file << ": expected an exception";
		}
		catch (const std::runtime_error& e)
		{
			EXPECT_NE(std::string(e.what()).find(file + ":" + std::to_string(line)), std::string::npos) << e.what();
		}
	}
	EXPECT_THROW(readTum(path("missing.tum")), std::runtime_error);
}

TEST(Trajectory, InterpolatePoseMidpointByHand)
{
	const TimedPoses p = {{0.0, CPose3D(0, 0, 0, 0, 0, 0)}, {2.0, CPose3D(2, 4, -2, 90 * kDeg, 0, 0)},
						  {3.0, CPose3D(2, 4, -2, 90 * kDeg, 0, 0)}};
	const auto mid = interpolatePose(p, 1.0);
	ASSERT_TRUE(mid.has_value());
	// Linear translation, SLERP about a fixed axis = linear in the angle: yaw 45 deg.
	expectPoseNear(*mid, CPose3D(1, 2, -1, 45 * kDeg, 0, 0), 1e-12, 1e-12);
	const auto quarter = interpolatePose(p, 0.5);
	ASSERT_TRUE(quarter.has_value());
	expectPoseNear(*quarter, CPose3D(0.5, 1, -0.5, 22.5 * kDeg, 0, 0), 1e-12, 1e-12);
	// At a sample and in the last segment (constant pose there).
	expectPoseNear(*interpolatePose(p, 2.0), p[1].pose, 1e-12, 1e-12);
	expectPoseNear(*interpolatePose(p, 2.7), p[1].pose, 1e-12, 1e-12);
	// No extrapolation.
	EXPECT_FALSE(interpolatePose(p, -0.01).has_value());
	EXPECT_FALSE(interpolatePose(p, 3.01).has_value());
	EXPECT_FALSE(interpolatePose({}, 0.0).has_value());
}

TEST(Trajectory, CameraPoseOnRobotAxesWithPitch20)
{
	const double pitch = 20 * kDeg;
	const CPose3D T = cameraPoseOnRobot(0.1, 0.05, 1.2, 0.0, pitch);
	const auto R = T.getRotationMatrix();  // columns: camera axes in the robot frame
	// Optical axis (camera +z): forward and pitched down by 20 deg.
	EXPECT_NEAR(R(0, 2), std::cos(pitch), 1e-12);
	EXPECT_NEAR(R(1, 2), 0.0, 1e-12);
	EXPECT_NEAR(R(2, 2), -std::sin(pitch), 1e-12);
	// Camera +x (image right) = robot -y (the robot's right).
	EXPECT_NEAR(R(0, 0), 0.0, 1e-12);
	EXPECT_NEAR(R(1, 0), -1.0, 1e-12);
	EXPECT_NEAR(R(2, 0), 0.0, 1e-12);
	// Camera +y (image down) = z x x = (-sin20, 0, -cos20): mostly down, tilted back.
	EXPECT_NEAR(R(0, 1), -std::sin(pitch), 1e-12);
	EXPECT_NEAR(R(1, 1), 0.0, 1e-12);
	EXPECT_NEAR(R(2, 1), -std::cos(pitch), 1e-12);
	EXPECT_NEAR(T.x(), 0.1, 1e-12);
	EXPECT_NEAR(T.y(), 0.05, 1e-12);
	EXPECT_NEAR(T.z(), 1.2, 1e-12);
	// A point 2 m along the optical axis, in the robot frame.
	double x, y, z;
	T.composePoint(0, 0, 2, x, y, z);
	EXPECT_NEAR(x, 0.1 + 2 * std::cos(pitch), 1e-12);
	EXPECT_NEAR(y, 0.05, 1e-12);
	EXPECT_NEAR(z, 1.2 - 2 * std::sin(pitch), 1e-12);
}

TEST(Trajectory, CameraPoseOnRobotLookingLeft)
{
	// Yaw 90 deg, no pitch: optical axis = robot +y, image right = robot +x, image down = -z.
	const auto R = cameraPoseOnRobot(0, 0, 1, 90 * kDeg, 0).getRotationMatrix();
	const double expected[3][3] = {{1, 0, 0}, {0, 0, 1}, {0, -1, 0}};
	for (int i = 0; i < 3; ++i)
		for (int j = 0; j < 3; ++j) EXPECT_NEAR(R(i, j), expected[i][j], 1e-12) << "R(" << i << "," << j << ")";
}

TEST(Trajectory, IsFinitePose)
{
	EXPECT_TRUE(isFinitePose(CPose3D(1, 2, 3, 0.1, 0.2, 0.3)));
	EXPECT_FALSE(isFinitePose(CPose3D(std::nan(""), 0, 0, 0, 0, 0)));
}
}  // namespace lsm
