// DisparityEvaluation: bad-pixel and D1 scoring, timed matcher runs, scene configurations.
#include "lsm/eval/DisparityEvaluation.h"

#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/poses/CPose3DQuat.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "lsm/stereo/DisparityAlgorithm.h"
#include "lsm/stereo/StereoRig.h"

namespace lsm::eval
{
namespace
{
void checkInputs(const cv::Mat& est, const cv::Mat& gt, const cv::Mat& mask)
{
	if (est.type() != CV_32FC1 || gt.type() != CV_32FC1) throw std::invalid_argument("disparity evaluation: estimate and ground truth must be CV_32FC1");
	if (est.size() != gt.size())
		throw std::invalid_argument("disparity evaluation: estimate is " + std::to_string(est.cols) + "x" + std::to_string(est.rows) +
									" but the ground truth is " + std::to_string(gt.cols) + "x" + std::to_string(gt.rows));
	if (!mask.empty() && (mask.type() != CV_8UC1 || mask.size() != gt.size()))
		throw std::invalid_argument("disparity evaluation: the mask must be CV_8UC1 of the ground truth's size");
}

/** Scores every pixel with known ground truth inside the mask; `isBad(err, gt)` decides. */
template <typename IsBad>
DisparityScore score(const cv::Mat& est, const cv::Mat& gt, const cv::Mat& mask, IsBad isBad)
{
	checkInputs(est, gt, mask);
	DisparityScore s;
	for (int r = 0; r < gt.rows; ++r)
	{
		const float* g = gt.ptr<float>(r);
		const float* e = est.ptr<float>(r);
		const uint8_t* m = mask.empty() ? nullptr : mask.ptr<uint8_t>(r);
		for (int c = 0; c < gt.cols; ++c)
		{
			if (!(g[c] > 0) || (m && m[c] != 255)) continue;
			++s.evaluated;
			if (!(e[c] >= 0))  // missing estimate (negative or NaN)
			{
				++s.missing, ++s.bad;
				continue;
			}
			const double signed_err = static_cast<double>(e[c]) - g[c], err = std::abs(signed_err);
			s.abs_error_sum_px += err;
			s.signed_error_sum_px += signed_err;
			if (isBad(err, static_cast<double>(g[c]))) ++s.bad;
		}
	}
	return s;
}
}  // namespace

void DisparityScore::add(const DisparityScore& o)
{
	evaluated += o.evaluated;
	bad += o.bad;
	missing += o.missing;
	abs_error_sum_px += o.abs_error_sum_px;
	signed_error_sum_px += o.signed_error_sum_px;
}

DisparityScore DisparityEvaluation::scoreBadPixels(const cv::Mat& est, const cv::Mat& gt, const cv::Mat& mask) const
{
	const double t = params.bad_threshold_px;
	if (!(t > 0)) throw std::invalid_argument("disparity evaluation: the bad-pixel threshold must be > 0 px");
	return score(est, gt, mask, [t](double err, double) { return err > t; });
}

DisparityScore DisparityEvaluation::scoreD1(const cv::Mat& est, const cv::Mat& gt) const
{
	const double a = params.d1_abs_px, rel = params.d1_rel;
	return score(est, gt, cv::Mat(), [a, rel](double err, double g) { return err > a && err > rel * g; });
}

MiddleburyScores DisparityEvaluation::scoreMiddlebury(const cv::Mat& est, const MiddleburyScene& s) const
{
	MiddleburyScores out;
	out.nonocc = scoreBadPixels(est, s.gt_px, s.nonocc);
	out.all = scoreBadPixels(est, s.gt_px, s.all);
	out.disc = scoreBadPixels(est, s.gt_px, s.disc);
	return out;
}

KittiScores DisparityEvaluation::scoreKitti(const cv::Mat& est, const cv::Mat& gt_occ, const cv::Mat& gt_noc) const
{
	KittiScores out;
	out.all = scoreD1(est, gt_occ);
	if (!gt_noc.empty()) out.noc = scoreD1(est, gt_noc);
	return out;
}

MiddleburyRun DisparityEvaluation::runMiddlebury(stereo::DisparityAlgorithm& alg, const MiddleburyScene& s, int repeat, cv::Mat* disparity_px) const
{
	if (s.left.empty() || s.right.empty()) throw std::invalid_argument("scene '" + s.dir + "' was read without its images");
	repeat = std::max(1, repeat);
	if (s.has_rig)
	{
		stereo::StereoRig rig;
		rig.width = s.left.cols, rig.height = s.left.rows;
		rig.fx = s.rig_intrinsics[0], rig.fy = s.rig_intrinsics[1], rig.cx = s.rig_intrinsics[2], rig.cy = s.rig_intrinsics[3], rig.baseline_m = s.rig_intrinsics[4];
		const double* q = s.rig_pose;
		rig.T_robot_cam = mrpt::poses::CPose3D(mrpt::poses::CPose3DQuat(q[0], q[1], q[2], mrpt::math::CQuaternionDouble(q[3], q[4], q[5], q[6])));
		alg.setRig(rig);
	}
	std::vector<double> times;
	cv::Mat d;
	for (int i = 0; i < repeat; ++i)
	{
		const auto t0 = std::chrono::steady_clock::now();
		alg.compute(s.left, s.right, d);
		times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
	}
	if (d.type() != CV_32FC1 || d.size() != s.gt_px.size())
		throw std::runtime_error("method '" + alg.name() + "' returned a disparity image that is not CV_32FC1 of the left image's size on '" + s.dir + "'");
	std::nth_element(times.begin(), times.begin() + times.size() / 2, times.end());
	MiddleburyRun run;
	run.scene = s.name;
	run.width = s.gt_px.cols, run.height = s.gt_px.rows, run.ndisp = s.ndisp;
	run.time_ms = times[times.size() / 2];
	run.scores = scoreMiddlebury(d, s);
	if (disparity_px) *disparity_px = d;
	return run;
}

std::unique_ptr<mrpt::config::CConfigFileMemory> DisparityEvaluation::sceneConfig(const mrpt::config::CConfigFileBase& cfg, const std::string& section,
																					int ndisp, const std::vector<std::pair<std::string, std::string>>& overrides)
{
	auto out = std::make_unique<mrpt::config::CConfigFileMemory>();
	std::vector<std::string> sections, keys;
	cfg.getAllSections(sections);
	for (const std::string& sec : sections)
	{
		cfg.getAllKeys(sec, keys);
		for (const std::string& k : keys) out->write(sec, k, cfg.read_string(sec, k, ""));
	}
	if (ndisp > 0)
		for (const std::string& sec : sections)
			if (cfg.keyExists(sec, "num_disparities")) out->write(sec, "num_disparities", std::to_string((ndisp + 15) / 16 * 16));
	for (const auto& [k, v] : overrides)
	{
		const size_t slash = k.find('/');
		if (slash == std::string::npos) out->write(section, k, v);
		else
		{
			// A misspelt section would be written and never read.
			const std::string sec = k.substr(0, slash);
			// (the method's own section and the one SS reads its initial matcher from may be absent: defaults)
			const bool read = sec == section || sec == cfg.read_string(section, "initial_section", "stereo_cs");
			if (!read && std::find(sections.begin(), sections.end(), sec) == sections.end())
				throw std::runtime_error("--set '" + k + "=" + v + "': the configuration has no section [" + sec + "]");
			out->write(sec, k.substr(slash + 1), v);
		}
	}
	return out;
}

}  // namespace lsm::eval
