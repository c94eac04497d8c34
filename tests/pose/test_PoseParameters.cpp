// PoseEstimator::Parameters: the shipped config/pose.ini loads; bad keys and values are named.
#include <gtest/gtest.h>

#include "PoseTestUtils.h"
#include "lsm/core/Params.h"

namespace
{
using lsm::pose::PoseEstimator;

/** Loads the shipped pose.ini with one key overridden; returns the error text ("" if none). */
std::string errorWith(const std::string& section, const std::string& key, const std::string& value)
{
	auto cfg = lsm::test::shippedPoseIni();
	cfg.write(section, key, value);
	try
	{
		lsm::test::loadParams(cfg);
	}
	catch (const lsm::ConfigError& e)
	{
		return e.what();
	}
	return "";
}

TEST(PoseParameters, ShippedIniLoadsWithItsValues)
{
	const auto p = lsm::test::loadParams(lsm::test::shippedPoseIni());
	EXPECT_EQ(p.mode, "icp");
	EXPECT_EQ(p.poseMode(), lsm::pose::PoseMode::ICP);
	EXPECT_DOUBLE_EQ(p.max_extrapolation_s, 0.2);
	EXPECT_TRUE(p.fuse_degenerate);
	EXPECT_EQ(p.degeneracy.min_normals, 40);
	EXPECT_EQ(p.icp_slam_section, "pose_icp_MappingApplication");
	EXPECT_EQ(p.icp_section, "pose_icp_ICP");
	// The ICP sections travel with the parameters, map blocks included.
	const mrpt::config::CConfigFileMemory icp(p.icp_sections);
	EXPECT_DOUBLE_EQ(icp.read_double("pose_icp_ICP", "thresholdDist", 0), 0.3);
	EXPECT_EQ(icp.read_int("pose_icp_MappingApplication", "pointsMap_count", 0), 1);
	EXPECT_DOUBLE_EQ(icp.read_double("pose_icp_MappingApplication_pointsMap_00_insertOpts", "minDistBetweenLaserPoints", 0), 0.05);
}

TEST(PoseParameters, UnknownKeysAreNamed)
{
	EXPECT_NE(errorWith("pose", "modee", "icp").find("[pose] modee"), std::string::npos);
	EXPECT_NE(errorWith("pose_degeneracy", "min_normal", "3").find("[pose_degeneracy] min_normal"), std::string::npos);
	EXPECT_NE(errorWith("pose_icp_ICP", "onlyClosestCorrespondences", "true").find("[pose_icp_ICP] onlyClosestCorrespondences"), std::string::npos);
	EXPECT_NE(errorWith("pose_icp_MappingApplication", "rawlog_file", "x").find("[pose_icp_MappingApplication] rawlog_file"), std::string::npos);
}

TEST(PoseParameters, BadValuesAreNamed)
{
	EXPECT_NE(errorWith("pose", "mode", "slam").find("[pose] mode"), std::string::npos);
	EXPECT_NE(errorWith("pose", "max_extrapolation_s", "-1").find("[pose] max_extrapolation_s"), std::string::npos);
	EXPECT_NE(errorWith("pose", "fuse_degenerate", "maybe").find("[pose] fuse_degenerate"), std::string::npos);
	EXPECT_NE(errorWith("pose_degeneracy", "normal_radius_m", "0").find("[pose_degeneracy] normal_radius_m"), std::string::npos);
	// MRPT's own loader would read these as 0 / ignore them.
	EXPECT_NE(errorWith("pose_icp_ICP", "thresholdDist", "abc").find("[pose_icp_ICP] thresholdDist"), std::string::npos);
	EXPECT_NE(errorWith("pose_icp_ICP", "ALFA", "1.5").find("[pose_icp_ICP] ALFA"), std::string::npos);
	EXPECT_NE(errorWith("pose_icp_ICP", "ICP_algorithm", "icpFancy").find("[pose_icp_ICP] ICP_algorithm"), std::string::npos);
	EXPECT_NE(errorWith("pose_icp_MappingApplication", "minICPgoodnessToAccept", "2").find("minICPgoodnessToAccept"), std::string::npos);
	EXPECT_NE(errorWith("pose_icp_MappingApplication", "pointsMap_count", "0").find("[pose_icp_MappingApplication] pointsMap_count"),
			  std::string::npos);
}

TEST(PoseParameters, FileModeNeedsAFile)
{
	EXPECT_NE(errorWith("pose", "mode", "file").find("[pose] trajectory_file"), std::string::npos);
	auto cfg = lsm::test::shippedPoseIni();
	cfg.write("pose", "mode", "file");
	cfg.write("pose", "trajectory_file", "/nonexistent/traj.tum");
	const auto p = lsm::test::loadParams(cfg);
	try
	{
		PoseEstimator est(p);
		FAIL() << "expected an error for the missing file";
	}
	catch (const std::exception& e)
	{
		EXPECT_NE(std::string(e.what()).find("/nonexistent/traj.tum"), std::string::npos);
	}
}

TEST(PoseParameters, SaveWritesTheKeysBack)
{
	auto p = lsm::test::loadParams(lsm::test::shippedPoseIni());
	p.mode = "odometry";
	p.odometry_prior_points = 7;
	mrpt::config::CConfigFileMemory out;
	p.saveToConfigFile(out, "pose");
	// Re-parsed: MRPT 2.5.8's CConfigFileMemory::write() with padding keeps the padded key in the
	// written object (getAllKeys() returns "mode    "), the text itself is fine.
	const auto q = lsm::test::loadParams(mrpt::config::CConfigFileMemory(out.getContent()));
	EXPECT_EQ(q.mode, "odometry");
	EXPECT_DOUBLE_EQ(q.odometry_prior_points, 7);
	EXPECT_EQ(q.icp_sections, p.icp_sections);
}

}  // namespace
