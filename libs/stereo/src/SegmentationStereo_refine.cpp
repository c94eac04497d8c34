// SegmentationStereo step 7 (not in the paper): pixels near a segment boundary choose among the
// planes of the segments around them by an adaptive-support-weight window cost.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "SegmentationStereoSteps.h"
#include "lsm/core/ParallelFor.h"

namespace lsm::stereo::ss
{
namespace
{
constexpr int kMaxCandidates = 8;

/** CostModel pixel cost plus the initial-disparity term of segmentCosts(). */
inline float pixelCost(const CostModel& cost, const cv::Mat& left, const cv::Mat& right, const cv::Mat& initial, int r, int c, float d)
{
	const float v = cost.pixel(left.ptr<uint8_t>(r), right.ptr<uint8_t>(r), c, d);
	if (cost.initial_weight <= 0) return v;
	const float d0 = initial.at<float>(r, c);
	return d0 < 0 ? v : v + cost.initialTerm(d, d0);
}
}  // namespace

void refineBoundaries(const cv::Mat& labels, const std::vector<SegmentationStereo::SegmentPlane>& planes, const cv::Mat& left, const cv::Mat& right,
					  const cv::Mat& initial, const CostModel& cost, int band, int radius, int step, double colour_sigma, cv::Mat& source)
{
	if (band <= 0)
	{
		source = labels;  // off: every pixel keeps its segment (shares the labels, no copy per frame)
		return;
	}
	labels.copyTo(source);
	const int W = labels.cols, H = labels.rows;
	const int side = 2 * radius + 1;
	// weight of a colour difference (RGB summed, 0..765), tabulated
	std::vector<float> weight_of(766);
	for (int k = 0; k <= 765; ++k) weight_of[k] = static_cast<float>(std::exp(-k / colour_sigma));
	auto hasPlane = [&](int s) { return planes[s].kind != PlaneKind::None; };
	lsm::parallelFor(H, [&](int r) {
		const int* own_row = labels.ptr<int>(r);
		int* out = source.ptr<int>(r);
		std::vector<float> w(static_cast<size_t>(side) * side);
		for (int c = 0; c < W; ++c)
		{
			const int own = own_row[c];
			if (!hasPlane(own)) continue;
			// the segments with a plane within `band` (own first)
			std::array<int, kMaxCandidates> cand{};
			int n = 0;
			cand[n++] = own;
			for (int rr = std::max(0, r - band); rr <= std::min(H - 1, r + band) && n < kMaxCandidates; ++rr)
			{
				const int* lr = labels.ptr<int>(rr);
				for (int cc = std::max(0, c - band); cc <= std::min(W - 1, c + band) && n < kMaxCandidates; ++cc)
				{
					const int s = lr[cc];
					if (s == own || !hasPlane(s) || std::find(cand.begin(), cand.begin() + n, s) != cand.begin() + n) continue;
					cand[n++] = s;
				}
			}
			if (n == 1) continue;
			// window weights: colour similarity to the centre pixel
			const uint8_t* pc = left.ptr<uint8_t>(r) + 3 * c;
			for (int dr = -radius; dr <= radius; dr += step)
			{
				const int rr = r + dr;
				for (int dc = -radius; dc <= radius; dc += step)
				{
					const int cc = c + dc;
					float& wq = w[static_cast<size_t>(dr + radius) * side + (dc + radius)];
					if (rr < 0 || rr >= H || cc < 0 || cc >= W)
					{
						wq = 0;
						continue;
					}
					const uint8_t* q = left.ptr<uint8_t>(rr) + 3 * cc;
					wq = weight_of[std::abs(pc[0] - q[0]) + std::abs(pc[1] - q[1]) + std::abs(pc[2] - q[2])];
				}
			}
			int best = own;
			float best_cost = 0;
			for (int k = 0; k < n; ++k)
			{
				const DisparityPlane& P = planes[cand[k]].disparity;
				float sum = 0;
				for (int dr = -radius; dr <= radius; dr += step)
				{
					const int rr = r + dr;
					if (rr < 0 || rr >= H) continue;
					for (int dc = -radius; dc <= radius; dc += step)
					{
						const float wq = w[static_cast<size_t>(dr + radius) * side + (dc + radius)];
						if (wq <= 0) continue;
						const int cc = c + dc;
						sum += wq * pixelCost(cost, left, right, initial, rr, cc, static_cast<float>(P.at(cc, rr)));
					}
				}
				if (k == 0 || sum < best_cost) best_cost = sum, best = cand[k];
			}
			out[c] = best;
		}
	});
}

}  // namespace lsm::stereo::ss
