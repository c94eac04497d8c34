// The fusion rule of 2008 §VI-2 on hand-made maps (different origins and resolutions), and the
// motion grid's drop-off instances.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <unistd.h>

#include "lsm/core/FileUtils.h"
#include "lsm/safety/MotionFusion.h"

namespace lsm::safety
{
namespace
{
using mrpt::math::TPoint2D;
using mrpt::math::TSegment2D;

TSegment2D seg(double x0, double y0, double x1, double y1) { return TSegment2D(TPoint2D(x0, y0), TPoint2D(x1, y1)); }

/** 6 x 4 cells of 0.1 m from (0, 0): row iy = 1 ABOVE_GROUND at ix = 4, UNKNOWN at ix = 5, the rest GROUND. */
SafetyMapData handMadeSafety()
{
	SafetyMapData m;
	m.geom = GridGeometry::covering(0, 0, 0.6, 0.4, 0.1);
	m.labels.assign(m.geom.cellCount(), code(Label::Ground));
	m.labels[m.geom.linear(4, 1)] = code(Label::AboveGround);
	m.labels[m.geom.linear(5, 1)] = code(Label::Unknown);
	return m;
}

/** A motion grid of 0.05 m cells, origin (-1, -1): drop-off cells along y in [0.10, 0.15), x in [0.0, 0.6). */
CMotionDropOffGrid handMadeMotion()
{
	CMotionDropOffGrid g(0.05, -1, 1, -1, 1);
	g.insertionOptions.drop_off_threshold = 2;
	for (int i = 0; i < 2; ++i) g.insertEdges({seg(0.001, 0.12, 0.599, 0.12)});
	g.insertEdges({seg(0.001, 0.32, 0.599, 0.32)});	 // once only: below the threshold
	return g;
}
}  // namespace

TEST(MotionFusion, GroundCellsUnderMotionDropOffsBecomeDropOffEdges)
{
	SafetyMapData m = handMadeSafety();
	const CMotionDropOffGrid g = handMadeMotion();
	// Safety row iy = 1 (y in [0.1, 0.2)) overlaps the drop-off cells; of its 6 cells, 4 are GROUND.
	EXPECT_EQ(fuseMotionDropOffs(m, g), 4u);
	for (int ix = 0; ix < 6; ++ix)
	{
		const Label expected = ix == 4 ? Label::AboveGround : ix == 5 ? Label::Unknown : Label::DropOffEdge;
		EXPECT_EQ(m.labelAt(ix, 1), expected) << "ix " << ix;
		EXPECT_EQ(m.labelAt(ix, 0), Label::Ground);
		EXPECT_EQ(m.labelAt(ix, 3), Label::Ground) << "count 1 < threshold must not fuse";
	}
	EXPECT_EQ(fuseMotionDropOffs(m, g), 0u);  // idempotent
}

TEST(MotionFusion, CoarseMotionCellsCoverEveryFineSafetyCellTheyOverlap)
{
	// Safety map of 0.05 m cells; a motion grid of 0.2 m cells with origin (-1, -1): its drop-off
	// cell [0.2, 0.4) x [0.0, 0.2) covers 4 x 4 safety cells; touching borders do not count.
	SafetyMapData m;
	m.geom = GridGeometry::covering(0, 0, 1.0, 0.5, 0.05);
	m.labels.assign(m.geom.cellCount(), code(Label::Ground));
	CMotionDropOffGrid g(0.2, -1, 1, -1, 1);
	g.insertionOptions.drop_off_threshold = 1;
	g.insertEdges({seg(0.25, 0.1, 0.35, 0.1)});
	ASSERT_EQ(g.dropOffCellCount(), 1u);
	EXPECT_EQ(fuseMotionDropOffs(m, g), 16u);
	EXPECT_EQ(m.labelAtPoint(0.225, 0.025), Label::DropOffEdge);
	EXPECT_EQ(m.labelAtPoint(0.375, 0.175), Label::DropOffEdge);
	EXPECT_EQ(m.labelAtPoint(0.175, 0.1), Label::Ground);
	EXPECT_EQ(m.labelAtPoint(0.425, 0.1), Label::Ground);
	EXPECT_EQ(m.labelAtPoint(0.3, 0.225), Label::Ground);
}

TEST(MotionFusion, RunSafetyMapIsFusedAndMotionOutsideItIsIgnored)
{
	CSafetyGridMap s(0.1, 0, 0.6, 0, 0.4);
	s.update(handMadeSafety(), 3);
	CMotionDropOffGrid g = handMadeMotion();
	g.insertEdges({seg(20.0, 20.0, 20.4, 20.0)});
	g.insertEdges({seg(20.0, 20.0, 20.4, 20.0)});  // a drop-off far outside the safety map
	const int w = s.data().geom.width;
	EXPECT_EQ(fuseMotionDropOffs(s, g, 7), 4u);
	EXPECT_EQ(s.labelAt(0.05, 0.15), Label::DropOffEdge);
	EXPECT_EQ(s.labelAt(0.45, 0.15), Label::AboveGround);
	EXPECT_EQ(s.data().geom.width, w) << "fusion must not grow the safety map";
	EXPECT_EQ(s.lastFrame()[s.data().geom.linear(s.data().geom.cellOf(0.05, 0.15)->ix, s.data().geom.cellOf(0.05, 0.15)->iy)], 7);
}

TEST(MotionFusion, DropOffInstancesAreConnectedGroupsWithCentreAndExtent)
{
	CMotionDropOffGrid g(0.05, -1, 1, -1, 1);
	g.insertionOptions.drop_off_threshold = 1;
	// Instance A: y = 0.12 row, x in [0.0, 0.6) (12 cells) plus a diagonal neighbour at (0.625, 0.175).
	g.insertEdges({seg(0.001, 0.12, 0.599, 0.12), seg(0.62, 0.17, 0.63, 0.18)});
	// Instance B: a vertical run x = -0.52, y in [-0.5, -0.3) (4 cells), not touching A.
	g.insertEdges({seg(-0.52, -0.499, -0.52, -0.301)});
	const auto inst = motionDropOffInstances(g);
	ASSERT_EQ(inst.size(), 2u);
	const auto& b = inst[0];  // scan order: row iy = 0 first, so B (lower) comes first
	const auto& a = inst[1];
	EXPECT_EQ(b.id, 1);
	EXPECT_EQ(b.cells, 4);
	EXPECT_NEAR(b.centre.x(), -0.525, 1e-9);
	EXPECT_NEAR(b.centre.y(), -0.4, 1e-9);
	EXPECT_NEAR(b.min.y(), -0.5, 1e-9);
	EXPECT_NEAR(b.max.y(), -0.3, 1e-9);
	EXPECT_NEAR(b.length_m, 0.2, 1e-9);
	EXPECT_EQ(a.cells, 13);
	EXPECT_NEAR(a.min.x(), 0.0, 1e-9);
	EXPECT_NEAR(a.max.x(), 0.65, 1e-9);
	EXPECT_NEAR(a.max.y(), 0.2, 1e-9);
	EXPECT_NEAR(a.centre.x(), (12 * 0.3 + 0.625) / 13, 1e-9);
	EXPECT_NEAR(a.distanceTo(Eigen::Vector2d(0.3, 0.5)), std::hypot(0.025, 0.375), 1e-9);  // to (0.275 or 0.325, 0.125)
	EXPECT_EQ(motionDropOffInstances(g, 5).size(), 1u);	 // B has 4 cells < 5

	const auto file = (std::filesystem::temp_directory_path() / ("lsm_test_md_" + std::to_string(::getpid()) + ".json")).string();
	writeMotionDropOffs(file, inst);
	const std::string text = readTextFile(file);
	std::filesystem::remove(file);
	EXPECT_NE(text.find("\"dropoffs\""), std::string::npos);
	EXPECT_NE(text.find("\"cells\": 13"), std::string::npos) << text;
}
}  // namespace lsm::safety
