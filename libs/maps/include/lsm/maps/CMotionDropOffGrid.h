#pragma once
/** @file CMotionDropOffGrid.h
 * The 2008 paper's 2D motion drop-off grid (§V, "Noise removal"): the occluding edges that the
 * motion cue (lsm::motion::MotionDropOffDetector) finds in each frame, projected on the ground plane
 * z = 0, are accumulated here; every cell an edge passes through is incremented by `increment`,
 * once per edge per frame; cells whose count reaches `drop_off_threshold` are potential drop-offs.
 *
 * Stores one uint16 count per cell (saturating) on a GridGeometry (lsm/core/GridGeometry.h) that
 * grows, in whole cells, to cover every edge inserted, so a whole route's drop-offs can be scored.
 * Accepts no observations (insertObservation returns false): edges come through insertEdges().
 * Thread-safety: none.
 */
#include <mrpt/maps/CMetricMap.h>
#include <mrpt/math/TSegment2D.h>

#include <cstdint>
#include <string>
#include <vector>

#include "lsm/core/GridGeometry.h"
#include "lsm/core/SafetyMapFiles.h"

namespace lsm
{
/** The cells a segment passes through (exact grid traversal, Amanatides & Woo), in order from
 * (x0, y0); cells outside `g` are left out. A segment along a cell border takes the cells above /
 * right of it (the floor convention of GridGeometry::cellOf). */
std::vector<CellIndex> cellsOnSegment(const GridGeometry& g, double x0, double y0, double x1, double y1);

class CMotionDropOffGrid : public mrpt::maps::CMetricMap
{
	DEFINE_SERIALIZABLE(CMotionDropOffGrid, lsm)
   public:
	/** Accumulation options ([<prefix>_insertOpts] in a CMultiMetricMap .ini). */
	struct TInsertionOptions : public mrpt::config::CLoadableOptions
	{
		int increment = 1;	//!< added to each cell an edge passes through, [1, 1000]
		int drop_off_threshold = 3;	 //!< a cell with count >= this is a potential drop-off, [1, 65535]
		double max_edge_length_m = 30.0;  //!< longer (or non-finite) ground segments are ignored [m], > 0

		void loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section) override;
		void saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const override;
	} insertionOptions;

	/** A grid of `resolution_m` cells covering [min_x, max_x] x [min_y, max_y] at first. */
	explicit CMotionDropOffGrid(double resolution_m = 0.05, double min_x = -5, double max_x = 5, double min_y = -5, double max_y = 5);

	/** @name Data @{ */
	const GridGeometry& geometry() const { return geom_; }
	uint16_t count(int ix, int iy) const { return counts_[geom_.linear(ix, iy)]; }
	/** Count of the cell holding (x, y); 0 outside the grid. */
	uint16_t countAt(double x, double y) const;
	bool isDropOff(int ix, int iy) const { return count(ix, iy) >= insertionOptions.drop_off_threshold; }
	bool isDropOffAt(double x, double y) const { return countAt(x, y) >= insertionOptions.drop_off_threshold; }
	size_t dropOffCellCount() const;
	/** Number of insertEdges() calls (frames) so far. */
	int frames() const { return frames_; }
	/** @} */

	/** @name Updating @{ */
	/** One frame's occluding edges (map frame, z = 0): each increments each cell it passes through
	 * once; the grid grows to cover them. Returns the number of cell increments. */
	size_t insertEdges(const std::vector<mrpt::math::TSegment2D>& edges_map);
	/** Grows the grid (keeping contents and the cell lattice, with a 5 m margin) to cover the box. */
	void ensureCovers(double x0, double y0, double x1, double y1);
	/** @} */

	/** @name Output @{ */
	/** The drop-off cells as a label grid: DROP_OFF_EDGE there, UNKNOWN elsewhere (method "md"),
	 * for writeSafetyMap and the lsm evaluation. */
	SafetyMapData asLabelMap() const;
	/** Writes into `dir` (created if missing), atomically: motion_grid.png (colour, north up: light
	 * grey = no edge, yellow to orange = counts below the threshold, red = drop-off),
	 * motion_counts.png (16-bit counts, north up) and motion_grid.yaml (resolution, origin, threshold,
	 * frames, drop-off cell count). */
	void writeFiles(const std::string& dir) const;
	/** @} */

	bool isEmpty() const override;
	std::string asString() const override;
	/** Writes the files of writeFiles() into the folder `prefix`_motion_grid. */
	void saveMetricMapRepresentationToFile(const std::string& prefix) const override;
	/** A textured plane at z = 0.003 in the colours of motion_grid.png. */
	void getVisualizationInto(mrpt::opengl::CSetOfObjects& o) const override;

	MAP_DEFINITION_START(CMotionDropOffGrid)
	double resolution_m = 0.05, min_x = -5, max_x = 5, min_y = -5, max_y = 5;
	lsm::CMotionDropOffGrid::TInsertionOptions insertionOpts;
	MAP_DEFINITION_END(CMotionDropOffGrid)

   protected:
	void internal_clear() override;
	bool internal_insertObservation(const mrpt::obs::CObservation&, const std::optional<const mrpt::poses::CPose3D>&) override { return false; }
	double internal_computeObservationLikelihood(const mrpt::obs::CObservation&, const mrpt::poses::CPose3D&) const override { return 0.0; }

   private:
	GridGeometry geom_;
	std::vector<uint16_t> counts_;
	int frames_ = 0;
};

}  // namespace lsm
