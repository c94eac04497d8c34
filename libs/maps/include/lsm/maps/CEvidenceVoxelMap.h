#pragma once
/** @file CEvidenceVoxelMap.h
 * The 2008 paper's noise filter for segmentation stereo (§IV-B-2): two evidence voxel grids over
 * the same local window that follows the robot, one for the points of horizontal planes and one
 * for those of vertical planes (paper default 10 m x 10 m x 4 m of 5 cm cells, all zero at the
 * start).
 *
 * Stores: per grid and cell a float evidence and the frame that last touched it.
 * Insertion (insertFrame): one call = one frame; every cell of a grid that at least one of the
 * frame's points falls in gains `increment` once (many points of one plane in a cell count once),
 * clamped at `max_evidence`. Decay (optional, `decay_per_frame`): every cell loses that much
 * evidence per frame (never below 0), applied lazily when a cell is read or touched, so a frame
 * costs only its points. A cell is occupied when its evidence is above `occupied_threshold`.
 * Point kinds (uint8 per point): 1 = horizontal plane, 2 = vertical plane, anything else
 * ("general", e.g. correlation-stereo points) goes by `general_points`: both (default) | horizontal
 * | vertical | ignore. insertObservation takes a CObservationPointCloud as general points.
 * Output: per-grid occupied cells (isOccupied, forEachOccupied); the §VI projection is
 * lsm::safety::ProjectionRules.
 * Thread-safety: none; one writer, readers after insertion.
 */
#include <mrpt/maps/CMetricMap.h>
#include <mrpt/math/TPoint3D.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <vector>

#include "lsm/maps/CLogOddsVoxelMap.h"	// VoxelGridGeometry

namespace mrpt::maps
{
class CPointsMap;
}

namespace lsm
{
/** Which of the two evidence grids. */
enum class EvidenceGrid : uint8_t
{
	Horizontal = 0,
	Vertical = 1
};

/** Per-point kind codes of CEvidenceVoxelMap::insertFrame. */
constexpr uint8_t kPointGeneral = 0;
constexpr uint8_t kPointHorizontal = 1;
constexpr uint8_t kPointVertical = 2;

class CEvidenceVoxelMap : public mrpt::maps::CMetricMap
{
	DEFINE_SERIALIZABLE(CEvidenceVoxelMap, lsm)
   public:
	/** What general points (kind not 1 or 2) feed. */
	enum class GeneralPoints : uint8_t
	{
		Both = 0,
		Horizontal = 1,
		Vertical = 2,
		Ignore = 3
	};

	/** Evidence rules ([<prefix>_insertOpts] in a CMultiMetricMap .ini). */
	struct TInsertionOptions : public mrpt::config::CLoadableOptions
	{
		double increment = 1.0;	 //!< evidence a touched cell gains per frame, > 0
		double occupied_threshold = 2.0;  //!< occupied when evidence > this (default: 3 frames), >= 0
		double decay_per_frame = 0.0;  //!< evidence every cell loses per frame (0 = off: the paper's grid), >= 0
		double max_evidence = 20.0;	 //!< evidence is clamped here (bounds the fading time), > occupied_threshold
		GeneralPoints general_points = GeneralPoints::Both;	 //!< .ini: both | horizontal | vertical | ignore

		void loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section) override;
		void saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const override;
	} insertionOptions;

	/** Two local grids of size_x_m x size_y_m x size_z_m centred on (0,0) in x, y, from z_min_m. */
	CEvidenceVoxelMap(double size_x_m = 10.0, double size_y_m = 10.0, double size_z_m = 4.0, double z_min_m = -1.5, double resolution_m = 0.05);

	/** @name Data access @{ */
	const VoxelGridGeometry& geometry() const { return geom_; }
	/** Frames inserted since construction or clear(). */
	uint32_t frame() const { return frame_; }
	/** Evidence of a cell now (decay applied). */
	float evidence(EvidenceGrid g, int ix, int iy, int iz) const { return current(cells(g)[geom_.linear(ix, iy, iz)]); }
	bool isOccupied(EvidenceGrid g, int ix, int iy, int iz) const
	{
		const Cell& c = cells(g)[geom_.linear(ix, iy, iz)];
		return c.evidence > insertionOptions.occupied_threshold && current(c) > insertionOptions.occupied_threshold;
	}
	/** Occupied in either grid. */
	bool isOccupiedAny(int ix, int iy, int iz) const { return isOccupied(EvidenceGrid::Horizontal, ix, iy, iz) || isOccupied(EvidenceGrid::Vertical, ix, iy, iz); }
	/** Calls fn(ix, iy, iz) for every occupied cell of grid g, in index order. */
	void forEachOccupied(EvidenceGrid g, const std::function<void(int, int, int)>& fn) const;
	size_t countOccupied(EvidenceGrid g) const;
	/** Bytes used by the two grids. */
	size_t memoryBytes() const;
	/** @} */

	/** @name Updating @{ */
	/** Inserts one frame of points (map frame) with their kinds (empty = all general; else one per
	 * point, throws std::invalid_argument otherwise). Points outside the window or not finite are
	 * skipped. Returns the number of cell increments (at most one per cell and grid). */
	size_t insertFrame(const std::vector<mrpt::math::TPoint3Df>& points_map, const std::vector<uint8_t>& kinds);
	size_t insertFrame(const mrpt::maps::CPointsMap& points_map, const std::vector<uint8_t>& kinds);
	/** Moves the window so that (x, y) is at its centre, in whole cells, once (x, y) is at least
	 * `min_move_m` off centre along x or y (negative: a quarter window; as CLogOddsVoxelMap): cells
	 * that stay keep their evidence, new ones start at zero. Returns true if it moved. */
	bool recentre(double x, double y, double min_move_m = -1.0);
	/** @} */

	// CMetricMap interface
	bool isEmpty() const override;
	std::string asString() const override;
	/** Writes `<prefix>_evidence_cells.txt`: x y z (cell centre, m) grid (H|V) evidence per occupied cell. */
	void saveMetricMapRepresentationToFile(const std::string& prefix) const override;
	/** Occupied cells as two point clouds: horizontal blue, vertical orange. */
	void getVisualizationInto(mrpt::opengl::CSetOfObjects& o) const override;

	MAP_DEFINITION_START(CEvidenceVoxelMap)
	double size_x_m = 10.0, size_y_m = 10.0, size_z_m = 4.0, z_min_m = -1.5, resolution_m = 0.05;
	lsm::CEvidenceVoxelMap::TInsertionOptions insertionOpts;
	MAP_DEFINITION_END(CEvidenceVoxelMap)

   protected:
	void internal_clear() override;
	bool internal_insertObservation(const mrpt::obs::CObservation& obs, const std::optional<const mrpt::poses::CPose3D>& robotPose) override;
	double internal_computeObservationLikelihood(const mrpt::obs::CObservation& obs, const mrpt::poses::CPose3D& takenFrom) const override;

   private:
	struct Cell
	{
		float evidence = 0;
		uint32_t frame = 0;	 //!< frame of the last update (decay is counted from it)
	};
	const std::vector<Cell>& cells(EvidenceGrid g) const { return g == EvidenceGrid::Horizontal ? horizontal_ : vertical_; }
	/** Evidence now: the stored value less the decay since its last update, never below 0. */
	float current(const Cell& c) const
	{
		if (insertionOptions.decay_per_frame <= 0) return c.evidence;
		return std::max(0.0f, c.evidence - static_cast<float>(insertionOptions.decay_per_frame * (frame_ - c.frame)));
	}
	template <typename GetPoint>
	size_t insertPoints(size_t n, GetPoint get, const std::vector<uint8_t>& kinds);

	VoxelGridGeometry geom_;
	std::vector<Cell> horizontal_, vertical_;
	uint32_t frame_ = 0;
};

}  // namespace lsm
