// Ground-truth labels, one hand-built scene per label, checked cell by cell against hand counts.
#include <gtest/gtest.h>

#include <cmath>

#include "GroundTruthTest.h"

namespace lsm::sim
{
namespace
{
constexpr size_t kCells = 120 * 80;	 // the 6 x 4 m extent at 5 cm
const double kTan8 = std::tan(8 * M_PI / 180), kTan20 = std::tan(20 * M_PI / 180);
}  // namespace

class GroundTruthLabels : public test::GroundTruthTest
{
};

TEST_F(GroundTruthLabels, FlatFloorIsAllGround)
{
	build(test::kFloor);
	ASSERT_EQ(gt_->map().geom.width, 120);
	ASSERT_EQ(gt_->map().geom.height, 80);
	EXPECT_EQ(count(Label::Ground), kCells);
	EXPECT_FLOAT_EQ(slopeAt(3.025, -1.475), 0.0f);
	EXPECT_FLOAT_EQ(heightAt(4.975, 1.975), 0.0f);
	EXPECT_TRUE(gt_->dropOffs().empty());
}

TEST_F(GroundTruthLabels, BoxFootprintIsAboveGround)
{
	// x in [1.5, 2.5], y in [-0.3, 0.3], 0.5 m high: 20 x 12 cells.
	build(std::string(test::kFloor) + "  - {type: box, center: [2, 0], size: [1, 0.6, 0.5]}\n");
	EXPECT_EQ(count(Label::AboveGround), 240u);
	EXPECT_EQ(count(Label::Ground), kCells - 240);
	expectRegion(1.5, -0.3, 2.5, 0.3, Label::AboveGround);
	EXPECT_EQ(at(1.475, 0.025), Label::Ground);
	EXPECT_EQ(at(2.525, 0.025), Label::Ground);
	EXPECT_EQ(at(2.025, 0.325), Label::Ground);
	EXPECT_NEAR(heightAt(2.025, 0.025), 0.5, 1e-6);	 // the box top
}

TEST_F(GroundTruthLabels, StepDownIsBelowGroundWithDropEdgeOnTheLip)
{
	// Everything east of x = 2 is 0.2 m lower: 60 x 80 cells below, the 80 lip cells at x in [1.95, 2] drop edges.
	build("  - {type: ground, rect: [-1, -2, 2, 2], height: 0}\n  - {type: ground, rect: [2, -2, 5, 2], height: -0.2}\n");
	EXPECT_EQ(count(Label::BelowGround), 60u * 80u);
	EXPECT_EQ(count(Label::DropOffEdge), 80u);
	EXPECT_EQ(count(Label::Ground), 59u * 80u);
	expectRegion(1.95, -2, 2.0, 2, Label::DropOffEdge);
	expectRegion(2.0, -2, 5, 2, Label::BelowGround);
	EXPECT_EQ(at(1.925, 1.025), Label::Ground);
	EXPECT_NEAR(heightAt(3.025, 0.025), -0.2, 1e-6);
}

TEST_F(GroundTruthLabels, PitIsBelowGroundRingedByDropEdges)
{
	// A 1 x 1 m pit, 0.5 m deep, at x in [2, 3], y in [-0.5, 0.5]; the floor is four rects around it.
	build(R"(  - {type: ground, rect: [-1, -2, 5, -0.5]}
  - {type: ground, rect: [-1, 0.5, 5, 2]}
  - {type: ground, rect: [-1, -0.5, 2, 0.5]}
  - {type: ground, rect: [3, -0.5, 5, 0.5]}
  - {type: ground, rect: [2, -0.5, 3, 0.5], height: -0.5}
)");
	EXPECT_EQ(count(Label::BelowGround), 400u);
	expectRegion(2, -0.5, 3, 0.5, Label::BelowGround);
	// 4-neighbours of the pit: 20 cells on each side; the diagonal corners stay GROUND.
	EXPECT_EQ(count(Label::DropOffEdge), 80u);
	expectRegion(1.95, -0.5, 2.0, 0.5, Label::DropOffEdge);
	expectRegion(3.0, -0.5, 3.05, 0.5, Label::DropOffEdge);
	expectRegion(2, 0.5, 3, 0.55, Label::DropOffEdge);
	expectRegion(2, -0.55, 3, -0.5, Label::DropOffEdge);
	EXPECT_EQ(at(1.975, 0.525), Label::Ground);
	EXPECT_EQ(at(3.025, -0.525), Label::Ground);
	EXPECT_EQ(count(Label::Ground), kCells - 480);
	const auto d = gt_->dropOffs();
	ASSERT_EQ(d.size(), 1u);  // the ring is 8-connected
	EXPECT_NEAR(d[0].height_m, 0.5, 1e-6);
	EXPECT_EQ(d[0].cells, 80);
}

TEST_F(GroundTruthLabels, EightDegreeRampIsGroundWithItsSlope)
{
	// From x = 1 to x = 3 along the centre line y = 0, 1 m wide.
	build(std::string(test::kFloor) + "  - {type: ramp, from: [1, 0], to: [3, 0], width: 1, z_from: 0, z_to: " + std::to_string(2 * kTan8) + "}\n");
	for (double x = 1.075; x < 2.9; x += 0.1)
	{
		SCOPED_TRACE(x);
		EXPECT_EQ(at(x, 0.025), Label::Ground);
		EXPECT_NEAR(slopeAt(x, 0.025), 8.0, 0.5);
		// Column top: the highest of the 3 x 3 sub-samples, at most 1/3 cell east of the centre.
		EXPECT_NEAR(heightAt(x, 0.025), kTan8 * (x - 1), kTan8 * 0.05 / 3 + 1e-6);
	}
	EXPECT_FLOAT_EQ(slopeAt(0.525, 0.025), 0.0f);
	// The high end is a 0.28 m cliff: its last row of cells is a drop edge.
	EXPECT_EQ(at(2.975, 0.025), Label::DropOffEdge);
}

TEST_F(GroundTruthLabels, TwentyDegreeRampIsNotGround)
{
	build(std::string(test::kFloor) + "  - {type: ramp, from: [1, 0], to: [3, 0], width: 1, z_from: 0, z_to: " + std::to_string(2 * kTan20) + "}\n");
	expectRegion(1.0, -0.5, 3.0, 0.5, Label::AboveGround);
	EXPECT_EQ(count(Label::AboveGround), 40u * 20u);
	EXPECT_EQ(at(0.975, 0.025), Label::Ground);
	EXPECT_EQ(at(3.025, 0.025), Label::Ground);
}

TEST_F(GroundTruthLabels, FloorUnderATableIsAboveGround)
{
	// Top 1.2 x 0.8 m at 0.70..0.74 m: x in [1.4, 2.6], y in [-0.4, 0.4] = 24 x 16 cells.
	build(std::string(test::kFloor) + "  - {type: table, center: [2, 0], size: [1.2, 0.8], height: 0.74}\n");
	EXPECT_EQ(at(2.025, 0.025), Label::AboveGround);  // between the legs, under the top
	EXPECT_EQ(at(1.425, 0.375), Label::AboveGround);
	expectRegion(1.4, -0.4, 2.6, 0.4, Label::AboveGround);
	EXPECT_EQ(count(Label::AboveGround), 24u * 16u);
	EXPECT_EQ(at(2.625, 0.025), Label::Ground);
	EXPECT_EQ(at(3.525, 0.025), Label::Ground);
	EXPECT_EQ(at(2.025, 0.425), Label::Ground);
}

TEST_F(GroundTruthLabels, CurbCutMakesTheStreetReachable)
{
	// Sidewalk x < 2 at 0, street x > 2 at -0.15; a 1 m wide cut ramp (7.1 deg) from (2, 0) to (3.2, 0).
	build(R"(  - {type: ground, rect: [-1, -2, 2, 2], height: 0}
  - {type: ground, rect: [2, -2, 5, 2], height: -0.15}
  - {type: ramp, from: [2, 0], to: [3.2, 0], width: 1, z_from: 0, z_to: -0.15}
)");
	EXPECT_EQ(count(Label::BelowGround), 0u);
	EXPECT_EQ(at(4.025, 1.525), Label::Ground);
	EXPECT_EQ(at(2.025, 1.525), Label::Ground);
	EXPECT_EQ(at(2.025, -1.975), Label::Ground);
	EXPECT_NEAR(heightAt(4.025, 1.525), -0.15, 1e-6);
	EXPECT_EQ(at(2.625, 0.025), Label::Ground);
	EXPECT_NEAR(slopeAt(2.625, 0.025), std::atan(0.15 / 1.2) * 180 / M_PI, 1e-3);
	// The lip stays a drop edge except where it meets the cut (y in [-0.5, 0.5]).
	expectRegion(1.95, 0.5, 2.0, 2, Label::DropOffEdge);
	expectRegion(1.95, -2, 2.0, -0.5, Label::DropOffEdge);
	expectRegion(1.95, -0.5, 2.0, 0.5, Label::Ground);
}

TEST_F(GroundTruthLabels, StartWithoutHeadroomThrows)
{
	// Under a table there is not robot_height_m + clearance_margin_m of free space.
	const std::string table = std::string(test::kFloor) + "  - {type: table, center: [0, 0], size: [1.2, 0.8], height: 0.74}\n";
	prepare(table);
	EXPECT_THROW(gt_->computeLabels(mrpt::poses::CPose2D(0, 0, 0)), std::runtime_error);
	prepare(test::kFloor);
	EXPECT_THROW(gt_->computeLabels(mrpt::poses::CPose2D(9, 0, 0)), std::runtime_error);
}
}  // namespace lsm::sim
