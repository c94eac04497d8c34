#include "lsm/pipeline/MapBuilder.h"

#include <mrpt/config/CConfigFileBase.h>
#include <mrpt/core/exceptions.h>
#include <mrpt/obs/CObservationStereoImages.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "MapBuilderImpl.h"
#include "lsm/core/Params.h"
#include "lsm/maps/CEvidenceVoxelMap.h"
#include "lsm/maps/CLogOddsVoxelMap.h"
#include "lsm/maps/CMotionDropOffGrid.h"
#include "lsm/maps/CSafetyGridMap.h"
#include "lsm/pose/PoseEstimator.h"
#include "lsm/stereo/CorrelationStereo.h"

namespace lsm::pipeline
{
namespace
{
/** The message of the lsm::ConfigError that `e` is or wraps, if any. MRPT_END re-throws what
 * the map loaders throw as an mrpt::ExceptionWithCallBack<std::exception> (the type is sliced,
 * the message kept in originalWhat), and mrpt::exception_to_str() then cuts that message up to
 * its first ']', i.e. our "config [section]". */
std::optional<std::string> wrappedConfigError(const std::exception& e)
{
	if (dynamic_cast<const ConfigError*>(&e)) return std::string(e.what());
	const auto* w = dynamic_cast<const mrpt::ExceptionWithCallBackBase*>(&e);
	if (w && w->originalWhat.rfind("config [", 0) == 0) return w->originalWhat;	 // lsm::throwConfigError's format
	return std::nullopt;
}
}  // namespace

void MapBuilder::Parameters::loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section)
{
	requireKnownKeys(cfg, section, {"method", "safety_rules", "stereo_label", "first_frame", "last_frame", "safety_every_n", "pose_wait_s", "window_ahead_m", "window_recentre_m", "label_vote_decay", "lookahead_frames", "stereo_jobs"});
	LSM_LOAD_PARAM(method);
	LSM_LOAD_PARAM(safety_rules);
	LSM_LOAD_PARAM(stereo_label);
	LSM_LOAD_PARAM(first_frame);
	LSM_LOAD_PARAM(last_frame);
	LSM_LOAD_PARAM(safety_every_n);
	LSM_LOAD_PARAM(pose_wait_s);
	LSM_LOAD_PARAM(window_ahead_m);
	LSM_LOAD_PARAM(window_recentre_m);
	LSM_LOAD_PARAM(label_vote_decay);
	LSM_LOAD_PARAM(lookahead_frames);
	LSM_LOAD_PARAM(stereo_jobs);
	if (method != "cs" && method != "ss" && method != "md" && method != "cs+md" && method != "ss+md")
		throwConfigError(section, "method", "unknown method '" + method + "' (available: cs, ss, md, cs+md, ss+md)");
	if (safety_rules.empty()) safety_rules = method.rfind("ss", 0) == 0 ? "projection" : "analysis";
	if (safety_rules != "analysis" && safety_rules != "projection")
		throwConfigError(section, "safety_rules", "unknown rules '" + safety_rules + "' (available: analysis, projection)");
	requireInRange(section, "first_frame", first_frame, 0, 1e9);
	requireInRange(section, "last_frame", last_frame, -1, 1e9);
	requireInRange(section, "safety_every_n", safety_every_n, 1, 1000);
	requireInRange(section, "pose_wait_s", pose_wait_s, 0.0, 60.0);
	requireInRange(section, "window_ahead_m", window_ahead_m, -100.0, 100.0);
	if (window_recentre_m != -1.0) requireInRange(section, "window_recentre_m", window_recentre_m, 0.0, 100.0);
	requireInRange(section, "lookahead_frames", lookahead_frames, 0, 8);
	if (!(label_vote_decay >= 0.0 && label_vote_decay < 1.0)) throwConfigError(section, "label_vote_decay", "must be in [0, 1)");
	requireInRange(section, "stereo_jobs", stereo_jobs, 1, 4);
}

void MapBuilder::Parameters::saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const
{
	MRPT_SAVE_CONFIG_VAR_COMMENT(method, "cs | ss | md | cs+md | ss+md");
	MRPT_SAVE_CONFIG_VAR_COMMENT(safety_rules, "analysis (2009; cs: voxel map, ss: evidence grids) | projection (2008 §VI)");
	MRPT_SAVE_CONFIG_VAR_COMMENT(stereo_label, "sensorLabel of the stereo camera (empty = any)");
	MRPT_SAVE_CONFIG_VAR_COMMENT(first_frame, "first stereo frame processed");
	MRPT_SAVE_CONFIG_VAR_COMMENT(last_frame, "stop before this stereo frame (-1 = end)");
	MRPT_SAVE_CONFIG_VAR_COMMENT(safety_every_n, "safety analysis every n-th frame");
	MRPT_SAVE_CONFIG_VAR_COMMENT(pose_wait_s, "how long a frame waits for pose data [s]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(lookahead_frames, "frames queued behind a frame before it is processed (overlap)");
	MRPT_SAVE_CONFIG_VAR_COMMENT(stereo_jobs, "stereo frames prepared at the same time, each with its own rectifier and matcher, [1, 4]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(window_ahead_m, "local window centre ahead of the robot [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(label_vote_decay, "0: a cell of the run's map takes the latest label; in (0, 1): decayed label votes");
	MRPT_SAVE_CONFIG_VAR_COMMENT(window_recentre_m, "the window moves once its centre is this far off that point [m]; -1 = a quarter window");
}

MapBuilder::MapBuilder(const mrpt::config::CConfigFileBase& cfg) : impl_(std::make_unique<Impl>())
{
	p_.loadFromConfigFile(cfg, "build");
	pose::PoseEstimator::Parameters pp;
	pp.loadFromConfigFile(cfg, "pose");
	pose_ = std::make_unique<pose::PoseEstimator>(pp);
	stereo::StereoRectifier::Parameters rp;
	rp.loadFromConfigFile(cfg, "stereo_rectify");
	uses_ss_ = p_.method.rfind("ss", 0) == 0;
	uses_stereo_ = p_.method != "md";
	uses_md_ = p_.method.find("md") != std::string::npos;
	impl_->workers.resize(static_cast<size_t>(p_.stereo_jobs));
	for (auto& w : impl_->workers)
	{
		w.rectifier = stereo::StereoRectifier(rp);
		if (!uses_stereo_) continue;
		w.disparity = stereo::createDisparityAlgorithm(cfg, uses_ss_ ? "stereo_ss" : "stereo_cs");
		w.ss = dynamic_cast<const stereo::SegmentationStereo*>(w.disparity.get());
		if (uses_ss_ && !w.ss) throwConfigError("stereo_ss", "method", "method " + p_.method + " needs [stereo_ss] method = ss");
	}
	last_jobs_.resize(impl_->workers.size());
	stereo::GroundCalibration::Parameters gp;
	if (cfg.sectionExists("camera_calibration")) gp.loadFromConfigFile(cfg, "camera_calibration");
	if (gp.mode != "off")
	{
		if (!cfg.sectionExists("stereo_cs"))
			throwConfigError("camera_calibration", "mode", "mode " + gp.mode + " measures with the correlation matcher of [stereo_cs], which the config lacks");
		impl_->calib = std::make_unique<Impl::Calibration>();
		impl_->calib->calibration = stereo::GroundCalibration(gp);
		impl_->calib->rectifier = stereo::StereoRectifier(rp);
		// The correlation matcher of [stereo_cs] with the check's changes: matching upside down too
		// (updown_check) and its own SGBM mode (sgbm_mode), both against the floor tilt of SGBM's
		// top-down aggregation, the fit's largest bias.
		const std::string method = cfg.read_string("stereo_cs", "method", "");
		if (method != "bm" && method != "sgbm")
			throwConfigError("stereo_cs", "method", "is '" + method + "', but [camera_calibration] mode " + gp.mode + " measures with a correlation matcher (bm or sgbm)");
		stereo::CorrelationStereo::Parameters cp;
		cp.loadFromConfigFile(cfg, "stereo_cs");
		if (gp.updown_check) cp.updown_check = true, cp.updown_keep = false;
		if (!gp.sgbm_mode.empty()) cp.sgbm_mode = gp.sgbm_mode;
		impl_->calib->matcher = std::make_unique<stereo::CorrelationStereo>(method == "bm" ? stereo::CorrelationStereo::Matcher::BM : stereo::CorrelationStereo::Matcher::SGBM, cp);
	}
	if (uses_md_ || cfg.sectionExists("motion"))
	{
		// Validated whenever present (a typo in [motion] is reported with -m cs too).
		motion::MotionDropOffDetector::Parameters mp;
		mp.loadFromConfigFile(cfg, "motion");
		if (uses_md_) impl_->md = std::make_unique<motion::MotionDropOffDetector>(mp);
	}
	stereo::DisparityToPoints::Parameters dp;
	dp.loadFromConfigFile(cfg, "stereo_points");
	impl_->to_points = std::make_unique<stereo::DisparityToPoints>(dp);
	if (!uses_stereo_)
		;  // md alone: the motion grid is the map
	else if (p_.safety_rules == "projection")
		impl_->projection.params.loadFromConfigFile(cfg, "safety_ss");
	else
		impl_->analyzer.params.loadFromConfigFile(cfg, "safety");
	try
	{
		mrpt::maps::TSetOfMetricMapInitializers init;
		init.loadFromConfigFile(cfg, "MetricMaps");
		impl_->maps.setListOfMaps(init);
	}
	catch (const std::exception& e)
	{
		// Unwrapped, so the message names section and key in full (see wrappedConfigError).
		if (const auto msg = wrappedConfigError(e)) throw ConfigError(*msg);
		throw;
	}
	voxels_ = impl_->maps.mapByClass<CLogOddsVoxelMap>();
	evidence_ = impl_->maps.mapByClass<CEvidenceVoxelMap>();
	motion_ = impl_->maps.mapByClass<CMotionDropOffGrid>();
	safety_ = impl_->maps.mapByClass<CSafetyGridMap>();
	if (uses_md_ && !motion_)
		throwConfigError("MetricMaps", "motionDropOffGrid_count", "method " + p_.method + ": the map block must hold one lsm::CMotionDropOffGrid");
	if (!uses_md_) motion_.reset();
	if (!uses_stereo_) voxels_.reset(), evidence_.reset();
	if (uses_stereo_ && !uses_ss_ && !voxels_) throwConfigError("MetricMaps", "logOddsVoxelMap_count", "method cs: the map block must hold one lsm::CLogOddsVoxelMap");
	if (uses_stereo_ && uses_ss_ && !evidence_) throwConfigError("MetricMaps", "evidenceVoxelMap_count", "method ss: the map block must hold one lsm::CEvidenceVoxelMap");
	if (uses_ss_) voxels_.reset();	// not fed by ss: it would only be written out empty
	if (!uses_ss_) evidence_.reset();
	if (!safety_) throwConfigError("MetricMaps", "safetyGridMap_count", "the map block must hold one lsm::CSafetyGridMap");
	safety_->setLabelVoteDecay(p_.label_vote_decay);
}

MapBuilder::~MapBuilder() = default;

const mrpt::maps::CMetricMap& MapBuilder::model3D() const
{
	if (evidence_) return *evidence_;
	if (voxels_) return *voxels_;
	return *motion_;
}

void MapBuilder::process(const mrpt::obs::CObservation::Ptr& obs)
{
	if (!obs) return;
	last_obs_t_ = std::max(last_obs_t_, mrpt::Clock::toDouble(obs->timestamp));
	// Every observation goes to the pose source: it uses the scans and odometry, and the time of
	// the others to decide that a run has no laser (odometry fallback) or no pose source at all
	// (error, or [pose] trajectory_file). Stereo-only rawlogs would otherwise never decide.
	pose_->process(obs);
	if (auto st = std::dynamic_pointer_cast<mrpt::obs::CObservationStereoImages>(obs))
	{
		if (!p_.usesStereoLabel(st->sensorLabel)) return;
		const int frame = stereo_seen_++;
		if (!p_.processesFrame(frame)) return;
		auto* c = impl_->calib.get();
		if (c && !c->result)
		{
			calibrateWith(st);
			c->held.emplace_back(st, frame);
			if (static_cast<int>(c->held.size()) >= c->calibration.parameters().frames) finishCalibration();
		}
		else
			launch(st, frame);
	}
	flushPending(false);
}

void MapBuilder::launch(const std::shared_ptr<mrpt::obs::CObservationStereoImages>& st, int frame)
{
	const size_t w = static_cast<size_t>(frame) % last_jobs_.size();
	const auto prev = last_jobs_[w];
	last_jobs_[w] = std::async(std::launch::async, [this, st, prev, w] {
						if (prev.valid()) prev.wait();	// one frame at a time through each rectifier and matcher
						return prepareFrame(st, w);
					}).share();
	pending_.push_back({st, frame, mrpt::Clock::toDouble(st->timestamp), last_jobs_[w]});
}

void MapBuilder::calibrateWith(const std::shared_ptr<mrpt::obs::CObservationStereoImages>& st)
{
	auto& c = *impl_->calib;
	StageTimer::Scope s(timer_, "camera_calibration");
	st->imageLeft.forceLoad();
	if (st->hasImageRight) st->imageRight.forceLoad();
	try
	{
		const stereo::RectifiedStereoPair pair = c.rectifier.prepare(*st);
		cv::Mat disparity;
		c.matcher->setRig(pair.rig);
		c.matcher->compute(pair.left, pair.right, disparity);
		c.fits.push_back(c.calibration.fitFrame(disparity, pair.rig));
	}
	catch (const std::exception&)
	{
		// Bad input (a size mismatch, no calibration): no fit from this frame. Its own job meets the
		// same error when the frame's turn comes, after the frames before it are in the map.
	}
	st->imageLeft.unload();	 // external images: loaded again by the frame's own job
	st->imageRight.unload();
}

void MapBuilder::finishCalibration()
{
	auto& c = *impl_->calib;
	c.result = c.calibration.combine(c.fits);
	if (c.result->applied)
	{
		constexpr double kDeg = M_PI / 180.0;
		for (auto& w : impl_->workers) w.rectifier.setMountingCorrection(c.result->correction_pitch_deg * kDeg, c.result->correction_roll_deg * kDeg, c.result->correction_dz_m);
	}
	for (const auto& [st, frame] : c.held) launch(st, frame);
	c.held.clear();
}

const stereo::GroundCalibrationResult* MapBuilder::cameraCalibration() const
{
	return impl_->calib && impl_->calib->result ? &*impl_->calib->result : nullptr;
}

void MapBuilder::finish()
{
	if (impl_->calib && !impl_->calib->result) finishCalibration();	// a run shorter than the calibration's frames
	pose_->endOfObservations();
	flushPending(true);
	if (frame_poses_.empty()) return;
	if (since_safety_ > 0) runSafety(last_pose_, last_frame_);
}

void MapBuilder::flushPending(bool final)
{
	while (!pending_.empty())
	{
		// Look-ahead: the next frames' background jobs run while this one is processed.
		if (!final && pending_.size() <= static_cast<size_t>(p_.lookahead_frames)) return;
		const Pending f = pending_.front();
		const auto& traj = pose_->trajectory();
		const bool later_data = !traj.empty() && traj.back().t >= f.t;
		// Wait for the pose source: pose_wait_s, and while it has no pose at all, until it has
		// decided where poses come from (source_wait_s: odometry fallback, trajectory_file).
		const double wait_s = traj.empty() ? std::max(p_.pose_wait_s, pose_->parameters().source_wait_s) : p_.pose_wait_s;
		if (!later_data && !final && last_obs_t_ - f.t < wait_s) return;
		pending_.pop_front();
		const auto pose = pose_->poseAt(f.t);
		if (!pose)
		{
			if (f.prepared.valid()) f.prepared.wait();
			++frames_no_pose_;
			continue;
		}
		processFrame(f, *pose);
	}
}
}  // namespace lsm::pipeline
