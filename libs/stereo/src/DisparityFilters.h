#pragma once
/** @file DisparityFilters.h (private)
 * Post-processing of OpenCV fixed-point disparity maps (CV_16SC1, disparity x16), shared by the
 * matchers of CorrelationStereo. `invalid16` is the value an invalid pixel holds; every function
 * treats any value below `min16` (the smallest valid fixed-point disparity) as invalid.
 */
#include <cstdint>
#include <opencv2/core.hpp>

namespace lsm::stereo::detail
{
/** Keeps a left pixel x only if the right-view disparity dR at x - dL(x) (rounded) is valid and
 * |dL(x) - dR| <= max_diff16. dR: CV_16SC1 right-view disparity of the same pair. */
void leftRightCheck(cv::Mat& dispL16, const cv::Mat& dispR16, int max_diff16, int16_t min16, int16_t invalid16);

/** Invalidates pixels whose mean |I(x+1) - I(x-1)| / 2 over a block x block window of `grey`
 * (CV_8UC1) is below `min_texture` grey levels per pixel. */
void textureFilter(const cv::Mat& grey, int block, double min_texture, cv::Mat& disp16, int16_t invalid16);

/** Match confidence: invalidates a pixel when the zero-mean normalized cross-correlation between
 * the grey left image and the grey right image warped into the left view by each valid pixel's own
 * disparity (linear interpolation), over the valid pixels of a window x window neighbourhood, is
 * below min_zncc, or when fewer than min_support of those pixels are valid, or the window is flat.
 * Texture-less regions with sensor noise (sky, blank walls) receive disparities that semi-global
 * smoothing carries in from their neighbours; the two views' noise there is independent, so the
 * correlation is near 0, while a real match of a textured surface correlates. */
void correlationFilter(const cv::Mat& grey_left, const cv::Mat& grey_right, int window, double min_zncc, int min_support, cv::Mat& disp16, int16_t min16,
					   int16_t invalid16);

/** Every pixel of `disp16` below min16 takes 2x the value of pixel (r/2, c/2) of `coarse16` (the
 * half-resolution map) when that one is >= coarse_min16. */
void fillFromHalfResolution(cv::Mat& disp16, const cv::Mat& coarse16, int16_t min16, int16_t coarse_min16);

/** Fixed point -> DisparityAlgorithm encoding: CV_32FC1 pixels, kInvalidDisparity below min16. */
void toFloatDisparity(const cv::Mat& disp16, int16_t min16, cv::Mat& disparity_px);

}  // namespace lsm::stereo::detail
