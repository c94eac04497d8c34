#pragma once
/** @file MapBuilder.h
 * The per-frame pipeline of DESIGN §3, the same offline (rawlog) and live (sensors):
 *  1. pose for the frame's timestamp (lsm::pose::PoseEstimator: ICP-SLAM on the laser, odometry,
 *     or a trajectory file);
 *  2. rectify if needed, disparity (a lsm::stereo::DisparityAlgorithm), 3D points in the map frame;
 *  3. insertion into the 3D model, a local window that follows the robot: the log-odds voxel map
 *     (CLogOddsVoxelMap) for correlation stereo, the two evidence grids (CEvidenceVoxelMap, points
 *     of horizontal and of vertical planes) for segmentation stereo;
 *  4. (motion cue: a later issue);
 *  5. the safety labels of the window, merged into the run's CSafetyGridMap: the 2009 analysis
 *     (segmentation, planes, reachability) on the voxel map for cs, the 2008 §VI projection rules
 *     on the evidence grids for ss.
 * With [camera_calibration] mode report / correct, the run's first `frames` stereo frames are held
 * back and measured (stereo::GroundCalibration: the camera's mounting against the floor); the
 * verdict's correction, if applied, goes to every worker's rectifier before the held frames start.
 * Stereo frames wait until the pose source has data at or after their timestamp, so poses are
 * interpolated, never guessed; meanwhile a background task decodes the frame's external images,
 * rectifies the pair and computes its disparity (none of which needs the pose), one frame after the
 * other, so on two cores frame k's disparity overlaps frame k-1's voxel insertion and safety stage.
 * Per-stage timings are kept. Not thread-safe (one thread calls process()).
 *
 * Configuration (one .ini, e.g. config/build-cs.ini): [build], [pose] (+ its sections),
 * [stereo_rectify], [stereo_cs] (cs) or [stereo_ss] (ss, which reads its initial matcher's section
 * too), [stereo_points], [MetricMaps] (a CMultiMetricMap block that must hold one CSafetyGridMap
 * and one CLogOddsVoxelMap for cs, one CEvidenceVoxelMap for ss), [safety] (cs) or [safety_ss]
 * (ss). Every section rejects unknown keys, naming section and key.
 */
#include <mrpt/config/CLoadableOptions.h>
#include <mrpt/math/TPoint3D.h>
#include <mrpt/obs/CObservation.h>

#include <opencv2/core.hpp>

#include <deque>
#include <functional>
#include <future>
#include <memory>
#include <string>
#include <vector>

#include "lsm/core/SafetyMapFiles.h"
#include "lsm/core/Trajectory.h"
#include "lsm/pipeline/StageTimer.h"

namespace mrpt::obs
{
class CObservationStereoImages;
}
namespace lsm
{
class CLogOddsVoxelMap;
class CEvidenceVoxelMap;
class CMotionDropOffGrid;
class CSafetyGridMap;
}  // namespace lsm
namespace mrpt::maps
{
class CMetricMap;
}
namespace lsm::pose
{
class PoseEstimator;
}
namespace lsm::stereo
{
struct GroundCalibrationResult;
struct RectifiedStereoPair;
struct StereoPoints;
}

namespace lsm::pipeline
{
/** A frame-level input error (bad calibration, image size mismatch); what() names the frame. */
struct FrameError : std::runtime_error
{
	using std::runtime_error::runtime_error;
};

class MapBuilder
{
   public:
	/** [build] section. */
	struct Parameters : mrpt::config::CLoadableOptions
	{
		/** cs (correlation stereo + 2009 analysis) | ss (segmentation stereo + evidence grids + §VI
		 * rules) | md (motion-cue drop-offs alone) | cs+md | ss+md (the stereo map with the motion
		 * grid's drop-offs fused in, 2008 §VI-2). */
		std::string method = "cs";
		std::string stereo_label;  //!< sensorLabel of the stereo observations to use; empty = any
		int first_frame = 0;  //!< stereo frames before this are skipped
		int last_frame = -1;  //!< and from this on (-1 = to the end)
		/** How the window's labels are made: "analysis" (the 2009 segmentation/planes/reachability,
		 * [safety]; on the voxel map for cs, on the evidence grids for ss) or "projection" (the 2008 §VI height-band rules, [safety_ss]); empty =
		 * the method's own (cs: analysis, ss: projection). */
		std::string safety_rules;
		int safety_every_n = 1;	 //!< run the safety analysis every n-th frame (and at the end)
		double pose_wait_s = 1.0;  //!< a frame waits this long for later pose data, then is dropped [s]
		/** A frame is processed only once this many later stereo frames are queued (or at the end), so
		 * their background jobs (decoding, rectification, disparity) overlap its voxel insertion and
		 * safety stage. Labels keep the frame's own index; the map is this many frames behind the
		 * newest image. 0 = process as soon as the pose is known. [0, 8] */
		int lookahead_frames = 1;
		/** Stereo frames prepared at the same time, each job with its own rectifier and matcher
		 * (frame k on job k % stereo_jobs); frames are still processed in order. [1, 4] */
		int stereo_jobs = 1;
		double window_ahead_m = 2.5;  //!< the local window's centre lies this far ahead of the robot [m]
		double label_vote_decay = 0.0;	//!< 0: a cell of the run's map takes the latest label; in (0, 1): decayed label votes (CSafetyGridMap::setLabelVoteDecay)
		double window_recentre_m = 0.5;	 //!< the window moves once its centre is this far off that point [m]; -1 = a quarter window

		/** Whether stereo observations with this sensorLabel are used (stereo_label). */
		bool usesStereoLabel(const std::string& label) const { return stereo_label.empty() || label == stereo_label; }
		/** Whether the used stereo frame with this index is processed ([first_frame, last_frame)). */
		bool processesFrame(int frame) const { return frame >= first_frame && (last_frame < 0 || frame < last_frame); }
		void loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section) override;
		void saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const override;
	};

	/** Per-frame callback (frame index, stereo timestamp [s], robot pose), e.g. for progress. */
	using FrameCallback = std::function<void(int frame, double t, const mrpt::poses::CPose3D& T_map_robot)>;

	/** Loads every section; throws lsm::ConfigError naming section and key. */
	explicit MapBuilder(const mrpt::config::CConfigFileBase& cfg);
	~MapBuilder();

	/** Feeds one observation in time order. Throws FrameError for a stereo frame with bad input. */
	void process(const mrpt::obs::CObservation::Ptr& obs);
	/** Processes the frames still waiting for a pose (end of the run). */
	void finish();
	void setFrameCallback(FrameCallback cb) { on_frame_ = std::move(cb); }
	/** Writes overlays/NNNNNN_labels.png (label code per left pixel, 0 = unknown) and
	 * NNNNNN_overlay.jpg (hazards tinted) for every processed frame into `dir` (empty = off). */
	void setOverlayDir(const std::string& dir) { overlay_dir_ = dir; }

	/** @name Results @{ */
	const CSafetyGridMap& safetyMap() const { return *safety_; }
	/** The log-odds voxel map (cs), nullptr when the method does not use one. */
	const CLogOddsVoxelMap* voxelMap() const { return voxels_.get(); }
	/** The SS evidence grids (ss), nullptr when the method does not use them. */
	const CEvidenceVoxelMap* evidenceMap() const { return evidence_.get(); }
	/** The method's 3D model: the voxel map (cs) or the evidence grids (ss). */
	const mrpt::maps::CMetricMap& model3D() const;
	/** The motion drop-off grid (md, cs+md, ss+md), nullptr otherwise. */
	const CMotionDropOffGrid* motionGrid() const { return motion_.get(); }
	/** True when the method uses segmentation stereo / stereo at all / the motion cue. */
	bool usesSegmentationStereo() const { return uses_ss_; }
	bool usesStereo() const { return uses_stereo_; }
	bool usesMotion() const { return uses_md_; }
	/** Occluding edges found by the motion cue over the run. */
	long occludingEdges() const { return occluding_edges_; }
	/** The last local window's labels (empty before the first analysis). */
	const SafetyMapData& localMap() const { return local_; }
	/** The pose used for every processed stereo frame. */
	const TimedPoses& framePoses() const { return frame_poses_; }
	const pose::PoseEstimator& poseEstimator() const { return *pose_; }
	const StageTimer& timer() const { return timer_; }
	int stereoFramesSeen() const { return stereo_seen_; }
	int framesProcessed() const { return static_cast<int>(frame_poses_.size()); }
	int framesWithoutPose() const { return frames_no_pose_; }
	/** Stereo frame index of the last processed frame (-1 before the first). */
	int lastFrame() const { return last_frame_; }
	/** Mean share of left pixels with a valid disparity, and mean 3D points per frame. */
	double meanValidDisparity() const { return frame_poses_.empty() ? 0 : sum_valid_ / frame_poses_.size(); }
	double meanPointsPerFrame() const { return frame_poses_.empty() ? 0 : sum_points_ / frame_poses_.size(); }
	/** The last stereo frame's disparity search: its largest disparity [px] and the depth of it
	 * with that frame's rig, the nearest depth measured [m] (0, 0 before a stereo frame). */
	double maxDisparityPx() const { return max_disparity_px_; }
	double nearestDepthM() const { return nearest_depth_m_; }
	const Parameters& parameters() const { return p_; }
	/** The [camera_calibration] verdict (the camera's mounting against the floor of the first
	 * frames); nullptr when the mode is off or before it is made. */
	const stereo::GroundCalibrationResult* cameraCalibration() const;
	/** @} */

	/** Writes every file of DESIGN §2 into `dir` (and the last window under dir/local/). */
	void writeOutputs(const std::string& dir) const;

   private:
	struct Prepared;  //!< a frame's decoded, rectified pair and disparity (MapBuilderImpl.h)
	struct Pending
	{
		std::shared_ptr<mrpt::obs::CObservationStereoImages> obs;
		int frame;
		double t;
		std::shared_future<std::shared_ptr<Prepared>> prepared;	 //!< images, rectification, disparity, done in the background
	};
	void flushPending(bool final);
	void launch(const std::shared_ptr<mrpt::obs::CObservationStereoImages>& st, int frame);  //!< starts its background job, queues it
	void calibrateWith(const std::shared_ptr<mrpt::obs::CObservationStereoImages>& st);  //!< one held frame's floor fit
	void finishCalibration();  //!< verdict, correction of every worker, release of the held frames
	void processFrame(const Pending& f, const mrpt::poses::CPose3D& T_map_robot);
	void runSafety(const mrpt::poses::CPose3D& T_map_robot, int frame);
	std::shared_ptr<Prepared> prepareFrame(const std::shared_ptr<mrpt::obs::CObservationStereoImages>& obs, size_t worker);
	void stereoFrame(const Prepared& prep, const mrpt::poses::CPose3D& T_map_robot, stereo::StereoPoints& pts);
	void recordSsTimes(const Prepared& prep);  //!< the SS steps of the frame's disparity as stages "ss_<step>"
	void writeOverlay(int frame, const cv::Mat& left_bgr, const std::vector<mrpt::math::TPoint3Df>& points_map, const std::vector<int32_t>& pixels) const;

	struct Impl;
	std::unique_ptr<Impl> impl_;
	Parameters p_;
	std::unique_ptr<pose::PoseEstimator> pose_;
	std::shared_ptr<CLogOddsVoxelMap> voxels_;
	std::shared_ptr<CEvidenceVoxelMap> evidence_;
	std::shared_ptr<CMotionDropOffGrid> motion_;
	bool uses_ss_ = false, uses_stereo_ = true, uses_md_ = false;
	long occluding_edges_ = 0;
	std::shared_ptr<CSafetyGridMap> safety_;
	SafetyMapData local_;
	std::deque<Pending> pending_;
	TimedPoses frame_poses_;
	StageTimer timer_;
	FrameCallback on_frame_;
	std::string overlay_dir_;
	int stereo_seen_ = 0, frames_no_pose_ = 0, since_safety_ = 0;
	int last_frame_ = -1;  //!< stereo frame index of the last processed frame
	double last_obs_t_ = 0, sum_valid_ = 0, sum_points_ = 0;
	double max_disparity_px_ = 0, nearest_depth_m_ = 0;
	mrpt::poses::CPose3D last_pose_;
	/** Per stereo worker, the newest frame's background job; each job waits for the one before it on
	 * the same worker (a rectifier and a matcher serve one frame at a time). Last member: destroyed
	 * (joined) before everything it uses. */
	std::vector<std::shared_future<std::shared_ptr<Prepared>>> last_jobs_;
};

}  // namespace lsm::pipeline
