#pragma once
/** @file ReachMemory.h
 * The run's memory of reachability (SafetyAnalyzer::Parameters::prior_seed_fraction).
 *
 * The 2009 analysis decides reachability inside the local window only: when the connection that
 * made a surface reachable (a curb cut, a ramp) leaves the window, the surface beyond it turns
 * BELOW_GROUND although the robot could drive there. This grid keeps, per 2D cell, a count of the
 * analysis' verdicts (+1 reached from the robot's start region, -1 observed and not reached,
 * clamped to +-max_count) and the surface height of the last direct reach, over everything the run
 * observed. Cells reached only through the memory itself are not recorded, so the memory cannot
 * feed on its own verdicts. Thread-safety: none.
 */
#include <cstdint>
#include <vector>

#include "lsm/core/GridGeometry.h"

namespace lsm::safety
{
struct SafetyAnalysis;

class ReachMemory
{
   public:
	explicit ReachMemory(int max_count = 10) : max_(max_count) {}
	/** Records one analysis' verdicts (SafetyAnalysis::reachable) over its window. */
	void record(const SafetyAnalysis& a);
	/** Verdict count at a point (0 outside or never observed). */
	int countAt(double x, double y) const { return at(x, y).count; }
	/** Surface height of the last direct reach at a point, NaN if none. */
	float heightAt(double x, double y) const { return at(x, y).height_m; }
	struct Cell
	{
		int count = 0;
		float height_m = 0;
	};
	/** Both at once (one lookup). */
	Cell at(double x, double y) const;
	const GridGeometry& geom() const { return g_; }
	bool empty() const { return count_.empty(); }

   private:
	int max_;
	GridGeometry g_;
	std::vector<int8_t> count_;
	std::vector<float> height_;
};
}  // namespace lsm::safety
