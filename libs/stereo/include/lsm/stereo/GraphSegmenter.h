#pragma once
/** @file GraphSegmenter.h
 * Felzenszwalb-Huttenlocher graph-based colour segmentation (IJCV 2004), step (i) of segmentation
 * stereo, with two interchangeable backends:
 *  - XImgProc: OpenCV's cv::ximgproc::segmentation::GraphSegmentation (the library baseline);
 *  - Own: the same algorithm with the same smoothing (float image, cv::GaussianBlur with sigma),
 *    the same edge weights (Euclidean colour distance on the 4-neighbourhood, computed as
 *    ximgproc does), the same merge rule (w <= Int(C) + k/|C| for both components) and the same
 *    small-component pass and label numbering (raster order of first pixel), but each edge once
 *    (ximgproc stores both directions) and sorted by a stable radix sort on the float bits instead
 *    of std::sort. Partitions differ only where equal-weight edges are processed in another order
 *    (measured agreement in bench_stereo and tests/stereo).
 *
 * Output: CV_32SC1 labels 0 .. n-1, same size as the input.
 * Thread safety: segment() is const; no shared state (one scratch buffer set per call).
 */
#include <opencv2/core.hpp>
#include <string>

namespace lsm::stereo
{
class GraphSegmenter
{
   public:
	enum class Backend
	{
		XImgProc,  //!< cv::ximgproc::segmentation::GraphSegmentation
		Own	 //!< this file's implementation (radix-sorted edges)
	};

	/** sigma: Gaussian pre-smoothing [px] (> 0); k: scale of the merge threshold [colour units] (> 0);
	 * min_size: components smaller than this [px] are merged into a neighbour (>= 1). */
	GraphSegmenter(Backend backend, double sigma, double k, int min_size);

	/** Labels of `image` (8-bit, 1 or 3 channels) into `labels` (CV_32SC1); returns the segment
	 * count. Throws std::invalid_argument for an empty or unsupported image. */
	int segment(const cv::Mat& image, cv::Mat& labels) const;

	Backend backend() const { return backend_; }
	/** "ximgproc" or "own". */
	static std::string backendName(Backend b) { return b == Backend::XImgProc ? "ximgproc" : "own"; }

   private:
	int segmentOwn(const cv::Mat& image, cv::Mat& labels) const;
	int segmentXImgProc(const cv::Mat& image, cv::Mat& labels) const;

	Backend backend_;
	double sigma_, k_;
	int min_size_;
};

/** Fraction of 4-neighbour pixel pairs on which two label images agree about "same segment or not"
 * (1 = identical partitions, up to renumbering). Same size, CV_32SC1. */
double partitionAgreement(const cv::Mat& labels_a, const cv::Mat& labels_b);

}  // namespace lsm::stereo
