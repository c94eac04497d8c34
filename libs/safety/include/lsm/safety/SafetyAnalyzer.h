#pragma once
/** @file SafetyAnalyzer.h
 * The 2009 paper's safety analysis of a 3D model (Murarka & Kuipers, IROS 2009, §C-D):
 *  1. columns of occupied voxels -> surfaces (ColumnSurfaces);
 *  2. segmentation into regions of equal height: connected components of traversable surfaces
 *     joined through height steps <= max_step_m, split by local slope into level, incline and
 *     steep parts; a plane fitted to each region by linear least squares;
 *  3. reachability from the robot's region: regions join across steps <= max_step_m (also across
 *     small unobserved gaps) when their plane's slope is traversable;
 *  4. labels by the same rules as the simulator's ground truth (README "Ground-truth labels"):
 *     reachable -> GROUND (slope = its plane's), solid 0.10 m above the neighbouring reachable
 *     surface up to robot height -> ABOVE_GROUND, lower -> BELOW_GROUND, reachable cells along a
 *     drop (including a drop seen across the unobserved strip an occluding lip leaves) ->
 *     DROP_OFF_EDGE, no evidence -> UNKNOWN; isolated hazard patches smaller than
 *     min_below_cells / min_above_cells are stereo noise and become UNKNOWN.
 * Stateless apart from its parameters; thread-compatible.
 */
#include <mrpt/config/CLoadableOptions.h>

#include <string>
#include <vector>

#include "lsm/core/SafetyMapFiles.h"
#include "lsm/safety/ColumnSurfaces.h"

namespace lsm
{
class CLogOddsVoxelMap;
class CEvidenceVoxelMap;
}

namespace lsm::safety
{
class ReachMemory;

struct Region
{
	int id = 0;
	int cells = 0;
	double a = 0, b = 0, c = 0;	 //!< plane z = a x + b y + c (least squares)
	double slope_deg = 0;
	double rms_m = 0;  //!< residual of the fit
	bool traversable = false;
	bool reachable = false;
	/** An incline whose connected run of incline cells is shorter than min_incline_length_m along
	 * its gradient and rises more than max_step_m, or a region failing the span tests
	 * (incline_excess_m, level_excess_m): a step that stereo blurred into a slope; not traversable
	 * (but it may be the robot's start region), and labelled by its cells' heights (not as a steep
	 * obstacle). */
	bool blurred_step = false;
};

struct SafetyAnalysis
{
	SafetyMapData map;	//!< labels, height, slope over the voxel window
	std::vector<Region> regions;
	int start_regions = 0;	//!< regions the robot stands on / starts from
	/** Per window cell, the reachability verdict: one of the codes below. */
	std::vector<uint8_t> reachable;
	static constexpr uint8_t kNotReached = 0;  //!< observed, in no reachable region
	static constexpr uint8_t kReached = 1;	//!< in a region reached from the robot's start region
	static constexpr uint8_t kReachedFromMemory = 2;  //!< reached only from ReachMemory's seeds
	static constexpr uint8_t kUnobserved = 255;
};

class SafetyAnalyzer
{
   public:
	struct Parameters : mrpt::config::CLoadableOptions
	{
		double robot_height_m = 1.4;
		double clearance_margin_m = 0.1;
		double max_step_m = 0.03;  //!< traversable height step [m]
		double segment_step_m = 0.04;  //!< neighbours closer in height join one region (stereo noise) [m]
		double plane_step_tolerance_m = 0.02;  //!< two regions' planes may differ by max_step_m + this at their boundary [m]
		double max_slope_deg = 10.0;  //!< traversable incline [deg]
		double slope_tolerance_deg = 1.5;  //!< a fitted slope may exceed max_slope_deg by this (noise) [deg]
		double level_slope_deg = 3.0;  //!< below this a surface is level ground
		double min_incline_length_m = 0.8;  //!< shorter runs of incline cells rising > max_step_m are blurred steps (0 = off) [m]
		/** An incline region (at least min_propagate_cells) whose cells' height range (5th-95th
		 * percentile) exceeds its plane's rise over their extent along the gradient by more than
		 * this is a blurred step, not a ramp (0 = off) [m]. */
		double incline_excess_m = 0.0;
		double level_excess_m = 0.0;  //!< the same test for level regions (fitted slope below level_slope_deg) (0 = off) [m]
		double obstacle_min_height_m = 0.10;
		double drop_min_m = 0.10;
		double drop_search_m = 0.6;	 //!< look this far across unobserved cells for a lower surface [m]
		double ref_radius_m = 0.4;  //!< unreachable cells compare with the highest reachable surface this close [m]
		double gap_bridge_m = 0.15;	 //!< regions this close (across unobserved cells) are neighbours [m]
		int min_region_cells = 6;  //!< smaller regions do not become ground on their own
		int min_propagate_cells = 25;  //!< smaller regions are reached but do not pass reachability on
		int min_below_cells = 12;  //!< smaller BELOW_GROUND patches are noise (stereo outliers beyond the floor) -> UNKNOWN
		int max_ground_speck_cells = 0;	 //!< GROUND patches of at most this many cells whose surroundings are mostly one hazard take it (0 = off)
		int min_above_cells = 3;  //!< smaller ABOVE_GROUND patches are noise -> UNKNOWN
		/** Unreachable cells lower than their reference by more than max_step_m but by less than
		 * drop_min_m are level ground cut off from the robot (GROUND). Beyond a drop's lip stereo
		 * blurs the lower side up towards the upper level, and such cells form a strip between the
		 * lip and the lower side's BELOW_GROUND: those within this distance of a BELOW_GROUND cell,
		 * counted in 8-connected steps over cut-off lower and unobserved cells, become BELOW_GROUND
		 * [m] (0 = off). */
		double lower_blur_m = 0.0;
		int slope_window_cells = 4;	 //!< half-size of the local slope window [cells] (9 x 9 cells: stereo height noise)
		double start_radius_m = 3.0;  //!< reachability starts from the region with the most cells within this radius at the robot's height
		/** With the run's ReachMemory given to analyze(): a region also starts reachability when,
		 * of its cells the memory has a verdict for, at least this fraction (and at least
		 * min_propagate_cells) were reached more often than not, at its height (within
		 * max_step_m). The path that made a surface reachable may have left the window; 0 = off
		 * (the 2009 paper). */
		double prior_seed_fraction = 0.0;

		void loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section) override;
		void saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const override;
	} params;

	/** Step 1: the surfaces of every column of the map's occupied voxels. */
	static ColumnSurfaces extractColumns(const CLogOddsVoxelMap& map);
	/** Step 1 on the two evidence grids of segmentation stereo: a cell occupied in either grid is
	 * matter (runs as above). A run's top height is the horizontal-evidence-weighted mean of the
	 * centres of its top cell and the cells just below and above it, clamped to the top cell (a
	 * plane on a cell boundary, split between two cells, gets the boundary's height); a top cell
	 * with vertical evidence only gets its centre; x, y are the cell centre. */
	static ColumnSurfaces extractColumns(const CEvidenceVoxelMap& map);
	/** Height span of a region's cells (5th-95th percentile of `heights`) minus the rise of its
	 * plane (tan(slope) times the 5th-95th percentile extent of `along`, the cells' positions
	 * along the gradient, plus one cell): incline_excess_m's test. Sorts both vectors. */
	static double inclineSpanExcess(std::vector<float>& heights, std::vector<float>& along, double slope_deg, double cell_m);
	/** Steps 2-4 for a robot standing at (x, y) on ground at height z_ground. */
	SafetyAnalysis analyze(const ColumnSurfaces& cols, double robot_x, double robot_y, double z_ground = 0.0) const;
	/** The same, with the run's reachability memory (prior_seed_fraction; nullptr = none). */
	SafetyAnalysis analyze(const ColumnSurfaces& cols, double robot_x, double robot_y, double z_ground, const ReachMemory* memory) const;
};

}  // namespace lsm::safety
