#include "BuildReport.h"

#include <mrpt/maps/CMetricMap.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <ostream>

#include "lsm/core/FileUtils.h"
#include "lsm/eval/CellEvaluation.h"
#include "lsm/eval/CellReport.h"
#include "lsm/maps/CEvidenceVoxelMap.h"
#include "lsm/maps/CLogOddsVoxelMap.h"
#include "lsm/maps/CMotionDropOffGrid.h"
#include "lsm/safety/MotionFusion.h"
#include "lsm/maps/CSafetyGridMap.h"
#include "lsm/pipeline/MapBuilder.h"
#include "lsm/pipeline/RawlogSource.h"
#include "lsm/pose/PoseEstimator.h"
#include "lsm/stereo/GroundCalibration.h"
#include "lsm/pose/TrajectoryError.h"
#include "lsm/sim/GroundTruth.h"

namespace fs = std::filesystem;

namespace lsm::pipeline
{
namespace
{
nlohmann::json orNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

double median(std::vector<double> v)
{
	if (v.empty()) return std::nan("");
	std::sort(v.begin(), v.end());
	return v[v.size() / 2];
}

/** Drop-offs (gt/dropoffs.json): share of lip points with a BELOW_GROUND or DROP_OFF_EDGE cell
 * within `radius_m` in the map, per instance. */
nlohmann::json dropOffCoverage(const SafetyMapData& m, const SafetyMapData& gt, const TimedPoses& poses, int first_frame, const std::string& gt_dir,
							   double radius_m)
{
	const std::string path = (fs::path(gt_dir) / "dropoffs.json").string();
	nlohmann::json out = nlohmann::json::array();
	if (!fs::exists(path)) return out;
	const int r = static_cast<int>(std::ceil(radius_m / m.geom.resolution_m));
	for (const auto& d : sim::readDropOffs(path))
	{
		int hit = 0;
		int detected_frame = -1, visible_frame = -1;  // first hazard label near the lip; first sight of the lip
		for (const auto& p : d.polyline)
		{
			bool found = false;
			for (int dy = -r; dy <= r; ++dy)
				for (int dx = -r; dx <= r; ++dx)
				{
					if (std::hypot(dx, dy) * m.geom.resolution_m > radius_m) continue;
					const double x = p.x() + dx * m.geom.resolution_m, y = p.y() + dy * m.geom.resolution_m;
					if (const auto g = gt.geom.cellOf(x, y); g && !gt.first_frame.empty())
					{
						const int ff = gt.first_frame[gt.geom.linear(g->ix, g->iy)];
						if (ff >= 0 && (visible_frame < 0 || ff < visible_frame)) visible_frame = ff;
					}
					const auto c = m.geom.cellOf(x, y);
					if (!c) continue;
					const size_t i = m.geom.linear(c->ix, c->iy);
					const Label l = static_cast<Label>(m.labels[i]);
					if (l != Label::BelowGround && l != Label::DropOffEdge) continue;
					found = true;
					const int f = m.first_frame.empty() ? -1 : m.first_frame[i];
					if (f >= 0 && (detected_frame < 0 || f < detected_frame)) detected_frame = f;
				}
			hit += found;
		}
		nlohmann::json j = {{"id", d.id}, {"height_m", d.height_m}, {"lip_points", d.polyline.size()}, {"lip_points_within_0_15m", hit},
							{"detected", hit > 0}, {"first_visible_frame", visible_frame}, {"first_detected_frame", detected_frame}};
		// Latency (frames from first sight of the lip to its first hazard label) and detection
		// distance (robot to the nearest lip point at that frame), as in the 2008 paper's §VII.
		const int k = detected_frame - first_frame;
		if (detected_frame >= 0 && visible_frame >= 0 && k >= 0 && k < static_cast<int>(poses.size()))
		{
			double dist = 1e9;
			for (const auto& p : d.polyline) dist = std::min(dist, std::hypot(p.x() - poses[k].pose.x(), p.y() - poses[k].pose.y()));
			j["latency_frames"] = std::max(0, detected_frame - visible_frame);
			j["detection_distance_m"] = dist;
		}
		out.push_back(j);
	}
	return out;
}

/** Ramps: cells GROUND in both with a true slope >= 3 deg: median |slope error|. */
nlohmann::json rampSlopes(const SafetyMapData& m, const SafetyMapData& gt)
{
	std::vector<double> err;
	for (int iy = 0; iy < gt.geom.height; ++iy)
		for (int ix = 0; ix < gt.geom.width; ++ix)
		{
			const size_t i = gt.geom.linear(ix, iy);
			if (gt.labels[i] != code(Label::Ground) || gt.slope_deg.empty() || !(gt.slope_deg[i] >= 3.0f)) continue;
			const auto c = m.geom.cellOf(gt.geom.centreX(ix), gt.geom.centreY(iy));
			if (!c || m.labelAt(c->ix, c->iy) != Label::Ground) continue;
			const float s = m.slope_deg[m.geom.linear(c->ix, c->iy)];
			if (std::isfinite(s)) err.push_back(std::abs(s - gt.slope_deg[i]));
		}
	return {{"cells", err.size()}, {"median_abs_error_deg", orNull(median(err))}};
}

/** True when the robot drove at the lip: at some frame the lip point nearest to the robot lies within
 * 30 deg of its heading and 6 m, and the lip runs across the heading (more than 45 deg from it). The
 * paper's motion cue detects such frontal drop-offs only; lateral ones (a curb along the route) not. */
bool isFrontal(const sim::DropOffInstance& d, const TimedPoses& poses)
{
	if (d.polyline.size() < 2) return false;
	const Eigen::Vector2d dir = (d.polyline.back() - d.polyline.front()).normalized();
	for (const auto& tp : poses)
	{
		const Eigen::Vector2d p(tp.pose.x(), tp.pose.y()), h(std::cos(tp.pose.yaw()), std::sin(tp.pose.yaw()));
		if (std::abs(h.dot(dir)) > std::cos(M_PI / 4)) continue;  // lip along the heading: lateral
		for (const auto& q : d.polyline)
		{
			const Eigen::Vector2d v = q - p;
			if (v.norm() <= 6.0 && v.normalized().dot(h) >= std::cos(M_PI / 6)) return true;
		}
	}
	return false;
}

/** The motion grid's potential drop-offs against gt/dropoffs.json (2008 §VII, MD per drop-off): a
 * true drop-off is detected when a motion instance has a cell within 0.15 m of its lip; its
 * localization error is the median distance to the lip of the motion cells within 0.5 m of it;
 * a motion instance farther than 0.5 m from every lip is a false drop-off. */
nlohmann::json motionDropOffScore(const CMotionDropOffGrid& motion, const std::string& gt_dir, const TimedPoses& poses)
{
	const auto inst = safety::motionDropOffInstances(motion);
	const std::string path = (fs::path(gt_dir) / "dropoffs.json").string();
	const auto truth = fs::exists(path) ? sim::readDropOffs(path) : std::vector<sim::DropOffInstance>{};
	auto lipDistance = [](const sim::DropOffInstance& d, const Eigen::Vector2d& p) {
		double best = 1e9;
		for (size_t i = 0; i < d.polyline.size(); ++i)
		{
			// distance to the lip's polyline segments (a single point: to that point)
			const Eigen::Vector2d a = d.polyline[i], b = d.polyline[std::min(i + 1, d.polyline.size() - 1)];
			const Eigen::Vector2d ab = b - a;
			const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
			best = std::min(best, (a + t * ab - p).norm());
		}
		return best;
	};
	nlohmann::json per = nlohmann::json::array();
	std::vector<bool> near_truth(inst.size(), false);
	int detected = 0, frontal = 0, frontal_detected = 0;
	for (const auto& d : truth)
	{
		const bool is_frontal = isFrontal(d, poses);
		double nearest = 1e9;
		std::vector<double> err;
		for (size_t k = 0; k < inst.size(); ++k)
			for (const auto& c : inst[k].cell_centres)
			{
				const double e = lipDistance(d, c);
				nearest = std::min(nearest, e);
				if (e <= 0.5) err.push_back(e), near_truth[k] = true;
			}
		const bool hit = nearest <= 0.15;
		detected += hit;
		frontal += is_frontal;
		frontal_detected += is_frontal && hit;
		per.push_back({{"id", d.id}, {"height_m", d.height_m}, {"frontal", is_frontal}, {"detected", hit}, {"nearest_cell_m", orNull(nearest < 1e9 ? nearest : std::nan(""))},
					   {"localization_error_m", orNull(median(err))}});
	}
	const int false_dropoffs = static_cast<int>(std::count(near_truth.begin(), near_truth.end(), false));
	return {{"instances", inst.size()},		 {"true_dropoffs", truth.size()},			{"detected", detected},
			{"frontal", frontal},				 {"frontal_detected", frontal_detected}, {"false_dropoffs", false_dropoffs},
			{"per_dropoff", per}};
}

/** Latency: frames from a cell's first sight to its first correct unsafe label, over the cells
 * that end up correctly unsafe. */
nlohmann::json latency(const CSafetyGridMap& map, const SafetyMapData& gt)
{
	std::vector<double> lat;
	const auto& d = map.data();
	for (int iy = 0; iy < gt.geom.height; ++iy)
		for (int ix = 0; ix < gt.geom.width; ++ix)
		{
			const size_t i = gt.geom.linear(ix, iy);
			if (gt.first_frame.empty() || gt.first_frame[i] < 0 || !isUnsafe(static_cast<Label>(gt.labels[i]))) continue;
			const auto c = d.geom.cellOf(gt.geom.centreX(ix), gt.geom.centreY(iy));
			if (!c) continue;
			const size_t j = d.geom.linear(c->ix, c->iy);
			if (!isUnsafe(static_cast<Label>(d.labels[j])) || d.first_frame[j] < 0) continue;
			lat.push_back(std::max(0, d.first_frame[j] - gt.first_frame[i]));
		}
	return {{"cells", lat.size()}, {"median_frames", orNull(median(lat))}};
}
}  // namespace

BuildReport::BuildReport(const MapBuilder& mb, const BuildOptions& opt, const RawlogSource& src, const std::string& frame_error, double seconds,
						 const std::string& config_text, const SafetyMapData* gt)
{
	j_["tool"] = "lsm-build";
	j_["rawlog"] = opt.rawlog;
	j_["config_file"] = opt.config;
	j_["config"] = config_text;
	j_["method"] = mb.parameters().method;
	j_["stereo_frames_in_rawlog"] = mb.stereoFramesSeen();
	j_["frames_processed"] = mb.framesProcessed();
	j_["frames_without_pose"] = mb.framesWithoutPose();
	j_["disparity_valid_fraction_mean"] = mb.meanValidDisparity();
	j_["points_per_frame_mean"] = mb.meanPointsPerFrame();
	j_["stereo_search"] = {{"max_disparity_px", mb.maxDisparityPx()}, {"nearest_depth_m", mb.nearestDepthM()}};
	j_["seconds"] = seconds;
	j_["truncated"] = src.truncated();
	if (src.truncated()) j_["truncation"] = src.problem();
	if (!frame_error.empty()) j_["frame_error"] = frame_error;
	const auto& ps = mb.poseEstimator().statistics();
	j_["pose"] = {{"mode", pose::toString(mb.poseEstimator().effectiveMode())},
				  {"scans", ps.scans},
				  {"scans_matched", ps.scans_matched},
				  {"scans_corridor", ps.scans_corridor},
				  {"scans_open", ps.scans_open},
				  {"warnings", mb.poseEstimator().warnings()}};
	if (const auto* c = mb.cameraCalibration())
		j_["camera_calibration"] = {{"mode", c->mode},
									{"frames", c->frames},
									{"frames_fitted", c->frames_fitted},
									{"pitch_deg", c->pitch_deg},
									{"roll_deg", c->roll_deg},
									{"height_m", c->dz_m},
									{"pitch_spread_deg", c->pitch_spread_deg},
									{"roll_spread_deg", c->roll_spread_deg},
									{"correction", {{"pitch_deg", c->correction_pitch_deg}, {"roll_deg", c->correction_roll_deg}, {"height_m", c->correction_dz_m}}},
									{"applied", c->applied},
									{"reason", c->reason}};
	if (const auto* v = mb.voxelMap()) j_["voxel_map"] = {{"occupied_voxels", v->countOccupied()}, {"memory_bytes", v->memoryBytes()}};
	if (const auto* e = mb.evidenceMap()) j_["evidence_map"] = {{"occupied_horizontal", e->countOccupied(EvidenceGrid::Horizontal)}, {"occupied_vertical", e->countOccupied(EvidenceGrid::Vertical)}, {"memory_bytes", e->memoryBytes()}};
	if (const auto* g = mb.motionGrid()) j_["motion_grid"] = {{"frames", g->frames()}, {"occluding_edges", mb.occludingEdges()}};
	addTiming(mb);
	if (gt) addGroundTruth(mb, opt, *gt);
}

void BuildReport::addTiming(const MapBuilder& mb)
{
	nlohmann::json t;
	for (const auto& s : mb.timer().stages())
	{
		const auto st = mb.timer().stats(s);
		t[s] = {{"count", st.count}, {"median_ms", st.median_ms}, {"p95_ms", st.p95_ms}, {"mean_ms", st.mean_ms}, {"max_ms", st.max_ms}};
	}
	j_["timing"] = t;
	const auto total = mb.timer().stats("frame_total");
	j_["frames_per_second_median"] = total.median_ms > 0 ? 1000.0 / total.median_ms : 0.0;
	// First-labelled frame of the cells of each label in the final map.
	nlohmann::json first;
	const auto& d = mb.safetyMap().data();
	for (int l = 1; l < kNumLabels; ++l)
	{
		std::vector<double> f;
		for (size_t i = 0; i < d.labels.size(); ++i)
			if (d.labels[i] == l && d.first_frame[i] >= 0) f.push_back(d.first_frame[i]);
		first[labelName(static_cast<Label>(l))] = {{"cells", f.size()}, {"median_first_frame", orNull(median(f))}};
	}
	j_["first_labelled_frame"] = first;
}

void BuildReport::addGroundTruth(const MapBuilder& mb, const BuildOptions& opt, SafetyMapData gt)
{
	const SafetyMapData& m = mb.safetyMap().data();
	// A run that stops before the route's end (--frames A:B) is scored on the cells the truth has
	// seen by its last frame: the rest of the route's cells would count as missed.
	const int last = mb.lastFrame();
	std::string scored_note;
	if (last >= 0 && last < gt.frames - 1 && gt.first_frame.size() == gt.visible.size())
	{
		long cut = 0;
		for (size_t i = 0; i < gt.visible.size(); ++i)
			if (gt.visible[i] && (gt.first_frame[i] < 0 || gt.first_frame[i] > last)) gt.visible[i] = 0, ++cut;
		j_["scored_until_frame"] = last;
		scored_note = "scored: the cells the ground truth first sees by frame " + std::to_string(last) + " (" + std::to_string(cut) +
				  " cells seen later left out)\n";
	}
	eval::CellReport rep;
	rep.add({mb.parameters().method, opt.out_dir, opt.gt_dir, eval::evaluateCells(m, gt)});
	j_["metrics"] = nlohmann::json::parse(rep.jsonText())["runs"][0];
	table_ = rep.tableText() + scored_note;
	j_["ramps"] = rampSlopes(m, gt);
	j_["dropoffs"] = dropOffCoverage(m, gt, mb.framePoses(), mb.parameters().first_frame, opt.gt_dir, 0.15);
	if (const auto* motion = mb.motionGrid()) j_["md_dropoffs"] = motionDropOffScore(*motion, opt.gt_dir, mb.framePoses());
	j_["latency"] = latency(mb.safetyMap(), gt);
	const std::string tum = (fs::path(opt.gt_dir) / "trajectory.tum").string();
	if (fs::exists(tum))
	{
		const auto truth = readTum(tum);
		const auto a = pose::ate(mb.framePoses(), truth);
		j_["pose"]["ate"] = {{"rmse_m", a.rmse_m}, {"mean_m", a.mean_m}, {"max_m", a.max_m}, {"n", a.n}};
		table_ += "pose ATE (" + std::string(pose::toString(mb.poseEstimator().effectiveMode())) + "): rmse " + std::to_string(a.rmse_m) +
			" m, max " + std::to_string(a.max_m) + " m over " + std::to_string(a.n) + " frames\n";
	}
}

void BuildReport::write(const std::string& dir, std::ostream& out) const
{
	writeTextFileAtomically((fs::path(dir) / "report.json").string(), j_.dump(2) + "\n");
	if (!table_.empty()) out << table_;
}
}  // namespace lsm::pipeline
