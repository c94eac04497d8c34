// Ground truth beyond the labels: camera visibility from hand-made point images, drop-off instances
// and their JSON file.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "GroundTruthTest.h"

namespace lsm::sim
{
namespace
{
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

/** A CV_32FC3 points image from map-frame points, one row. */
cv::Mat pointsImage(const std::vector<cv::Vec3f>& pts)
{
	cv::Mat m(1, static_cast<int>(pts.size()), CV_32FC3);
	for (size_t i = 0; i < pts.size(); ++i) m.at<cv::Vec3f>(0, static_cast<int>(i)) = pts[i];
	return m;
}
}  // namespace

class GroundTruthViews : public test::GroundTruthTest
{
   protected:
	bool visible(double x, double y) const { return gt_->map().visible[cellAt(x, y)] != 0; }
	int firstFrame(double x, double y) const { return gt_->map().first_frame[cellAt(x, y)]; }
	size_t visibleCount() const
	{
		size_t n = 0;
		for (uint8_t v : gt_->map().visible) n += v;
		return n;
	}
};

TEST_F(GroundTruthViews, AddViewMarksExactlyTheSeenCellsAndTheirFirstFrame)
{
	GroundTruthParams p = params();
	p.visible_range_m = 3.0;
	build(std::string(test::kFloor) + "  - {type: box, center: [2.5, 0.5], size: [1, 1, 1]}\n", p);
	const Eigen::Vector3d cam(0, 0, 1.2);
	gt_->addView(pointsImage({
					 {0.025f, 0.025f, 0.0f},	// 1.2 m away
					 {1.025f, 0.525f, 0.0f},	// 1.66 m
					 {kNaN, kNaN, kNaN},		// sky
					 {4.025f, 1.025f, 0.0f},	// 4.3 m: beyond visible_range_m
					 {0.5f, -2.5f, 0.0f},		// 2.8 m but outside the extent
					 {2.0f, 0.525f, 0.5f},		// on the box's west face (x = 2), seen from the west
				 }),
				 cam, 0);
	EXPECT_EQ(visibleCount(), 3u);
	EXPECT_TRUE(visible(0.025, 0.025));
	EXPECT_TRUE(visible(1.025, 0.525));
	EXPECT_FALSE(visible(4.025, 1.025));
	// A face point on a cell boundary counts for the cell of the solid behind it (east of x = 2).
	EXPECT_TRUE(visible(2.025, 0.525));
	EXPECT_FALSE(visible(1.975, 0.525));
	EXPECT_EQ(firstFrame(0.025, 0.025), 0);
	EXPECT_EQ(firstFrame(1.025, 0.525), 0);
	EXPECT_EQ(firstFrame(4.025, 1.025), -1);

	// Frame 3 sees one old cell again and one new one; the old one keeps frame 0.
	gt_->addView(pointsImage({{0.025f, 0.025f, 0.0f}, {-0.475f, 1.025f, 0.0f}}), cam, 3);
	EXPECT_EQ(visibleCount(), 4u);
	EXPECT_EQ(firstFrame(0.025, 0.025), 0);
	EXPECT_EQ(firstFrame(-0.475, 1.025), 3);
	EXPECT_EQ(gt_->map().frames, 4);

	// Seen from the east, the box's east face (x = 3) counts for the cell west of x = 3.
	gt_->addView(pointsImage({{3.0f, 0.525f, 0.5f}}), Eigen::Vector3d(4.5, 0.5, 1.2), 5);
	EXPECT_TRUE(visible(2.975, 0.525));
	EXPECT_FALSE(visible(3.025, 0.525));
	EXPECT_EQ(firstFrame(2.975, 0.525), 5);
	EXPECT_EQ(visibleCount(), 5u);
	EXPECT_EQ(gt_->map().frames, 6);
}

TEST_F(GroundTruthViews, StraightStepGivesOneDropOffWithItsHeight)
{
	// The floor ends at x = 2; beyond it the ground is 0.25 m lower. The lip: x in [1.95, 2], y in [-2, 2].
	build("  - {type: ground, rect: [-1, -2, 2, 2], height: 0}\n  - {type: ground, rect: [2, -2, 5, 2], height: -0.25}\n");
	const auto d = gt_->dropOffs();
	ASSERT_EQ(d.size(), 1u);
	EXPECT_EQ(d[0].id, 1);
	EXPECT_NEAR(d[0].height_m, 0.25, 1e-6);
	EXPECT_EQ(d[0].cells, 80);
	EXPECT_NEAR(d[0].length_m, 4.0, 1e-9);	// 80 cells of 5 cm
	ASSERT_GE(d[0].polyline.size(), 2u);
	double ylo = 1e9, yhi = -1e9;
	for (const auto& v : d[0].polyline)
	{
		EXPECT_NEAR(v.x(), 1.975, 1e-9);  // the lip cells' centres
		ylo = std::min(ylo, v.y()), yhi = std::max(yhi, v.y());
	}
	EXPECT_LT(ylo, -1.7);
	EXPECT_GT(yhi, 1.7);
}

TEST_F(GroundTruthViews, TwoSeparateStepsAreTwoInstances)
{
	// A step 0.3 m down east of x = 4: one instance. Adding a trench 0.15 m deep at x in [1, 2],
	// y in [0, 2], far from the step, gives a second one (its U-shaped lip is 8-connected).
	build(R"(  - {type: ground, rect: [-1, -2, 4, 2], height: 0}
  - {type: ground, rect: [4, -2, 5, 2], height: -0.3}
)");
	ASSERT_EQ(gt_->dropOffs().size(), 1u);
	build(R"(  - {type: ground, rect: [-1, -2, 4, 0], height: 0}
  - {type: ground, rect: [-1, 0, 1, 2], height: 0}
  - {type: ground, rect: [2, 0, 4, 2], height: 0}
  - {type: ground, rect: [1, 0, 2, 2], height: -0.15}
  - {type: ground, rect: [4, -2, 5, 2], height: -0.3}
)");
	auto d = gt_->dropOffs();
	ASSERT_EQ(d.size(), 2u);
	std::sort(d.begin(), d.end(), [](const auto& a, const auto& b) { return a.height_m < b.height_m; });
	EXPECT_NEAR(d[0].height_m, 0.15, 1e-6);
	EXPECT_NEAR(d[1].height_m, 0.3, 1e-6);
}

TEST_F(GroundTruthViews, DropOffsJsonRoundTrip)
{
	build("  - {type: ground, rect: [-1, -2, 2, 2], height: 0}\n  - {type: ground, rect: [2, -2, 5, 2], height: -0.25}\n");
	const auto d = gt_->dropOffs();
	const std::string f = path("dropoffs.json");
	writeDropOffs(f, d);
	const auto r = readDropOffs(f);
	ASSERT_EQ(r.size(), d.size());
	EXPECT_EQ(r[0].id, d[0].id);
	EXPECT_DOUBLE_EQ(r[0].height_m, d[0].height_m);
	EXPECT_DOUBLE_EQ(r[0].length_m, d[0].length_m);
	EXPECT_EQ(r[0].cells, d[0].cells);
	ASSERT_EQ(r[0].polyline.size(), d[0].polyline.size());
	for (size_t i = 0; i < r[0].polyline.size(); ++i) EXPECT_LT((r[0].polyline[i] - d[0].polyline[i]).norm(), 1e-3);	// mm rounding
	const std::string bad = writeText("bad.json", "{\"dropoffs\": [{\"id\": 1}]}");
	try
	{
		readDropOffs(bad);
		FAIL() << "expected an exception";
	}
	catch (const std::runtime_error& e)
	{
		EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
	}
}
}  // namespace lsm::sim
