#include "lsm/stereo/GroundCalibration.h"

#include <mrpt/config/CConfigFileBase.h>

#include <algorithm>
#include <cmath>

#include "lsm/core/Params.h"
#include "lsm/stereo/DisparityToPoints.h"
#include "lsm/stereo/PlaneModels.h"

namespace lsm::stereo
{
namespace
{
constexpr double kDeg = M_PI / 180.0;
constexpr int kRansacIterations = 200;

double median(std::vector<double> v)
{
	if (v.empty()) return 0.0;
	const size_t m = v.size() / 2;
	std::nth_element(v.begin(), v.begin() + m, v.end());
	if (v.size() % 2) return v[m];
	return 0.5 * (v[m] + *std::max_element(v.begin(), v.begin() + m));
}

double medianAbsDeviation(const std::vector<double>& v, double med)
{
	std::vector<double> d;
	d.reserve(v.size());
	for (double x : v) d.push_back(std::abs(x - med));
	return median(d);
}

}  // namespace

void GroundCalibration::Parameters::loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section)
{
	requireKnownKeys(cfg, section,
					 {"mode", "frames", "min_x_m", "max_x_m", "half_width_m", "z_band_m", "inlier_m", "sample_step_px", "updown_check", "sgbm_mode", "min_points", "min_inlier_fraction",
					  "min_frames", "max_spread_deg", "max_correction_deg", "max_height_correction_m", "dead_band_deg", "dead_band_m"});
	LSM_LOAD_PARAM(mode);
	LSM_LOAD_PARAM(frames);
	LSM_LOAD_PARAM(min_x_m);
	LSM_LOAD_PARAM(max_x_m);
	LSM_LOAD_PARAM(half_width_m);
	LSM_LOAD_PARAM(z_band_m);
	LSM_LOAD_PARAM(inlier_m);
	LSM_LOAD_PARAM(sample_step_px);
	LSM_LOAD_PARAM(updown_check);
	LSM_LOAD_PARAM(sgbm_mode);
	LSM_LOAD_PARAM(min_points);
	LSM_LOAD_PARAM(min_inlier_fraction);
	LSM_LOAD_PARAM(min_frames);
	LSM_LOAD_PARAM(max_spread_deg);
	LSM_LOAD_PARAM(max_correction_deg);
	LSM_LOAD_PARAM(max_height_correction_m);
	LSM_LOAD_PARAM(dead_band_deg);
	LSM_LOAD_PARAM(dead_band_m);
	validate(section);
}

void GroundCalibration::Parameters::saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const
{
	MRPT_SAVE_CONFIG_VAR_COMMENT(mode, "off | report | correct");
	MRPT_SAVE_CONFIG_VAR_COMMENT(frames, "first stereo frames measured");
	MRPT_SAVE_CONFIG_VAR_COMMENT(min_x_m, "ground box ahead of the robot, near end [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(max_x_m, "ground box, far end [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(half_width_m, "ground box, half width [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(z_band_m, "ground box, +- around z = 0 [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(inlier_m, "RANSAC inlier distance [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(sample_step_px, "every n-th disparity row and column");
	MRPT_SAVE_CONFIG_VAR_COMMENT(updown_check, "the fit's matcher also matches upside down ([stereo_cs] updown_check)");
	MRPT_SAVE_CONFIG_VAR_COMMENT(sgbm_mode, "the fit's SGBM mode (empty = [stereo_cs]'s): sgbm | hh | 3way | hh4");
	MRPT_SAVE_CONFIG_VAR_COMMENT(min_points, "inliers a frame needs");
	MRPT_SAVE_CONFIG_VAR_COMMENT(min_inlier_fraction, "inlier share a frame needs");
	MRPT_SAVE_CONFIG_VAR_COMMENT(min_frames, "fitted frames needed");
	MRPT_SAVE_CONFIG_VAR_COMMENT(max_spread_deg, "frames disagreeing more: not applied [deg]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(max_correction_deg, "larger corrections: not applied [deg]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(max_height_correction_m, "larger height corrections: not applied [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(dead_band_deg, "smaller pitch/roll corrections (and dead_band_m): nothing to correct [deg]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(dead_band_m, "smaller height corrections: nothing to correct [m]");
}

void GroundCalibration::Parameters::validate(const std::string& section) const
{
	if (!sgbm_mode.empty()) requireOneOf(section, "sgbm_mode", sgbm_mode, {"sgbm", "hh", "3way", "hh4"});  // as [stereo_cs]'s
	if (mode != "off" && mode != "report" && mode != "correct") throwConfigError(section, "mode", "unknown mode '" + mode + "' (available: off, report, correct)");
	requireInRange(section, "frames", frames, 1, 100);
	requireInRange(section, "min_x_m", min_x_m, 0.0, 100.0);
	requireInRange(section, "max_x_m", max_x_m, min_x_m + 1e-6, 100.0);
	requireInRange(section, "half_width_m", half_width_m, 1e-3, 100.0);
	requireInRange(section, "z_band_m", z_band_m, 1e-3, 10.0);
	requireInRange(section, "inlier_m", inlier_m, 1e-4, 1.0);
	requireInRange(section, "sample_step_px", sample_step_px, 1, 64);
	requireInRange(section, "min_points", min_points, 3, 10000000);
	requireInRange(section, "min_inlier_fraction", min_inlier_fraction, 0.0, 1.0);
	requireInRange(section, "min_frames", min_frames, 1, frames);
	requireInRange(section, "max_spread_deg", max_spread_deg, 0.0, 90.0);
	requireInRange(section, "max_correction_deg", max_correction_deg, 0.0, 45.0);
	requireInRange(section, "max_height_correction_m", max_height_correction_m, 0.0, 10.0);
	requireInRange(section, "dead_band_deg", dead_band_deg, 0.0, 45.0);
	requireInRange(section, "dead_band_m", dead_band_m, 0.0, 10.0);
}

GroundCalibration::GroundCalibration(const Parameters& p) : p_(p) { p_.validate(); }

GroundFrameFit GroundCalibration::fitFrame(const cv::Mat& disparity_px, const StereoRig& rig) const
{
	GroundFrameFit out;
	DisparityToPoints::Parameters dp;
	dp.step_px = p_.sample_step_px;
	dp.min_range_m = 0.0;
	dp.max_range_m = std::hypot(p_.max_x_m + std::abs(rig.T_robot_cam.x()), p_.half_width_m, rig.T_robot_cam.z() + p_.z_band_m) + 1.0;
	StereoPoints sp;
	DisparityToPoints(dp).compute(disparity_px, rig, rig.T_robot_cam, sp);
	// z ~ a x + b y + c over the box's points: the shared robust fit (RANSAC, then IRLS with Tukey
	// weights; deterministic), the SS plane fits' own.
	std::vector<float> g, z;
	for (const auto& q : sp.points)
		if (q.x >= p_.min_x_m && q.x <= p_.max_x_m && std::abs(q.y) <= p_.half_width_m && std::abs(q.z) <= p_.z_band_m)
			g.insert(g.end(), {q.x, q.y, 1.0f}), z.push_back(q.z);
	out.points = static_cast<int>(z.size());
	PlaneFitSettings fs;
	fs.inlier_px = p_.inlier_m;	 // residual units: metres here
	fs.ransac_iterations = kRansacIterations;
	fs.min_points = std::max(3, p_.min_points);
	fs.min_inlier_fraction = 0;	 // judged below
	const auto fit = fitPlaneRobust(g, z, {true, true, true}, fs, 12345);
	if (!fit) return out;
	const double a = fit->theta[0], b = fit->theta[1], c = fit->theta[2];
	double sse = 0;
	for (size_t i = 0; i < z.size(); ++i)
	{
		const double e = z[i] - a * g[3 * i] - b * g[3 * i + 1] - c;
		if (std::abs(e) <= p_.inlier_m) sse += e * e, ++out.inliers;
	}
	out.rms_m = std::sqrt(sse / std::max(1, out.inliers));
	out.pitch_rad = std::atan2(a, std::sqrt(1 + b * b));
	out.roll_rad = std::atan2(-b, 1.0);
	const auto& C = rig.T_robot_cam;
	out.dz_m = (C.z() - a * C.x() - b * C.y() - c) / std::sqrt(1 + a * a + b * b) - C.z();
	out.ok = out.inliers >= p_.min_points && out.inliers >= p_.min_inlier_fraction * out.points;
	return out;
}

GroundCalibrationResult GroundCalibration::combine(const std::vector<GroundFrameFit>& fits) const
{
	GroundCalibrationResult r;
	r.mode = p_.mode;
	r.frames = static_cast<int>(fits.size());
	std::vector<double> pitch, roll, dz;
	for (const auto& f : fits)
		if (f.ok) pitch.push_back(f.pitch_rad / kDeg), roll.push_back(f.roll_rad / kDeg), dz.push_back(f.dz_m);
	r.frames_fitted = static_cast<int>(pitch.size());
	if (r.frames_fitted == 0)
	{
		r.reason = "no frame showed enough floor ahead of the robot";
		return r;
	}
	r.pitch_deg = median(pitch), r.roll_deg = median(roll), r.dz_m = median(dz);
	r.pitch_spread_deg = medianAbsDeviation(pitch, r.pitch_deg), r.roll_spread_deg = medianAbsDeviation(roll, r.roll_deg);
	char buf[300];
	// Each angle is corrected on its own when it is beyond the dead band and the frames agree on
	// it (a narrow view measures roll worse than pitch); the height with them, or alone beyond
	// its dead band.
	const bool pitch_on = std::abs(r.pitch_deg) > p_.dead_band_deg && r.pitch_spread_deg <= p_.max_spread_deg;
	const bool roll_on = std::abs(r.roll_deg) > p_.dead_band_deg && r.roll_spread_deg <= p_.max_spread_deg;
	const bool noisy = (std::abs(r.pitch_deg) > p_.dead_band_deg && !pitch_on) || (std::abs(r.roll_deg) > p_.dead_band_deg && !roll_on);
	if (r.frames_fitted < p_.min_frames)
		std::snprintf(buf, sizeof(buf), "only %d of %d frames showed enough floor (min_frames %d)", r.frames_fitted, r.frames, p_.min_frames);
	else if (std::max(std::abs(r.pitch_deg), std::abs(r.roll_deg)) > p_.max_correction_deg || std::abs(r.dz_m) > p_.max_height_correction_m)
		std::snprintf(buf, sizeof(buf), "larger than max_correction_deg %.1f / max_height_correction_m %.2f: the floor ahead may not be the robot's",
					  p_.max_correction_deg, p_.max_height_correction_m);
	else if (!pitch_on && !roll_on && (noisy || std::abs(r.dz_m) <= p_.dead_band_m))
	{
		if (noisy)
			std::snprintf(buf, sizeof(buf), "the frames disagree (spread pitch %.2f, roll %.2f deg > max_spread_deg %.2f)", r.pitch_spread_deg, r.roll_spread_deg,
						  p_.max_spread_deg);
		else
			std::snprintf(buf, sizeof(buf), "within the dead band (%.2f deg, %.3f m): the recorded mounting agrees with the floor", p_.dead_band_deg, p_.dead_band_m);
	}
	else
	{
		r.applied = p_.mode == "correct";
		r.correction_pitch_deg = pitch_on ? r.pitch_deg : 0.0;
		r.correction_roll_deg = roll_on ? r.roll_deg : 0.0;
		r.correction_dz_m = r.dz_m;
		std::snprintf(buf, sizeof(buf), "%s%s%s%s", r.applied ? "applied to every frame of the run" : "mode report: not applied",
					  pitch_on && roll_on ? "" : pitch_on ? " (pitch and height; roll " : roll_on ? " (roll and height; pitch " : " (height only; angles ",
					  pitch_on && roll_on ? "" : noisy ? "too noisy" : "within the dead band", pitch_on && roll_on ? "" : ")");
	}
	r.reason = buf;
	return r;
}

}  // namespace lsm::stereo
