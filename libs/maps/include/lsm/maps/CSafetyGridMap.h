#pragma once
/** @file CSafetyGridMap.h
 * The five-label local safety map of the papers as an MRPT metric map.
 *
 * Stores per 2D cell: label (Labels.h), surface height [m], slope [deg], the frame in which the
 * cell was first labelled (not UNKNOWN) and the frame of its last update. The grid grows to cover
 * everything the run observed: cells that leave the robot's local window keep their last label,
 * so a whole route's map can be compared with its ground truth.
 * Accepts no observations (insertObservation returns false): labels come from the safety analysis
 * through update(). Writes the DESIGN §2 files. Thread-safety: none.
 */
#include <mrpt/maps/CMetricMap.h>

#include <array>
#include <string>
#include <vector>

#include "lsm/core/SafetyMapFiles.h"
#include "lsm/core/Trajectory.h"

namespace lsm
{
class CSafetyGridMap : public mrpt::maps::CMetricMap
{
	DEFINE_SERIALIZABLE(CSafetyGridMap, lsm)
   public:
	explicit CSafetyGridMap(double resolution_m = 0.05, double x_min = -5, double x_max = 5, double y_min = -5, double y_max = 5);

	/** @name Data @{ */
	const SafetyMapData& data() const { return data_; }
	const std::vector<int32_t>& lastFrame() const { return last_frame_; }
	double resolution() const { return data_.geom.resolution_m; }
	/** Grows the grid (keeping contents, with a margin) so it covers [x0, x1] x [y0, y1]. */
	void ensureCovers(double x0, double y0, double x1, double y1);
	/** Copies every labelled (not UNKNOWN) cell of `local` into the map, at frame `frame`. The
	 * local map must have the same resolution; cell centres are matched by position. With a vote
	 * decay d > 0 (setLabelVoteDecay) a cell's label is not the latest but its vote: each update
	 * multiplies the cell's five label votes by d and adds 1 to `local`'s label, and the cell takes
	 * the label of most votes (a tie keeps `local`'s). Heights and slopes are the latest. */
	void update(const SafetyMapData& local, int frame);
	/** 0 (the default): the latest label wins; in (0, 1): label votes, see update(). Votes are not
	 * serialized. Throws std::invalid_argument outside [0, 1). */
	void setLabelVoteDecay(double d);
	double labelVoteDecay() const { return vote_decay_; }
	/** Sets one cell (grows the grid if needed). */
	void setCell(double x, double y, Label l, float height_m, float slope_deg, int frame);
	Label labelAt(double x, double y) const { return data_.labelAtPoint(x, y); }
	/** @} */

	/** @name Output (DESIGN §2) @{ */
	/** labels.png, safety_map.yaml, safety_map.png (path drawn), costmap.pgm + costmap.yaml,
	 * slope_deg.png, height_cm.png; each written atomically. */
	void writeFiles(const std::string& dir, const std::string& method, int frames, const TimedPoses& path) const;
	/** @} */

	bool isEmpty() const override;
	std::string asString() const override;
	void saveMetricMapRepresentationToFile(const std::string& prefix) const override;
	void getVisualizationInto(mrpt::opengl::CSetOfObjects& o) const override;

	MAP_DEFINITION_START(CSafetyGridMap)
	double resolution_m = 0.05, min_x = -5, max_x = 5, min_y = -5, max_y = 5;
	MAP_DEFINITION_END(CSafetyGridMap)

   protected:
	void internal_clear() override;
	bool internal_insertObservation(const mrpt::obs::CObservation&, const std::optional<const mrpt::poses::CPose3D>&) override { return false; }
	double internal_computeObservationLikelihood(const mrpt::obs::CObservation&, const mrpt::poses::CPose3D&) const override { return 0.0; }

   private:
	SafetyMapData data_;
	std::vector<int32_t> last_frame_;
	/** Decays a cell's votes, adds one to `label`, returns the label of most votes. */
	uint8_t vote(std::array<float, 5>& votes, uint8_t label) const;
	double vote_decay_ = 0.0;
	std::vector<std::array<float, 5>> votes_;	//!< per cell and label code (with vote_decay_ > 0)
};

/** Writes the ROS map_server occupancy form: ground free (254), unknown 205, every hazard
 * occupied (0), plus its yaml (`image`, `resolution`, `origin`, `negate`, thresholds). */
void writeCostmap(const std::string& dir, const SafetyMapData& m);

}  // namespace lsm
