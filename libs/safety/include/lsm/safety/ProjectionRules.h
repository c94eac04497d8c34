#pragma once
/** @file ProjectionRules.h
 * The 2008 paper's safety map from stereo (§VI, "Information from Stereo"): the occupied cells of
 * a 3D grid are projected onto its (x, y) columns, and each column gets a label from the heights
 * of its occupied cells (cell centres, relative to the robot's ground height z_ground):
 *
 * | band | height h of a cell centre |
 * |---|---|
 * | above | h > above_ground_min_m (0.10 m) |
 * | ground | below_ground_max_m <= h <= above_ground_min_m |
 * | below | h < below_ground_max_m (-0.10 m) |
 * | ignored | h > ignore_above_m (1.5 m = robot height 1.4 + margin 0.1: overhangs the robot passes under) |
 *
 * With a, g, b the counted cells of each band and n = a + g + b, the rules in order:
 *  1. n = 0 -> UNKNOWN (paper iv);
 *  2. a = n -> ABOVE_GROUND (paper i: all cells above ground);
 *  3. min_above_cells > 0 and a >= min_above_cells -> ABOVE_GROUND (off by default; an option for
 *     overhangs such as a table top over visible floor, which the paper's majority misses);
 *  4. g > majority_fraction * n -> GROUND (paper ii: "most", a strict majority by default);
 *  5. b > majority_fraction * n -> BELOW_GROUND (paper iii);
 *  6. no band has the majority (ties included): ABOVE_GROUND if a > 0 (something rises out of the
 *     ground band, e.g. the foot of a wall), else BELOW_GROUND (ground and lower cells split evenly:
 *     the surface is not clearly at ground level). Ties go to the unsafe label.
 * The same rules serve the two SS evidence grids (a cell counts once if it is occupied in either)
 * and the CS log-odds voxel map ("a similar process is followed for the 3D point cloud"). With the
 * paper's rules DROP_OFF_EDGE is never produced here (it comes from the motion grid). An option
 * beyond the paper (drop_edge_search_m > 0), the edge rule of the 2009 analysis and of the
 * simulator's ground truth:
 *  7. a GROUND column whose first labelled column in one of the 4 directions, across at most
 *     drop_edge_search_m of UNKNOWN columns (the strip a lip hides), is BELOW_GROUND -> DROP_OFF_EDGE.
 * Stateless apart from its parameters; thread-compatible.
 */
#include <mrpt/config/CLoadableOptions.h>

#include <string>
#include <vector>

#include "lsm/core/SafetyMapFiles.h"

namespace lsm
{
class CEvidenceVoxelMap;
class CLogOddsVoxelMap;
struct VoxelGridGeometry;
}  // namespace lsm

namespace lsm::safety
{
/** Counted occupied cells of one column per height band. */
struct ColumnBands
{
	int above = 0, ground = 0, below = 0;
	int total() const { return above + ground + below; }
};

class ProjectionRules
{
   public:
	/** [safety_ss] in the .ini files. */
	struct Parameters : mrpt::config::CLoadableOptions
	{
		double above_ground_min_m = 0.10;  //!< cells above this height are "above ground" [m]
		double below_ground_max_m = -0.10;	//!< cells below this height are "below ground" [m], < above_ground_min_m
		double ignore_above_m = 1.5;  //!< cells higher than this are not counted (robot height + margin) [m]
		double majority_fraction = 0.5;	 //!< "most": a band needs more than this fraction of the counted cells, [0.5, 1)
		int min_above_cells = 0;  //!< > 0: this many above-band cells make a column ABOVE_GROUND (0 = the paper's rules)
		double drop_edge_search_m = 0.0;  //!< > 0: rule 7, GROUND beside BELOW_GROUND -> DROP_OFF_EDGE (0 = the paper's rules) [m]

		void loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section) override;
		void saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const override;
	} params;

	/** Rule 7 on a labelled map (no-op when drop_edge_search_m is 0). */
	void markDropEdges(SafetyMapData& m) const;
	/** The label of a column from its band counts (rules 1-6 above). */
	Label classify(const ColumnBands& c) const;
	/** Band counts of cells at heights `z_m` (map frame) for ground at `z_ground_m`. */
	ColumnBands bands(const std::vector<double>& z_m, double z_ground_m = 0.0) const;

	/** @name Safety maps over the grid's window (same cells in x, y; labels, and height_m = the highest
	 * counted occupied cell centre, NaN where none). @{ */
	/** From the two SS evidence grids (a cell occupied in either counts once). */
	SafetyMapData project(const CEvidenceVoxelMap& grids, double z_ground_m = 0.0) const;
	/** From the CS log-odds voxel map's occupied voxels. */
	SafetyMapData project(const CLogOddsVoxelMap& voxels, double z_ground_m = 0.0) const;
	/** @} */

   private:
	template <typename IsOccupied>
	SafetyMapData projectGrid(const VoxelGridGeometry& g, double z_ground_m, IsOccupied occ) const;
};

}  // namespace lsm::safety
