#pragma once
/** @file CLogOddsVoxelMap.h
 * The 2009 paper's 3D model: a fixed-size local log-odds voxel grid that follows the robot.
 *
 * Stores: one int8 log-odds per voxel (MRPT's CLogOddsGridMapLUT<int8_t> scale, 1/16 per unit),
 * the precision-weighted mean of the points that hit each voxel (sub-voxel offsets; a point at
 * range r weighs (1 m / r)^4, as stereo depth variance grows with r^4), and per-frame stamps.
 * Insertion (insertPointCloud, or insertObservation of a CObservationPointCloud): for each 3D point
 * a ray from the sensor: a hit increment at the end voxel, a miss decrement along the ray, both
 * clamped; only one point per voxel per time step counts (the paper's decorrelation rule), and a
 * voxel is decremented at most once per time step and never in a step that hit it.
 * Output: occupied voxels (log-odds above the threshold) and the points associated with them.
 * Thread-safety: none; one writer, readers after insertion.
 */
#include <mrpt/maps/CMetricMap.h>
#include <mrpt/math/TPoint3D.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

namespace mrpt::maps
{
template <typename TCELL>
struct CLogOddsGridMapLUT;
}

namespace lsm
{
/** Index math of the local voxel grid; index (ix, iy, iz) -> ((iz * ny) + iy) * nx + ix. */
struct VoxelGridGeometry
{
	int nx = 200, ny = 200, nz = 80;
	double resolution_m = 0.05;
	double x0 = -5, y0 = -5, z0 = -1.5;	 //!< lower corner of voxel (0,0,0) [m], map frame

	size_t count() const { return static_cast<size_t>(nx) * ny * nz; }
	bool contains(int ix, int iy, int iz) const { return ix >= 0 && iy >= 0 && iz >= 0 && ix < nx && iy < ny && iz < nz; }
	size_t linear(int ix, int iy, int iz) const { return (static_cast<size_t>(iz) * ny + iy) * nx + ix; }
	int toIx(double x) const { return static_cast<int>(std::floor((x - x0) / resolution_m)); }
	int toIy(double y) const { return static_cast<int>(std::floor((y - y0) / resolution_m)); }
	int toIz(double z) const { return static_cast<int>(std::floor((z - z0) / resolution_m)); }
	double centreX(int ix) const { return x0 + (ix + 0.5) * resolution_m; }
	double centreY(int iy) const { return y0 + (iy + 0.5) * resolution_m; }
	double centreZ(int iz) const { return z0 + (iz + 0.5) * resolution_m; }
};

class CLogOddsVoxelMap : public mrpt::maps::CMetricMap
{
	DEFINE_SERIALIZABLE(CLogOddsVoxelMap, lsm)
   public:
	/** Sensor model and insertion options ([<prefix>_insertOpts] in a CMultiMetricMap .ini). */
	struct TInsertionOptions : public mrpt::config::CLoadableOptions
	{
		double hit_prob = 0.70;	 //!< P(occ | hit): log-odds increment at the end voxel, (0.5, 1)
		double miss_prob = 0.42;  //!< P(occ | ray passes): log-odds decrement along the ray, (0, 0.5)
		double clamp_min_prob = 0.12;  //!< lower clamp of a voxel's probability
		double clamp_max_prob = 0.97;  //!< upper clamp
		double occupied_prob = 0.80;  //!< voxels above this probability are occupied
		double max_range_m = 8.0;  //!< points farther from the sensor are ignored [m]
		/** Free space ends this far before each point: free_margin_m + free_margin_rel * range [m].
		 * Stereo depth error grows with range, and a ray that grazes the floor would otherwise
		 * clear the floor voxels just in front of its own end point. 0 + 0 = the plain rule. */
		double free_margin_m = 0.10;
		double free_margin_rel = 0.03;
		bool decorrelate = true;  //!< one point per voxel per time step (paper's rule)
		/** Per-step vote (0 = off, the plain rule: a voxel hit in a step is never missed in it).
		 * Otherwise a voxel that points end in gets the miss instead of the hit when the rays passing
		 * through it in this step carry more than vote_ratio times its own point count (a ray
		 * carries the point count of its end voxel). Stereo depth noise scatters a few points in
		 * front of every surface; with the plain rule each of them wins against the many rays
		 * through it, and walls grow towards the camera. */
		double vote_ratio = 0.0;
		/** Range-dependent hit (0 = off: every hit adds log-odds(hit_prob)). Otherwise a point
		 * farther than this adds log-odds(hit_prob) * (hit_range_ref_m / range)^2, at least one LUT
		 * step: the 2009 paper's "increment by the likelihood of the voxel producing the range
		 * point". Stereo depth error grows with range^2, so beyond the range where it exceeds about
		 * one voxel a far point is that much less likely to fall in the voxel of its surface; a
		 * surface seen from far needs proportionally more consistent views, and the smear of far
		 * views (a drop's blurred lip) no longer outvotes the misses of near, precise views. [m] */
		double hit_range_ref_m = 0.0;

		void loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section) override;
		void saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const override;
	} insertionOptions;

	/** A local grid of size_x_m x size_y_m x size_z_m centred on (0,0) in x, y, from z_min_m. */
	CLogOddsVoxelMap(double size_x_m = 10.0, double size_y_m = 10.0, double size_z_m = 4.0, double z_min_m = -1.5, double resolution_m = 0.05);

	/** @name Data access @{ */
	const VoxelGridGeometry& geometry() const { return geom_; }
	int8_t logOdds(int ix, int iy, int iz) const { return cells_[geom_.linear(ix, iy, iz)]; }
	float probability(int ix, int iy, int iz) const;
	/** Uses the thresholds of the last insertion (or construction / load). */
	bool isOccupied(int ix, int iy, int iz) const { return logOdds(ix, iy, iz) > occ_threshold_; }
	/** Mean point of the hits of a voxel (its centre if it was never hit). */
	mrpt::math::TPoint3Df voxelPoint(int ix, int iy, int iz) const;
	/** Accumulated weight of the points that hit the voxel (0 = never hit): a point at range
	 * r <= 1 m weighs 1, farther ones (1 m / r)^4. */
	float pointWeight(int ix, int iy, int iz) const { return weights_[geom_.linear(ix, iy, iz)]; }
	/** Marks the occupied voxels of every column in `words_per_column` = ceil(nz / 64) 64-bit words:
	 * voxel iz of column c = geometry().linear(ix, iy, 0) is bit iz % 64 of bits[(iz / 64) * nx * ny + c].
	 * Reads the grid once in memory order (z is the slowest index, so walking a column is a strided scan). */
	void occupiedColumnBits(std::vector<uint64_t>& bits, int& words_per_column) const;
	/** Calls fn(ix, iy, iz, point) for every occupied voxel, in index order. */
	void forEachOccupied(const std::function<void(int, int, int, const mrpt::math::TPoint3Df&)>& fn) const;
	size_t countOccupied() const;
	/** Bytes used by the voxel arrays. */
	size_t memoryBytes() const;
	/** @} */

	/** @name Updating @{ */
	/** Inserts one time step of points (map frame) seen from `sensor_map`. Returns the number of
	 * points used (after range limit and decorrelation). */
	size_t insertPointCloud(const std::vector<mrpt::math::TPoint3Df>& points_map, const mrpt::math::TPoint3D& sensor_map);
	/** Moves the window so that (x, y) is at its centre, in whole voxels, once (x, y) is at least
	 * `min_move_m` off centre along x or y (negative: a quarter window): voxels that stay keep
	 * their content, new ones start unknown. Returns true if it moved. */
	bool recentre(double x, double y, double min_move_m = -1.0);
	/** @} */

	// CMetricMap interface
	bool isEmpty() const override;
	std::string asString() const override;
	void saveMetricMapRepresentationToFile(const std::string& prefix) const override;
	void getVisualizationInto(mrpt::opengl::CSetOfObjects& o) const override;

	MAP_DEFINITION_START(CLogOddsVoxelMap)
	double size_x_m = 10.0, size_y_m = 10.0, size_z_m = 4.0, z_min_m = -1.5, resolution_m = 0.05;
	lsm::CLogOddsVoxelMap::TInsertionOptions insertionOpts;
	MAP_DEFINITION_END(CLogOddsVoxelMap)

   protected:
	void internal_clear() override;
	bool internal_insertObservation(const mrpt::obs::CObservation& obs, const std::optional<const mrpt::poses::CPose3D>& robotPose) override;
	double internal_computeObservationLikelihood(const mrpt::obs::CObservation& obs, const mrpt::poses::CPose3D& takenFrom) const override;

   private:
	void updateThresholds();
	template <bool Vote>
	void castMisses(const mrpt::math::TPoint3D& from, int ex, int ey, int ez, double margin_m, uint16_t weight);
	/** The log-odds increment of a hit at this range (insertionOptions.hit_range_ref_m). */
	int8_t hitIncrement(double range_m) const;

	VoxelGridGeometry geom_;
	std::vector<int8_t> cells_;
	std::vector<float> weights_;	 //!< accumulated point weight of the mean point
	std::vector<int8_t> offsets_;  //!< 3 per voxel: mean hit offset from the centre, res/256 units
	std::vector<uint16_t> stamp_;  //!< last time step that touched the voxel (hit or miss)
	std::vector<uint8_t> step_points_;	//!< vote: points ending in the voxel in step stamp_ (0 = missed)
	std::vector<uint16_t> step_pass_;  //!< vote: point weight of the rays through it in that step
	/** Scratch of one insertion: the voxels its points end in (first-appearance order), their point
	 * weights and weighted offsets, and per voxel its slot in that list (valid when the slot's voxel
	 * is the voxel: stale entries of earlier steps fail that test, so it is never cleared). */
	struct StepVoxel
	{
		size_t v;
		int ix, iy, iz, points;
		double weight, offset[3];
	};
	std::vector<StepVoxel> step_voxels_;
	std::vector<uint32_t> step_slot_;
	uint16_t step_ = 0;
	int8_t hit_inc_ = 14, miss_dec_ = 5, clamp_min_ = -32, clamp_max_ = 55, occ_threshold_ = 22;
	static mrpt::maps::CLogOddsGridMapLUT<int8_t>& lut();
};

}  // namespace lsm
