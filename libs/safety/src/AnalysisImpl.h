#pragma once
// Private: the working state of one SafetyAnalyzer::analyze() call, one method per step.
#include <map>
#include <vector>

#include "lsm/safety/SafetyAnalyzer.h"

namespace lsm::safety::detail
{
class Analysis
{
   public:
	Analysis(const ColumnSurfaces& cols, const SafetyAnalyzer::Parameters& p);
	SafetyAnalysis run(double robot_x, double robot_y, double z_ground, const ReachMemory* memory = nullptr);

   private:
	void chooseSurfaces();
	void segment();
	void localSlopes(std::vector<float>& slope) const;
	void splitBySlope(const std::vector<float>& slope);
	void mergeSmallRegions();
	void fitPlanes();
	void markBlurredSteps();
	void markNonPlanarRegions();
	void buildAdjacency();
	void reachability(double rx, double ry, double z_ground, const ReachMemory* memory);
	std::vector<int> memorySeeds(const ReachMemory& memory) const;
	void referenceHeights(double z_ground);
	void label();
	void dropEdges();
	void absorbGroundSpecks();
	void lowerBlurNearBelow();
	void removeSmallPatches(Label l, int min_cells);
	template <typename F>
	void forEachPatch(Label l, F&& f);
	int relabelComponents(const std::vector<int>& key, bool bound_level = false);
	/** Whether cell c belongs to a reachable region. */
	bool reached(size_t c) const { return region_[c] >= 0 && regions_[region_[c]].reachable; }
	/** Whether cell c is level ground cut off from the robot (GROUND, unreachable) lower than its
	 * reference by more than a step (after label()). */
	bool cutOffLower(size_t c) const
	{
		return out_.map.labels[c] == code(Label::Ground) && !reached(c) && static_cast<double>(out_.map.height_m[c]) - ref_[c] < -p_.max_step_m;
	}

	const ColumnSurfaces& cols_;
	const SafetyAnalyzer::Parameters& p_;
	const GridGeometry& g_;
	std::vector<float> h_;	//!< chosen (lowest traversable) surface height per cell, NaN = none
	std::vector<int> region_;  //!< region per cell, -1 = none
	std::vector<Region> regions_;
	std::vector<char> direct_;	//!< per region: reached from the robot's start region (not from memory seeds)
	struct Boundary
	{
		std::vector<float> cell_steps;	//!< |h| differences of the cell pairs along the boundary
		std::vector<float> plane_steps;	 //!< differences of the two regions' planes at those pairs
	};
	std::map<std::pair<int, int>, Boundary> boundaries_;  //!< region pair -> its boundary
	std::vector<float> ref_;  //!< reference (nearest reachable) height per cell
	SafetyAnalysis out_;
};

}  // namespace lsm::safety::detail
