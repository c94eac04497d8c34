#include "DisparityFilters.h"

#include <cmath>
#include <cstdlib>
#include <opencv2/imgproc.hpp>

#include "lsm/stereo/DisparityAlgorithm.h"

namespace lsm::stereo::detail
{
void leftRightCheck(cv::Mat& dispL16, const cv::Mat& dispR16, int max_diff16, int16_t min16, int16_t invalid16)
{
	CV_Assert(dispL16.type() == CV_16SC1 && dispR16.type() == CV_16SC1 && dispL16.size() == dispR16.size());
	cv::parallel_for_(cv::Range(0, dispL16.rows), [&](const cv::Range& rows) {
		for (int r = rows.start; r < rows.end; ++r)
		{
			int16_t* dl = dispL16.ptr<int16_t>(r);
			const int16_t* dr = dispR16.ptr<int16_t>(r);
			for (int c = 0; c < dispL16.cols; ++c)
			{
				if (dl[c] < min16) continue;
				const int xr = c - ((dl[c] + 8) >> 4);
				if (xr < 0 || dr[xr] < min16 || std::abs(dl[c] - dr[xr]) > max_diff16) dl[c] = invalid16;
			}
		}
	});
}

namespace
{
template <typename T>
void invalidateBelow(const cv::Mat& value, double min_value, cv::Mat& disp16, int16_t invalid16)
{
	for (int r = 0; r < disp16.rows; ++r)
	{
		int16_t* d = disp16.ptr<int16_t>(r);
		const T* v = value.ptr<T>(r);
		for (int c = 0; c < disp16.cols; ++c)
			if (v[c] < min_value) d[c] = invalid16;
	}
}
}  // namespace

void textureFilter(const cv::Mat& grey, int block, double min_texture, cv::Mat& disp16, int16_t invalid16)
{
	CV_Assert(grey.type() == CV_8UC1 && disp16.type() == CV_16SC1 && grey.size() == disp16.size() && grey.cols >= 3);
	// |I(x+1) - I(x-1)| in 8 bits (exact: at most 255); the outermost columns copy their neighbour.
	cv::Mat diff(grey.size(), CV_8UC1);
	const int w = grey.cols;
	cv::absdiff(grey.colRange(2, w), grey.colRange(0, w - 2), diff.colRange(1, w - 1));
	diff.col(1).copyTo(diff.col(0));
	diff.col(w - 2).copyTo(diff.col(w - 1));
	// Window sums; 16 bits hold them up to 15x15 windows (255 * 225 < 65536).
	cv::Mat sum;
	const bool small = block <= 15;
	cv::boxFilter(diff, sum, small ? CV_16U : CV_32S, cv::Size(block, block), cv::Point(-1, -1), false, cv::BORDER_REPLICATE);
	// mean(|diff| / 2) < t  <=>  sum(|diff|) < 2 t block^2
	const double minSum = 2.0 * min_texture * block * block;
	if (small) invalidateBelow<uint16_t>(sum, minSum, disp16, invalid16);
	else invalidateBelow<int32_t>(sum, minSum, disp16, invalid16);
}

void correlationFilter(const cv::Mat& grey_left, const cv::Mat& grey_right, int window, double min_zncc, int min_support, cv::Mat& disp16, int16_t min16,
					   int16_t invalid16)
{
	CV_Assert(grey_left.type() == CV_8UC1 && grey_right.type() == CV_8UC1 && disp16.type() == CV_16SC1);
	CV_Assert(grey_left.size() == disp16.size() && grey_right.size() == disp16.size());
	const int rows = disp16.rows, cols = disp16.cols;
	// Masked window sums of m, m l, m w, m l^2, m w^2, m l w (l, w centred at 128 for float precision).
	cv::Mat m(disp16.size(), CV_32F), l(disp16.size(), CV_32F), w(disp16.size(), CV_32F);
	cv::Mat ll(disp16.size(), CV_32F), ww(disp16.size(), CV_32F), lw(disp16.size(), CV_32F);
	cv::parallel_for_(cv::Range(0, rows), [&](const cv::Range& range) {
		for (int r = range.start; r < range.end; ++r)
		{
			const int16_t* d = disp16.ptr<int16_t>(r);
			const uint8_t* L = grey_left.ptr<uint8_t>(r);
			const uint8_t* R = grey_right.ptr<uint8_t>(r);
			float *pm = m.ptr<float>(r), *pl = l.ptr<float>(r), *pw = w.ptr<float>(r);
			float *pll = ll.ptr<float>(r), *pww = ww.ptr<float>(r), *plw = lw.ptr<float>(r);
			for (int c = 0; c < cols; ++c)
			{
				const float x = c - d[c] * (1.0f / 16.0f);
				const int x0 = static_cast<int>(std::floor(x));
				if (d[c] < min16 || x0 < 0 || x0 + 1 >= cols)
				{
					pm[c] = pl[c] = pw[c] = pll[c] = pww[c] = plw[c] = 0;
					continue;
				}
				const float f = x - x0;
				const float lv = L[c] - 128.0f, wv = (1 - f) * R[x0] + f * R[x0 + 1] - 128.0f;
				pm[c] = 1, pl[c] = lv, pw[c] = wv, pll[c] = lv * lv, pww[c] = wv * wv, plw[c] = lv * wv;
			}
		}
	});
	const cv::Size k(window, window);
	for (cv::Mat* a : {&m, &l, &w, &ll, &ww, &lw}) cv::boxFilter(*a, *a, CV_32F, k, cv::Point(-1, -1), false, cv::BORDER_CONSTANT);
	cv::parallel_for_(cv::Range(0, rows), [&](const cv::Range& range) {
		for (int r = range.start; r < range.end; ++r)
		{
			int16_t* d = disp16.ptr<int16_t>(r);
			const float *pm = m.ptr<float>(r), *pl = l.ptr<float>(r), *pw = w.ptr<float>(r);
			const float *pll = ll.ptr<float>(r), *pww = ww.ptr<float>(r), *plw = lw.ptr<float>(r);
			for (int c = 0; c < cols; ++c)
			{
				if (d[c] < min16) continue;
				const double n = pm[c];
				if (n < min_support)
				{
					d[c] = invalid16;
					continue;
				}
				const double vl = pll[c] - pl[c] * pl[c] / n, vw = pww[c] - pw[c] * pw[c] / n, cov = plw[c] - pl[c] * pw[c] / n;
				const double den = vl * vw;
				if (den <= 1e-6 * n * n || cov < min_zncc * std::sqrt(den)) d[c] = invalid16;
			}
		}
	});
}

void fillFromHalfResolution(cv::Mat& disp16, const cv::Mat& coarse16, int16_t min16, int16_t coarse_min16)
{
	CV_Assert(disp16.type() == CV_16SC1 && coarse16.type() == CV_16SC1);
	CV_Assert((disp16.rows + 1) / 2 <= coarse16.rows && (disp16.cols + 1) / 2 <= coarse16.cols);
	for (int r = 0; r < disp16.rows; ++r)
	{
		int16_t* d = disp16.ptr<int16_t>(r);
		const int16_t* h = coarse16.ptr<int16_t>(r / 2);
		for (int c = 0; c < disp16.cols; ++c)
			if (d[c] < min16 && h[c / 2] >= coarse_min16) d[c] = static_cast<int16_t>(2 * h[c / 2]);
	}
}

void toFloatDisparity(const cv::Mat& disp16, int16_t min16, cv::Mat& disparity_px)
{
	CV_Assert(disp16.type() == CV_16SC1);
	disparity_px.create(disp16.size(), CV_32FC1);
	for (int r = 0; r < disp16.rows; ++r)
	{
		const int16_t* d = disp16.ptr<int16_t>(r);
		float* out = disparity_px.ptr<float>(r);
		for (int c = 0; c < disp16.cols; ++c) out[c] = d[c] < min16 ? kInvalidDisparity : d[c] * (1.0f / 16.0f);
	}
}

}  // namespace lsm::stereo::detail
