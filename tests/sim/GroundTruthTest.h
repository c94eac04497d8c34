#pragma once
/** @file GroundTruthTest.h  Fixture for the ground-truth tests: a hand-built scene on a 6 x 4 m extent
 * ([-1, -2] .. [5, 2], 5 cm cells, 120 x 80), labelled from a robot start at (0, 0). */
#include <memory>

#include "SimTestScenes.h"
#include "lsm/sim/GroundTruth.h"

namespace lsm::sim::test
{
class GroundTruthTest : public SceneFileTest
{
   protected:
	/** The shipped [ground_truth] section with the thresholds these hand computations assume
	 * pinned in memory (so tuning config/sim.ini does not silently change the expectations). */
	static GroundTruthParams params()
	{
		GroundTruthParams p = shippedParameters().ground_truth;
		p.cell_size_m = 0.05;
		p.robot_height_m = 1.4;
		p.clearance_margin_m = 0.1;
		p.max_step_m = 0.03;
		p.max_slope_deg = 10;
		p.obstacle_min_height_m = 0.10;
		p.drop_min_m = 0.10;
		return p;
	}
	/** Loads the scene made of `objects` and builds its ground truth (labels from `start`). */
	const GroundTruthBuilder& build(const std::string& objects, const GroundTruthParams& p = params(),
									const mrpt::poses::CPose2D& start = mrpt::poses::CPose2D(0, 0, 0))
	{
		prepare(objects, p);
		gt_->computeLabels(start);
		return *gt_;
	}
	/** Loads the scene and creates the builder without computing labels. */
	GroundTruthBuilder& prepare(const std::string& objects, const GroundTruthParams& p = params())
	{
		scene_ = std::make_unique<Scene>(load(sceneText(objects)));
		index_ = std::make_unique<SceneIndex>(*scene_);
		gt_ = std::make_unique<GroundTruthBuilder>(*index_, p, scene_->extent);
		return *gt_;
	}
	Label at(double x, double y) const { return gt_->map().labelAtPoint(x, y); }
	size_t cellAt(double x, double y) const
	{
		const auto c = gt_->map().geom.cellOf(x, y);
		EXPECT_TRUE(c.has_value()) << x << ", " << y;
		return c ? gt_->map().geom.linear(c->ix, c->iy) : 0;
	}
	float slopeAt(double x, double y) const { return gt_->map().slope_deg[cellAt(x, y)]; }
	float heightAt(double x, double y) const { return gt_->map().height_m[cellAt(x, y)]; }
	size_t count(Label l) const
	{
		size_t n = 0;
		for (uint8_t v : gt_->map().labels) n += v == code(l);
		return n;
	}
	/** Every cell whose centre lies in [x0, x1] x [y0, y1] has label `l`. */
	void expectRegion(double x0, double y0, double x1, double y1, Label l) const
	{
		const auto& g = gt_->map().geom;
		for (int iy = 0; iy < g.height; ++iy)
			for (int ix = 0; ix < g.width; ++ix)
			{
				const double x = g.centreX(ix), y = g.centreY(iy);
				if (x < x0 || x > x1 || y < y0 || y > y1) continue;
				EXPECT_EQ(labelName(gt_->map().labelAt(ix, iy)), std::string(labelName(l))) << "cell centre (" << x << ", " << y << ")";
			}
	}

	std::unique_ptr<Scene> scene_;
	std::unique_ptr<SceneIndex> index_;
	std::unique_ptr<GroundTruthBuilder> gt_;
};

/** The flat floor every label scene stands on. */
inline const char* kFloor = "  - {type: ground, rect: [-1, -2, 5, 2], height: 0}\n";

}  // namespace lsm::sim::test
