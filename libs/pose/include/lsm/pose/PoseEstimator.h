#pragma once
/** @file PoseEstimator.h
 * T_map_robot for every timestamp of a run: the pose source of step 1 of the per-frame pipeline
 * (DESIGN §3), the same class offline (rawlog) and live (sensors).
 *
 * Modes ([pose] mode):
 * - `icp` (default): lsm's ICP-SLAM loop — MRPT's CICP (mrpt::slam) matching every 2D scan
 *   against a CMultiMetricMap points map built from the scans, configured exactly as MRPT's
 *   CMetricMapBuilderICP is ([<section>_icp_MappingApplication] keys and map blocks,
 *   [<section>_icp_ICP] = CICP::TConfigParams), predicted by odometry and fused with it where the
 *   scan is degenerate (ScanGeometry). Point-to-point ICP slides back along parallel walls (the
 *   scan's sampling pattern sticks to the map's), so its result is used for the heading and for
 *   the well-constrained direction e2 only (the eigenvector of the largest eigenvalue of the
 *   scan's translation information sum n n^T). Along the weak direction e1 the pose is the
 *   odometry prediction plus w * d: d is a point-to-line correction along e1 computed from the
 *   scan points whose normal lies within acos(weak_min_cos) of e1 (door posts, furniture faces,
 *   corridor ends) against their nearest map points, and w = I / (I + odometry_prior_points)
 *   with I = sum (n.e1)^2 over the matched ones. In a room both weights are ~1 (ICP-SLAM); in a
 *   bare corridor I = 0 and the motion along it is odometry's. An OPEN scan (too few normals) or
 *   an ICP goodness below minICPgoodnessToAccept keeps the odometry prediction. The fused pose
 *   is the state ICP continues from (T_map_odom is re-anchored at every scan).
 * - `icp_stock`: MRPT's CMetricMapBuilderICP itself, same sections, for comparison.
 * - `odometry`: dead reckoning.
 * - `file`: a TUM trajectory file (lsm::readTum), e.g. the simulator's ground truth.
 *
 * Frames: the map frame is the robot's pose at the first laser/odometry reading, i.e. that pose
 * is (initial_x_m, initial_y_m, initial_yaw_deg) (identity by default); odometry is aligned with
 * the map at its first reading. The file mode uses the file's frame as is. Times are seconds as
 * mrpt::Clock::toDouble() of the observation timestamps (UNIX time), the TUM files' time base.
 *
 * Sources (issue 3 §9): in the icp modes, when observations span `source_wait_s` with odometry
 * but no laser scan, a warning is logged and poses come from odometry (ICP resumes if scans
 * appear); with neither, process() throws — unless `trajectory_file` is set, which is then used
 * (with a warning). resolveSources() makes the same decision up front when the sensor set is known.
 *
 * Accepts CObservation2DRangeScan and CObservationOdometry (filtered by label if set); every other
 * observation is ignored (process() returns false). Feed observations in time order; an
 * observation older than the last processed one is ignored and counted. Not thread-safe: one
 * thread feeds and queries it (or guard it with a mutex).
 */
#include <mrpt/config/CLoadableOptions.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/system/COutputLogger.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lsm/core/Trajectory.h"
#include "lsm/pose/ScanGeometry.h"

namespace mrpt::obs
{
class CObservation;
class CActionCollection;
}  // namespace mrpt::obs

namespace lsm::pose
{
enum class PoseMode
{
	ICP,
	ICP_STOCK,
	ODOMETRY,
	FILE
};

/** "icp", "icp_stock", "odometry", "file". */
const char* toString(PoseMode m);

class PoseEstimator : public mrpt::system::COutputLogger
{
   public:
	/** [pose] section (plus the sections named below); field name = .ini key. */
	struct Parameters : mrpt::config::CLoadableOptions
	{
		std::string mode = "icp";  //!< icp | icp_stock | odometry | file
		std::string trajectory_file;  //!< TUM file for mode = file (or the fallback when no laser and no odometry)
		std::string laser_label;  //!< sensorLabel of the scans to use; empty = any 2D scan
		std::string odometry_label;	 //!< sensorLabel of the odometry; empty = any
		double max_extrapolation_s = 0.2;  //!< poseAt() beyond the last pose: constant velocity up to this [s], [0, 5]
		double source_wait_s = 2.0;	 //!< observation time before "no laser" / "no pose source" is decided [s], (0, 600]
		double initial_x_m = 0;	 //!< T_map_robot at the first reading (x) [m]
		double initial_y_m = 0;	 //!< (y) [m]
		double initial_yaw_deg = 0;	 //!< (yaw) [deg]
		bool fuse_degenerate = true;  //!< icp: fuse with odometry along degenerate directions (false = plain ICP)
		double odometry_prior_points = 10;	//!< icp: weight of the odometry prediction along e1 [scan-normal points], >= 0
		double weak_min_cos = 0.7;	//!< icp: |cos| between a normal and e1 for it to count along e1, (0, 1]
		ScanGeometry::Parameters degeneracy;  //!< [<section>_degeneracy]
		/** INI text of the [<section>_icp_MappingApplication*] and [<section>_icp_ICP] sections as
		 * loaded (validated at load time); empty = MRPT's defaults and one CSimplePointsMap. */
		std::string icp_sections;
		std::string icp_slam_section = "pose_icp_MappingApplication";  //!< section names inside icp_sections
		std::string icp_section = "pose_icp_ICP";

		/** Loads [section], [section_degeneracy], [section_icp_MappingApplication*], [section_icp_ICP];
		 * throws lsm::ConfigError naming section and key for unknown keys and bad values. */
		void loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section) override;
		void saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const override;
		/** Whether a 2D scan / an odometry reading with this sensorLabel is a pose source. */
		bool usesLaserLabel(const std::string& label) const { return laser_label.empty() || label == laser_label; }
		bool usesOdometryLabel(const std::string& label) const { return odometry_label.empty() || label == odometry_label; }
		/** The parsed `mode`; throws ConfigError for an unknown one. */
		PoseMode poseMode() const;
	};

	/** One processed laser scan (icp modes). */
	struct ScanRecord
	{
		double t = 0;  //!< scan time [s]
		ScanGeometry::Category category = ScanGeometry::Category::OPEN;
		double eig_min = 0, eig_max = 0;  //!< ScanGeometry eigenvalues [points]
		double goodness = 0;  //!< CICP goodness (0..1) when matched
		bool matched = false;  //!< ICP was run
		bool accepted = false;	//!< its result (fused) was used
		bool inserted = false;	//!< the scan was added to the map
		double ms = 0;	//!< wall time of the whole scan update [ms]
	};

	struct Statistics
	{
		size_t odometry_readings = 0;
		size_t scans = 0;  //!< scans processed
		size_t scans_matched = 0;
		size_t scans_rejected = 0;	//!< ICP goodness below minICPgoodnessToAccept
		size_t scans_corridor = 0;
		size_t scans_open = 0;
		size_t map_insertions = 0;
		size_t out_of_order = 0;  //!< observations older than the last one (ignored)
		std::vector<ScanRecord> scan_log;
	};

	/** Default Parameters (mode icp, MRPT's ICP defaults). */
	PoseEstimator();
	/** Throws for mode = file when the file cannot be read (naming it). */
	explicit PoseEstimator(const Parameters& params);
	~PoseEstimator() override;
	PoseEstimator(const PoseEstimator&) = delete;
	PoseEstimator& operator=(const PoseEstimator&) = delete;

	/** @name Feeding @{ */
	/** Processes one observation; true if it was used (a scan or odometry reading of this mode). */
	bool process(const std::shared_ptr<mrpt::obs::CObservation>& obs);
	/** Action/sensory-frame rawlogs: the best CActionRobotMovement2D of `acts` is accumulated into an
	 * odometry reading (as CMetricMapBuilderICP::processActionObservation does). False if none. */
	bool processAction(const mrpt::obs::CActionCollection& acts);
	/** @} */

	/** @name Queries @{ */
	/** T_map_robot at time t: interpolated between the bracketing poses; beyond the last one
	 * extrapolated at constant velocity up to max_extrapolation_s (before the first one, that
	 * pose within the same tolerance); nullopt otherwise. */
	std::optional<mrpt::poses::CPose3D> poseAt(double t) const;
	/** Every pose so far (one per odometry reading and per scan), sorted by time. */
	const TimedPoses& trajectory() const;
	PoseMode mode() const;
	/** What poses currently come from: ODOMETRY after the "no laser" fallback, FILE after the
	 * "no pose source" fallback, else mode(). */
	PoseMode effectiveMode() const;
	const Statistics& statistics() const;
	/** Warnings issued so far (also logged), for report.json. */
	const std::vector<std::string>& warnings() const;
	const Parameters& parameters() const;
	/** @} */

	/** No more observations will come: the source fallbacks (an error, or trajectory_file) are
	 * decided now if the observations spanned less than source_wait_s (a short run without laser
	 * and odometry would otherwise end with no pose and no word). Throws like process(). */
	void endOfObservations();

	/** The mode to run given which sources a run has (offline, after scanning the rawlog; live,
	 * from the sensor list). icp modes without laser -> ODOMETRY and `warning` is set; without laser
	 * and odometry -> FILE if trajectory_file is set (warning), else throws std::runtime_error. */
	static PoseMode resolveSources(const Parameters& p, bool has_laser, bool has_odometry, std::string* warning = nullptr);

   private:
	struct Impl;
	std::unique_ptr<Impl> impl_;
};

}  // namespace lsm::pose
