#pragma once
// Synthetic stereo pairs and Middlebury loading shared by the stereo tests and the benchmark.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace lsm::stereo::testdata
{
/** Band-limited random texture: uniform noise in [0, 255], Gaussian-blurred with `sigma_px`, then
 * stretched to mean 128 and standard deviation `contrast`. Deterministic in `seed`. */
inline cv::Mat randomTexture(int width, int height, double sigma_px, double contrast, uint64_t seed)
{
	cv::Mat noise(height, width, CV_32FC1);
	cv::RNG rng(seed);
	rng.fill(noise, cv::RNG::UNIFORM, 0.0, 255.0);
	if (sigma_px > 0) cv::GaussianBlur(noise, noise, cv::Size(0, 0), sigma_px, sigma_px, cv::BORDER_REFLECT);
	cv::Scalar mean, stddev;
	cv::meanStdDev(noise, mean, stddev);
	cv::Mat out;
	noise.convertTo(out, CV_8UC1, contrast / stddev[0], 128.0 - mean[0] * contrast / stddev[0]);
	return out;
}

/** A rectified pair of one fronto-parallel textured plane at constant disparity `d_px`:
 * left(c) = scene(c), right(c) = scene(c + d_px), so left column c matches right column c - d_px. */
struct ShiftedPair
{
	cv::Mat left, right;
};
inline ShiftedPair shiftedPair(const cv::Mat& scene_wide, int width, int d_px)
{
	return {scene_wide.colRange(0, width).clone(), scene_wide.colRange(d_px, width + d_px).clone()};
}

/** Grey -> BGR (the DisparityAlgorithm contract takes colour images). */
inline cv::Mat bgr(const cv::Mat& grey)
{
	cv::Mat out;
	cv::cvtColor(grey, out, cv::COLOR_GRAY2BGR);
	return out;
}

/** Fraction of pixels of `disparity_px` inside `roi` that are valid (>= 0), and, of those, within
 * `tol_px` of `expected_px`. */
struct RoiStats
{
	double valid = 0;	 //!< valid / all
	double correct = 0;	 //!< valid and within tolerance / all
	double median = -1;	 //!< median of the valid values (-1 if none)
};
inline RoiStats roiStats(const cv::Mat& disparity_px, const cv::Rect& roi, double expected_px, double tol_px = 1.0)
{
	RoiStats s;
	std::vector<float> vals;
	for (int r = roi.y; r < roi.y + roi.height; ++r)
		for (int c = roi.x; c < roi.x + roi.width; ++c)
		{
			const float d = disparity_px.at<float>(r, c);
			if (!(d >= 0)) continue;
			vals.push_back(d);
			if (std::abs(d - expected_px) <= tol_px) s.correct += 1;
		}
	const double n = static_cast<double>(roi.area());
	s.valid = vals.size() / n;
	s.correct /= n;
	if (!vals.empty())
	{
		std::nth_element(vals.begin(), vals.begin() + vals.size() / 2, vals.end());
		s.median = vals[vals.size() / 2];
	}
	return s;
}

/** One Middlebury v2 scene (see /work/shared/data/README.md). */
struct MiddleburyScene
{
	cv::Mat left, right;  //!< BGR
	cv::Mat gt_px;	//!< CV_32F ground-truth disparity [px]; 0 = unknown
	cv::Mat nonocc;	 //!< CV_8U evaluation mask (non-zero = evaluated)
	int ndisp = 0;	//!< disparities searched by the benchmark (0 .. ndisp-1)
};
inline MiddleburyScene loadMiddlebury(const std::string& dir)
{
	MiddleburyScene s;
	s.left = cv::imread(dir + "/imL.png", cv::IMREAD_COLOR);
	s.right = cv::imread(dir + "/imR.png", cv::IMREAD_COLOR);
	const cv::Mat gt8 = cv::imread(dir + "/groundtruth.png", cv::IMREAD_GRAYSCALE);
	s.nonocc = cv::imread(dir + "/nonocc.png", cv::IMREAD_GRAYSCALE);
	std::ifstream info(dir + "/info.txt");
	double scale = 0;
	info >> scale >> s.ndisp;
	if (s.left.empty() || s.right.empty() || gt8.empty() || s.nonocc.empty() || !(scale > 0) || s.ndisp <= 0)
		throw std::runtime_error("cannot read Middlebury scene " + dir);
	gt8.convertTo(s.gt_px, CV_32F, 1.0 / scale);
	return s;
}

/** Middlebury bad-pixel rate [%]: pixels of the mask with known ground truth whose estimate is
 * missing or off by more than `threshold_px`. */
inline double badPixelRate(const cv::Mat& disparity_px, const MiddleburyScene& s, double threshold_px = 1.0)
{
	long n = 0, bad = 0;
	for (int r = 0; r < s.gt_px.rows; ++r)
		for (int c = 0; c < s.gt_px.cols; ++c)
		{
			const float g = s.gt_px.at<float>(r, c);
			if (!s.nonocc.at<uint8_t>(r, c) || !(g > 0)) continue;
			++n;
			const float d = disparity_px.at<float>(r, c);
			if (!(d >= 0) || std::abs(d - g) > threshold_px) ++bad;
		}
	return n ? 100.0 * bad / n : 100.0;
}

}  // namespace lsm::stereo::testdata
