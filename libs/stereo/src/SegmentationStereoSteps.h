#pragma once
// Private steps of SegmentationStereo (one function per paper step), shared by its .cpp files.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "lsm/stereo/AlphaExpansion.h"
#include "lsm/stereo/PlaneModels.h"
#include "lsm/stereo/SegmentationStereo.h"

namespace lsm::stereo::ss
{
using Params = SegmentationStereo::Parameters;
using Candidate = SegmentationStereo::Candidate;

/** Pixels of every segment (CSR order), bounding boxes, centroids and the adjacency graph. */
struct SegmentTable
{
	int width = 0, height = 0, count = 0;
	std::vector<int> offsets;  //!< segment s owns entries offsets[s] .. offsets[s+1]-1
	std::vector<int16_t> cols, rows;  //!< pixel coordinates in CSR order
	std::vector<int> c_min, c_max, r_min, r_max;
	std::vector<double> centroid_c, centroid_r;
	std::vector<LabelGraph::Edge> adjacency;  //!< weight = shared 4-neighbour boundary length [px]

	int size(int s) const { return offsets[s + 1] - offsets[s]; }
};

/** Step (i) bookkeeping: the table of a label image with labels 0 .. count-1. */
void buildSegmentTable(const cv::Mat& labels, int count, SegmentTable& t);

/** Matching-cost settings of one frame. */
struct CostModel
{
	float truncation = 90, outside = 45, max_disparity = 64;
	float initial_weight = 0, initial_truncation_px = 2;  //!< term initial_weight * min(|d - d_initial|, trunc) where d_initial is valid
	int width = 0;
	/** min(|I_L - I_R(c - d)| RGB summed, truncation); right image linearly interpolated. */
	inline float pixel(const uint8_t* left_row, const uint8_t* right_row, int c, float d) const
	{
		if (!(d >= 0.0f) || d > max_disparity) return truncation;
		const float x = static_cast<float>(c) - d;
		if (!(x >= 0.0f) || x > static_cast<float>(width - 1)) return outside;
		int x0 = static_cast<int>(x);
		float f = x - static_cast<float>(x0);
		if (x0 >= width - 1) x0 = width - 1, f = 0.0f;
		const uint8_t* p = right_row + 3 * x0;
		const uint8_t* q = f > 0.0f ? p + 3 : p;
		const uint8_t* l = left_row + 3 * c;
		float s = 0;
		for (int ch = 0; ch < 3; ++ch) s += std::abs(static_cast<float>(l[ch]) - (p[ch] + f * (static_cast<float>(q[ch]) - p[ch])));
		return s < truncation ? s : truncation;
	}
	/** The initial-disparity term at a pixel with initial disparity d0 >= 0: initial_weight *
	 * min(|d - d0|, initial_truncation_px), its cap where d is invalid (< 0 or > max_disparity). */
	inline float initialTerm(float d, float d0) const
	{
		const bool valid = d >= 0.0f && d <= max_disparity;
		return initial_weight * (valid ? std::min(std::abs(d - d0), initial_truncation_px) : initial_truncation_px);
	}
};

/** Step (iii): the fitted plane of each segment (kind None where no fit). */
std::vector<Candidate> fitSegmentPlanes(const SegmentTable& t, const cv::Mat& disparity, const PlaneBasis& basis, const Params& p);

/** Step (iv): the pre-computed planes (world: horizontal; disparity: fronto-parallel up to max_disparity). */
std::vector<Candidate> presetPlanes(const PlaneBasis& basis, const Params& p, int width, int height, double max_disparity);

/** Step (v): leader clusters of similar planes in order of decreasing support (then fit inliers): each
 * cluster's leader (first index) is its best plane; leaders are mutually dissimilar. */
std::vector<std::vector<int>> clusterPlanes(const std::vector<Candidate>& c, const Params& p);

/** Step (v): support of a plane on the pixel grid every `step` rows/columns. */
int planeSupport(const DisparityPlane& plane, const cv::Mat& left, const cv::Mat& right, const CostModel& cost, double threshold, int step);

/** Step (vi): C(S, P), row-major segment * planes: per pixel CostModel::pixel plus, where the initial
 * disparity d0 is valid, initial_weight * min(|d - d0|, initial_truncation_px) (the cap where d is
 * invalid). A plane invalid on the whole segment, and with `labels_of_segment` every unlisted
 * (pruned) plane, gets the largest possible cost. */
std::vector<double> segmentCosts(const SegmentTable& t, const std::vector<Candidate>& planes, const cv::Mat& left, const cv::Mat& right,
								 const cv::Mat& initial, const CostModel& cost, int sample_step,
								 const std::vector<std::vector<int>>* labels_of_segment = nullptr);

/** Per-segment label sets: the planes chosen for the fits of the segments within `rings` steps of the
 * adjacency graph, plus the `top_support` planes of largest support. `plane_of_segment`: plane that
 * replaced each segment's own fit (-1: none). */
std::vector<std::vector<int>> localLabels(const SegmentTable& t, const std::vector<int>& plane_of_segment, const std::vector<Candidate>& planes,
										  int rings, int top_support);

/** Step 7 (not in the paper; Parameters::refine_band_px): per pixel, the segment whose plane it
 * takes. A pixel whose own segment has a plane and lies within `band` px of other segments with
 * planes takes, of those planes and its own (at most 8), the one of least adaptive-weight window
 * cost (window of radius `radius`, every `step`-th row and column); every other pixel keeps its
 * own segment. band 0: `source` = `labels`. */
void refineBoundaries(const cv::Mat& labels, const std::vector<SegmentationStereo::SegmentPlane>& planes, const cv::Mat& left, const cv::Mat& right,
					  const cv::Mat& initial, const CostModel& cost, int band, int radius, int step, double colour_sigma, cv::Mat& source);

}  // namespace lsm::stereo::ss
