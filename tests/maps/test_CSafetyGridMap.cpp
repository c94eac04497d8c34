// CSafetyGridMap: growth keeps content, update from a local map, the DESIGN §2 files, round trip.
#include <gtest/gtest.h>
#include <mrpt/io/CMemoryStream.h>
#include <mrpt/serialization/CArchive.h>

#include <opencv2/imgcodecs.hpp>

#include "../common/TempDirTest.h"
#include "lsm/core/FileUtils.h"
#include "lsm/maps/CSafetyGridMap.h"

namespace
{
using lsm::CSafetyGridMap;
using lsm::Label;

class SafetyGridMapTest : public lsm::test::TempDirTest
{
};

TEST_F(SafetyGridMapTest, GrowsAndKeepsCells)
{
	CSafetyGridMap m(0.05, -1, 1, -1, 1);
	EXPECT_EQ(m.data().geom.width, 40);
	m.setCell(0.52, -0.33, Label::AboveGround, 0.5f, 0.0f, 3);
	m.setCell(7.01, 4.02, Label::DropOffEdge, 0.0f, 1.0f, 9);	// outside: grows
	EXPECT_EQ(m.labelAt(0.52, -0.33), Label::AboveGround);
	EXPECT_EQ(m.labelAt(7.01, 4.02), Label::DropOffEdge);
	EXPECT_EQ(m.labelAt(0.0, 0.0), Label::Unknown);
	// The lattice is kept: cell corners stay on multiples of the resolution from the old origin.
	const double k = (m.data().geom.origin_x_m + 1.0) / 0.05;
	EXPECT_NEAR(k, std::round(k), 1e-9);
}

TEST_F(SafetyGridMapTest, UpdateCopiesLabelledCellsAndRecordsFrames)
{
	CSafetyGridMap m(0.05, -1, 1, -1, 1);
	lsm::SafetyMapData local;
	local.geom = lsm::GridGeometry::covering(0.0, 0.0, 0.2, 0.1, 0.05);	 // 4 x 2 cells
	local.labels = {1, 2, 0, 3, 4, 1, 1, 0};
	local.height_m.assign(8, 0.1f);
	local.slope_deg.assign(8, 2.0f);
	m.update(local, 5);
	EXPECT_EQ(m.labelAt(0.025, 0.025), Label::Ground);
	EXPECT_EQ(m.labelAt(0.075, 0.025), Label::AboveGround);
	EXPECT_EQ(m.labelAt(0.175, 0.025), Label::BelowGround);
	local.labels = {2, 0, 0, 0, 0, 0, 0, 0};  // a later frame changes one cell, UNKNOWN keeps the rest
	m.update(local, 8);
	EXPECT_EQ(m.labelAt(0.025, 0.025), Label::AboveGround);
	EXPECT_EQ(m.labelAt(0.075, 0.025), Label::AboveGround);
	const auto c = m.data().geom.cellOf(0.025, 0.025);
	EXPECT_EQ(m.data().first_frame[m.data().geom.linear(c->ix, c->iy)], 5);
	EXPECT_EQ(m.lastFrame()[m.data().geom.linear(c->ix, c->iy)], 8);
}

TEST_F(SafetyGridMapTest, LabelVotesOutlastAFewContraryFrames)
{
	// Decay 0.9, by hand: five GROUND updates leave GROUND 1 + 0.9 + 0.81 + 0.729 + 0.6561 = 4.0951.
	// After m BELOW_GROUND updates GROUND has 4.0951 * 0.9^m, BELOW_GROUND (1 - 0.9^m) / 0.1:
	// m = 3: 2.985 against 2.710 (GROUND stays); m = 4: 2.687 against 3.439 (BELOW_GROUND).
	CSafetyGridMap m(0.05, -1, 1, -1, 1);
	m.setLabelVoteDecay(0.9);
	lsm::SafetyMapData local;
	local.geom = lsm::GridGeometry::covering(0.0, 0.0, 0.05, 0.05, 0.05);	 // one cell
	local.height_m.assign(1, 0.0f);
	local.slope_deg.assign(1, 0.0f);
	local.labels = {1};
	for (int f = 0; f < 5; ++f) m.update(local, f);
	local.labels = {3};
	for (int f = 5; f < 8; ++f)
	{
		m.update(local, f);
		EXPECT_EQ(m.labelAt(0.025, 0.025), Label::Ground) << "frame " << f;
	}
	m.update(local, 8);
	EXPECT_EQ(m.labelAt(0.025, 0.025), Label::BelowGround);
	// votes survive the grid growing
	m.setCell(9.0, 9.0, Label::AboveGround, 0.5f, 0.0f, 9);
	local.labels = {1};
	m.update(local, 10);  // GROUND 2.418 + 1 = 3.418 against BELOW 3.439 * 0.9 = 3.095
	EXPECT_EQ(m.labelAt(0.025, 0.025), Label::Ground);
	// decay 0: the latest label wins
	CSafetyGridMap latest(0.05, -1, 1, -1, 1);
	local.labels = {1};
	for (int f = 0; f < 5; ++f) latest.update(local, f);
	local.labels = {3};
	latest.update(local, 5);
	EXPECT_EQ(latest.labelAt(0.025, 0.025), Label::BelowGround);
	EXPECT_THROW(latest.setLabelVoteDecay(1.0), std::invalid_argument);
	EXPECT_THROW(latest.setLabelVoteDecay(-0.1), std::invalid_argument);
}

TEST_F(SafetyGridMapTest, WritesDesignFilesAndRosCostmap)
{
	CSafetyGridMap m(0.05, 0, 0.2, 0, 0.1);
	m.setCell(0.025, 0.025, Label::Ground, 0.0f, 8.0f, 0);
	m.setCell(0.075, 0.025, Label::AboveGround, 0.6f, 0.0f, 0);
	lsm::TimedPoses route{{0.0, mrpt::poses::CPose3D(0.01, 0.01, 0, 0, 0, 0)}, {1.0, mrpt::poses::CPose3D(0.15, 0.08, 0, 0, 0, 0)}};
	m.writeFiles(path("out"), "cs", 12, route);
	const auto back = lsm::readSafetyMap(path("out"));
	EXPECT_EQ(back.method, "cs");
	EXPECT_EQ(back.frames, 12);
	EXPECT_EQ(back.labelAtPoint(0.025, 0.025), Label::Ground);
	EXPECT_EQ(back.labelAtPoint(0.075, 0.025), Label::AboveGround);
	const auto i = back.geom.linear(0, 0);
	EXPECT_NEAR(back.slope_deg[i], 8.0f, 0.01f);
	const cv::Mat cost = cv::imread(path("out/costmap.pgm"), cv::IMREAD_UNCHANGED);
	ASSERT_FALSE(cost.empty());
	const int bottom = cost.rows - 1;  // north up: row rows-1 holds iy = 0
	EXPECT_EQ(cost.at<uint8_t>(bottom, 0), 254);  // ground: free
	EXPECT_EQ(cost.at<uint8_t>(bottom, 1), 0);	// hazard: occupied
	EXPECT_EQ(cost.at<uint8_t>(bottom, 2), 205);  // unknown
	EXPECT_NE(lsm::readTextFile(path("out/costmap.yaml")).find("image: costmap.pgm"), std::string::npos);
	EXPECT_TRUE(std::filesystem::exists(path("out/safety_map.png")));
}

TEST_F(SafetyGridMapTest, SerializationRoundTrip)
{
	CSafetyGridMap m(0.1, -1, 1, -1, 1);
	m.setCell(0.55, 0.35, Label::BelowGround, -0.3f, 0.0f, 4);
	mrpt::io::CMemoryStream buf;
	auto arch = mrpt::serialization::archiveFrom(buf);
	arch << m;
	buf.Seek(0);
	auto back = std::dynamic_pointer_cast<CSafetyGridMap>(arch.ReadObject());
	ASSERT_TRUE(back);
	EXPECT_EQ(back->labelAt(0.55, 0.35), Label::BelowGround);
	EXPECT_EQ(back->data().labels, m.data().labels);
	EXPECT_EQ(back->lastFrame(), m.lastFrame());
}
}  // namespace
