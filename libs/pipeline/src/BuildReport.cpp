#include "BuildReport.h"

#include <mrpt/maps/CMetricMap.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <ostream>

#include "lsm/core/FileUtils.h"
#include "lsm/eval/CellEvaluation.h"
#include "lsm/eval/CellReport.h"
#include "lsm/maps/CLogOddsVoxelMap.h"
#include "lsm/maps/CSafetyGridMap.h"
#include "lsm/pipeline/MapBuilder.h"
#include "lsm/pipeline/RawlogSource.h"
#include "lsm/pose/PoseEstimator.h"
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
nlohmann::json dropOffCoverage(const SafetyMapData& m, const std::string& gt_dir, double radius_m)
{
	const std::string path = (fs::path(gt_dir) / "dropoffs.json").string();
	nlohmann::json out = nlohmann::json::array();
	if (!fs::exists(path)) return out;
	const int r = static_cast<int>(std::ceil(radius_m / m.geom.resolution_m));
	for (const auto& d : sim::readDropOffs(path))
	{
		int hit = 0;
		for (const auto& p : d.polyline)
		{
			bool found = false;
			for (int dy = -r; dy <= r && !found; ++dy)
				for (int dx = -r; dx <= r && !found; ++dx)
				{
					if (std::hypot(dx, dy) * m.geom.resolution_m > radius_m) continue;
					const Label l = m.labelAtPoint(p.x() + dx * m.geom.resolution_m, p.y() + dy * m.geom.resolution_m);
					found = l == Label::BelowGround || l == Label::DropOffEdge;
				}
			hit += found;
		}
		out.push_back({{"id", d.id}, {"height_m", d.height_m}, {"lip_points", d.polyline.size()}, {"lip_points_within_0_15m", hit},
					   {"detected", hit > 0}});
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
						 const std::string& config_text)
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
	j_["voxel_map"] = {{"occupied_voxels", mb.voxelMap().countOccupied()}, {"memory_bytes", mb.voxelMap().memoryBytes()}};
	addTiming(mb);
	if (!opt.gt_dir.empty()) addGroundTruth(mb, opt);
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

void BuildReport::addGroundTruth(const MapBuilder& mb, const BuildOptions& opt)
{
	const SafetyMapData gt = readSafetyMap(opt.gt_dir);
	const SafetyMapData& m = mb.safetyMap().data();
	eval::CellReport rep;
	rep.add({mb.parameters().method, opt.out_dir, opt.gt_dir, eval::evaluateCells(m, gt)});
	j_["metrics"] = nlohmann::json::parse(rep.jsonText())["runs"][0];
	table_ = rep.tableText();
	j_["ramps"] = rampSlopes(m, gt);
	j_["dropoffs"] = dropOffCoverage(m, opt.gt_dir, 0.15);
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
