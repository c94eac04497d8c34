// CMotionDropOffGrid: exact cell traversal, accumulation once per edge per frame, the threshold,
// growth, save/load, files, and creation from a CMultiMetricMap .ini.
#include <gtest/gtest.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/io/CMemoryStream.h>
#include <mrpt/maps/CMultiMetricMap.h>
#include <mrpt/opengl/CSetOfObjects.h>
#include <mrpt/serialization/CArchive.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <unistd.h>

#include "lsm/core/FileUtils.h"
#include "lsm/maps/CMotionDropOffGrid.h"

namespace lsm
{
namespace
{
using mrpt::math::TPoint2D;
using mrpt::math::TSegment2D;

TSegment2D seg(double x0, double y0, double x1, double y1) { return TSegment2D(TPoint2D(x0, y0), TPoint2D(x1, y1)); }

GridGeometry unitGrid()
{
	GridGeometry g;
	g.width = g.height = 10, g.resolution_m = 0.05, g.origin_x_m = 0, g.origin_y_m = 0;
	return g;
}
}  // namespace

TEST(CMotionDropOffGrid, SegmentTraversalVisitsExactlyTheCellsItCrosses)
{
	// (0.01, 0.01) -> (0.11, 0.06): y = 0.01 + (x - 0.01) / 2 crosses x = 0.05 at y = 0.03, y = 0.05 at
	// x = 0.09 and x = 0.10 at y = 0.055 -> cells (0,0), (1,0), (1,1), (2,1).
	const auto c = cellsOnSegment(unitGrid(), 0.01, 0.01, 0.11, 0.06);
	const std::vector<CellIndex> expected{{0, 0}, {1, 0}, {1, 1}, {2, 1}};
	EXPECT_EQ(c, expected);
	// Backwards gives the same cells in reverse order.
	auto back = cellsOnSegment(unitGrid(), 0.11, 0.06, 0.01, 0.01);
	std::reverse(back.begin(), back.end());
	EXPECT_EQ(back, expected);
	// Horizontal through 3 cells, a point segment in one cell, and cells outside are left out.
	EXPECT_EQ(cellsOnSegment(unitGrid(), 0.02, 0.12, 0.14, 0.12), (std::vector<CellIndex>{{0, 2}, {1, 2}, {2, 2}}));
	EXPECT_EQ(cellsOnSegment(unitGrid(), 0.07, 0.07, 0.07, 0.07), (std::vector<CellIndex>{{1, 1}}));
	EXPECT_EQ(cellsOnSegment(unitGrid(), -0.08, 0.01, 0.03, 0.01), (std::vector<CellIndex>{{0, 0}}));
}

TEST(CMotionDropOffGrid, EdgesAccumulateOncePerEdgePerFrameAndTheThresholdMarksDropOffs)
{
	CMotionDropOffGrid g(0.05, -1, 1, -1, 1);
	g.insertionOptions.drop_off_threshold = 3;
	EXPECT_TRUE(g.isEmpty());
	// A 0.5 m edge along y = 0.025 from x = 0.0 to 0.5 (exclusive end inside cell 9): 10 cells.
	const auto lip = seg(0.001, 0.025, 0.499, 0.025);
	EXPECT_EQ(g.insertEdges({lip}), 10u);
	EXPECT_EQ(g.countAt(0.2, 0.02), 1);
	EXPECT_EQ(g.dropOffCellCount(), 0u);
	g.insertEdges({lip});
	EXPECT_FALSE(g.isDropOffAt(0.2, 0.02));
	// Third frame: two edges over the same cells count twice (once per edge), so the threshold is passed.
	EXPECT_EQ(g.insertEdges({lip, seg(0.101, 0.03, 0.149, 0.03)}), 11u);
	EXPECT_EQ(g.countAt(0.12, 0.02), 4);
	EXPECT_EQ(g.countAt(0.2, 0.02), 3);
	EXPECT_TRUE(g.isDropOffAt(0.2, 0.02));
	EXPECT_FALSE(g.isDropOffAt(0.2, 0.08));	 // the row above was never touched
	EXPECT_EQ(g.dropOffCellCount(), 10u);
	EXPECT_EQ(g.frames(), 3);
	// Non-finite and over-long edges are ignored; an empty frame still counts as a frame.
	EXPECT_EQ(g.insertEdges({seg(0, 0, std::nan(""), 1), seg(-40, 0, 40, 0)}), 0u);
	EXPECT_EQ(g.frames(), 4);
	const SafetyMapData labels = g.asLabelMap();
	EXPECT_EQ(labels.labelAtPoint(0.2, 0.02), Label::DropOffEdge);
	EXPECT_EQ(labels.labelAtPoint(0.2, 0.08), Label::Unknown);
}

TEST(CMotionDropOffGrid, GrowsToCoverEdgesAndKeepsCountsInPlace)
{
	CMotionDropOffGrid g(0.1, 0, 1, 0, 1);
	g.insertEdges({seg(0.51, 0.55, 0.59, 0.55)});
	ASSERT_EQ(g.countAt(0.55, 0.55), 1);
	g.insertEdges({seg(-3.05, 7.05, -3.05, 7.15)});	 // far outside: grows left and up
	EXPECT_LE(g.geometry().origin_x_m, -3.05);
	EXPECT_GT(g.geometry().origin_y_m + g.geometry().height * 0.1, 7.15);
	EXPECT_EQ(g.countAt(0.55, 0.55), 1);
	EXPECT_EQ(g.countAt(-3.05, 7.1), 1);
	EXPECT_EQ(g.countAt(0.45, 0.55), 0);
	// The lattice is kept: cell borders still on multiples of 0.1 from the first origin.
	EXPECT_NEAR(std::remainder(g.geometry().origin_x_m, 0.1), 0.0, 1e-9);
}

TEST(CMotionDropOffGrid, SerializationRoundTrip)
{
	CMotionDropOffGrid g(0.05, -1, 1, -1, 1);
	g.insertionOptions.drop_off_threshold = 2;
	g.insertionOptions.increment = 2;
	g.insertEdges({seg(-0.5, -0.5, 0.5, 0.3)});
	g.insertEdges({seg(-3.0, 0.1, -2.5, 0.1)});
	mrpt::io::CMemoryStream buf;
	mrpt::serialization::archiveFrom(buf) << g;
	buf.Seek(0);
	CMotionDropOffGrid h;
	mrpt::serialization::archiveFrom(buf) >> h;
	EXPECT_EQ(h.geometry().width, g.geometry().width);
	EXPECT_DOUBLE_EQ(h.geometry().origin_x_m, g.geometry().origin_x_m);
	EXPECT_EQ(h.insertionOptions.drop_off_threshold, 2);
	EXPECT_EQ(h.frames(), 2);
	EXPECT_EQ(h.dropOffCellCount(), g.dropOffCellCount());
	EXPECT_EQ(h.countAt(0.0, -0.1), g.countAt(0.0, -0.1));
	EXPECT_EQ(h.countAt(-2.7, 0.1), 2);
}

/** A fresh folder under the system temp dir, removed afterwards. */
class CMotionDropOffGridFiles : public ::testing::Test
{
   protected:
	void SetUp() override
	{
		dir_ = std::filesystem::temp_directory_path() / ("lsm_test_motion_grid_" + std::to_string(::getpid()));
		std::filesystem::remove_all(dir_);
	}
	void TearDown() override { std::filesystem::remove_all(dir_); }
	std::string path(const std::string& rel) const { return (dir_ / rel).string(); }
	std::filesystem::path dir_;
};

TEST_F(CMotionDropOffGridFiles, WritesPngCountsAndYaml)
{
	CMotionDropOffGrid g(0.1, 0, 1, 0, 0.5);  // 10 x 5 cells
	g.insertionOptions.drop_off_threshold = 2;
	for (int i = 0; i < 2; ++i) g.insertEdges({seg(0.05, 0.45, 0.35, 0.45)});  // top row, cells 0..3: drop-off
	g.insertEdges({seg(0.95, 0.05, 0.95, 0.05)});	 // bottom-right cell: count 1
	g.writeFiles(path("md"));
	const cv::Mat colour = cv::imread(path("md/motion_grid.png"), cv::IMREAD_COLOR);
	const cv::Mat counts = cv::imread(path("md/motion_counts.png"), cv::IMREAD_UNCHANGED);
	ASSERT_EQ(colour.rows, g.geometry().height);
	ASSERT_EQ(colour.cols, g.geometry().width);
	ASSERT_EQ(counts.type(), CV_16UC1);
	EXPECT_EQ(counts.at<uint16_t>(0, 2), 2);  // north up: row 0 = the top row (y in [0.4, 0.5))
	EXPECT_EQ(counts.at<uint16_t>(colour.rows - 1, 9), 1);
	EXPECT_EQ(colour.at<cv::Vec3b>(0, 2), cv::Vec3b(0, 0, 220));  // red: drop-off
	EXPECT_EQ(colour.at<cv::Vec3b>(2, 2), cv::Vec3b(200, 200, 200));  // grey: nothing
	EXPECT_NE(readTextFile(path("md/motion_grid.yaml")).find("drop_off_cells: 4"), std::string::npos);
	mrpt::opengl::CSetOfObjects scene;
	g.getVisualizationInto(scene);
	EXPECT_EQ(scene.size(), 1u);
}

TEST(CMotionDropOffGrid, CreatedFromIniInsideACMultiMetricMap)
{
	mrpt::config::CConfigFileMemory cfg(R"(
[MetricMaps]
motionDropOffGrid_count = 1
[MetricMaps_motionDropOffGrid_00_creationOpts]
resolution_m = 0.1
min_x = -2
max_x = 2
min_y = -1
max_y = 1
[MetricMaps_motionDropOffGrid_00_insertOpts]
drop_off_threshold = 5
increment = 2
)");
	mrpt::maps::TSetOfMetricMapInitializers init;
	init.loadFromConfigFile(cfg, "MetricMaps");
	mrpt::maps::CMultiMetricMap mm(init);
	ASSERT_EQ(mm.maps.size(), 1u);
	const auto m = mm.mapByClass<CMotionDropOffGrid>();
	ASSERT_TRUE(m);
	EXPECT_EQ(m->geometry().width, 40);
	EXPECT_EQ(m->geometry().height, 20);
	EXPECT_EQ(m->insertionOptions.drop_off_threshold, 5);
	EXPECT_EQ(m->insertionOptions.increment, 2);

	mrpt::config::CConfigFileMemory bad("[MetricMaps]\nmotionDropOffGrid_count = 1\n[MetricMaps_motionDropOffGrid_00_insertOpts]\ntreshold = 5\n");
	mrpt::maps::TSetOfMetricMapInitializers init2;
	try
	{
		init2.loadFromConfigFile(bad, "MetricMaps");
		FAIL() << "expected an error";
	}
	catch (const std::exception& e)
	{
		EXPECT_NE(std::string(e.what()).find("MetricMaps_motionDropOffGrid_00_insertOpts"), std::string::npos) << e.what();
		EXPECT_NE(std::string(e.what()).find("treshold"), std::string::npos) << e.what();
	}
}
}  // namespace lsm
