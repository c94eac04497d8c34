// Felzenszwalb-Huttenlocher segmentation: ximgproc baseline and the own radix-sorted implementation.
#include "lsm/stereo/GraphSegmenter.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc/segmentation.hpp>
#include <stdexcept>
#include <vector>

namespace lsm::stereo
{
namespace
{
/** Union-find with union by size and path halving; per-root merge threshold Int(C) + k/|C|. */
struct Components
{
	std::vector<int> parent, size;
	std::vector<float> threshold;
	Components(int n, float k) : parent(n), size(n, 1), threshold(n, k)
	{
		for (int i = 0; i < n; ++i) parent[i] = i;
	}
	int find(int p)
	{
		while (parent[p] != p)
		{
			parent[p] = parent[parent[p]];
			p = parent[p];
		}
		return p;
	}
	/** Joins roots a and b; returns the new root. */
	int join(int a, int b)
	{
		if (size[a] < size[b]) std::swap(a, b);
		parent[b] = a;
		size[a] += size[b];
		return a;
	}
};

/** Stable LSD radix sort of `v` by its upper 32 bits (the float weight bits; non-negative floats
 * order like their bit patterns), in passes of 11, 11 and 10 bits; a pass where every key has the
 * same digit is skipped. */
void radixSortByHighWord(std::vector<uint64_t>& v)
{
	std::vector<uint64_t> tmp(v.size());
	std::vector<uint32_t> count(2049);
	for (int shift = 32; shift < 64; shift += 11)
	{
		const uint64_t mask = shift + 11 <= 64 ? 0x7FF : 0x3FF;
		std::fill(count.begin(), count.end(), 0u);
		for (uint64_t x : v) ++count[((x >> shift) & mask) + 1];
		if (std::any_of(count.begin() + 1, count.end(), [&](uint32_t c) { return c == v.size(); })) continue;
		for (size_t i = 0; i + 1 < count.size(); ++i) count[i + 1] += count[i];
		for (uint64_t x : v) tmp[count[(x >> shift) & mask]++] = x;
		v.swap(tmp);
	}
}

/** ximgproc's edge weight: sqrt of the float sum of double squared channel differences. */
inline float edgeWeight(const float* a, const float* b, int channels)
{
	float total = 0;
	for (int ch = 0; ch < channels; ++ch)
	{
		const double diff = a[ch] - b[ch];
		total = static_cast<float>(total + diff * diff);
	}
	return static_cast<float>(std::sqrt(static_cast<double>(total)));
}

inline uint32_t floatBits(float f)
{
	uint32_t u;
	std::memcpy(&u, &f, sizeof u);
	return u;
}
}  // namespace

GraphSegmenter::GraphSegmenter(Backend backend, double sigma, double k, int min_size) : backend_(backend), sigma_(sigma), k_(k), min_size_(min_size)
{
	if (!(sigma > 0) || !(k > 0) || min_size < 1)
		throw std::invalid_argument("GraphSegmenter: need sigma > 0, k > 0, min_size >= 1 (got " + std::to_string(sigma) + ", " + std::to_string(k) +
									", " + std::to_string(min_size) + ")");
}

int GraphSegmenter::segment(const cv::Mat& image, cv::Mat& labels) const
{
	if (image.empty() || image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3))
		throw std::invalid_argument("GraphSegmenter: need a non-empty 8-bit grey or BGR image");
	return backend_ == Backend::Own ? segmentOwn(image, labels) : segmentXImgProc(image, labels);
}

int GraphSegmenter::segmentXImgProc(const cv::Mat& image, cv::Mat& labels) const
{
	auto seg = cv::ximgproc::segmentation::createGraphSegmentation(sigma_, static_cast<float>(k_), min_size_);
	seg->processImage(image, labels);
	double mx = 0;
	cv::minMaxLoc(labels, nullptr, &mx);
	return static_cast<int>(mx) + 1;
}

int GraphSegmenter::segmentOwn(const cv::Mat& image, cv::Mat& labels) const
{
	cv::Mat f;
	image.convertTo(f, CV_32F);
	cv::GaussianBlur(f, f, cv::Size(0, 0), sigma_, sigma_);
	const int W = f.cols, H = f.rows, C = f.channels(), n = W * H;
	// edge id = pixel * 2 + (0: right neighbour, 1: lower neighbour); key = weight bits << 32 | id
	std::vector<uint64_t> edges;
	edges.reserve(2 * static_cast<size_t>(n));
	for (int r = 0; r < H; ++r)
	{
		const float* p = f.ptr<float>(r);
		const float* q = r + 1 < H ? f.ptr<float>(r + 1) : nullptr;
		for (int c = 0; c < W; ++c)
		{
			const uint64_t id = 2 * static_cast<uint64_t>(r * W + c);
			if (c + 1 < W) edges.push_back(static_cast<uint64_t>(floatBits(edgeWeight(p + c * C, p + (c + 1) * C, C))) << 32 | id);
			if (q) edges.push_back(static_cast<uint64_t>(floatBits(edgeWeight(p + c * C, q + c * C, C))) << 32 | (id + 1));
		}
	}
	radixSortByHighWord(edges);
	const float k = static_cast<float>(k_);
	Components comp(n, k);
	std::vector<uint8_t> merged(edges.size(), 0);
	auto ends = [W](uint64_t e, int& a, int& b) {
		const uint32_t id = static_cast<uint32_t>(e);
		a = static_cast<int>(id >> 1);
		b = (id & 1) ? a + W : a + 1;
	};
	for (size_t i = 0; i < edges.size(); ++i)
	{
		int a, b;
		ends(edges[i], a, b);
		float w;
		const uint32_t bits = static_cast<uint32_t>(edges[i] >> 32);
		std::memcpy(&w, &bits, sizeof w);
		a = comp.find(a);
		b = comp.find(b);
		if (a == b || w > comp.threshold[a] || w > comp.threshold[b]) continue;
		const int root = comp.join(a, b);
		comp.threshold[root] = w + k / comp.size[root];
		merged[i] = 1;
	}
	for (size_t i = 0; i < edges.size(); ++i)
	{
		if (merged[i]) continue;
		int a, b;
		ends(edges[i], a, b);
		a = comp.find(a);
		b = comp.find(b);
		if (a != b && (comp.size[a] < min_size_ || comp.size[b] < min_size_)) comp.join(a, b);
	}
	labels.create(H, W, CV_32SC1);
	std::vector<int> id(n, -1);
	int next = 0;
	int* out = labels.ptr<int>(0);
	for (int p = 0; p < n; ++p)
	{
		const int root = comp.find(p);
		if (id[root] < 0) id[root] = next++;
		out[p] = id[root];
	}
	return next;
}

double partitionAgreement(const cv::Mat& la, const cv::Mat& lb)
{
	if (la.size() != lb.size() || la.type() != CV_32SC1 || lb.type() != CV_32SC1)
		throw std::invalid_argument("partitionAgreement: need two CV_32SC1 label images of one size");
	long agree = 0, total = 0;
	for (int r = 0; r < la.rows; ++r)
		for (int c = 0; c < la.cols; ++c)
		{
			const int a = la.at<int>(r, c), b = lb.at<int>(r, c);
			if (c + 1 < la.cols) agree += (a == la.at<int>(r, c + 1)) == (b == lb.at<int>(r, c + 1)), ++total;
			if (r + 1 < la.rows) agree += (a == la.at<int>(r + 1, c)) == (b == lb.at<int>(r + 1, c)), ++total;
		}
	return total ? static_cast<double>(agree) / total : 1.0;
}

}  // namespace lsm::stereo
