#include "lsm/stereo/CorrelationStereo.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "DisparityFilters.h"
#include "lsm/stereo/PlaneModels.h"
#include "lsm/stereo/StereoRig.h"

namespace lsm::stereo
{
namespace
{
int sgbmMode(const std::string& m)
{
	if (m == "sgbm") return cv::StereoSGBM::MODE_SGBM;
	if (m == "hh") return cv::StereoSGBM::MODE_HH;
	if (m == "hh4") return cv::StereoSGBM::MODE_HH4;
	return cv::StereoSGBM::MODE_SGBM_3WAY;
}

/** OpenCV's own left-right check (disp12MaxDiff) for lr_check = fast, else off (-1). */
int opencvDisp12MaxDiff(const CorrelationStereo::Parameters& p) { return p.lr_check == "fast" ? static_cast<int>(std::ceil(p.lr_max_diff_px)) : -1; }

cv::Ptr<cv::StereoMatcher> makeBM(const CorrelationStereo::Parameters& p)
{
	auto bm = cv::StereoBM::create(p.num_disparities, p.bm_block_size);
	bm->setMinDisparity(p.min_disparity);
	bm->setPreFilterType(cv::StereoBM::PREFILTER_XSOBEL);
	bm->setPreFilterCap(p.bm_pre_filter_cap);
	bm->setTextureThreshold(p.bm_texture_threshold);
	bm->setUniquenessRatio(p.uniqueness_ratio);
	bm->setDisp12MaxDiff(opencvDisp12MaxDiff(p));
	bm->setSpeckleWindowSize(0);  // speckles are removed after the whole chain (step 5)
	bm->setSpeckleRange(0);
	return bm;
}

cv::Ptr<cv::StereoMatcher> makeSGBM(const CorrelationStereo::Parameters& p)
{
	const int cn = p.sgbm_use_color ? 3 : 1, b = p.sgbm_block_size;
	const int p1 = p.sgbm_p1 > 0 ? p.sgbm_p1 : 8 * cn * b * b;
	const int p2 = p.sgbm_p2 > 0 ? p.sgbm_p2 : 32 * cn * b * b;
	return cv::StereoSGBM::create(p.min_disparity, p.num_disparities, b, p1, p2, opencvDisp12MaxDiff(p), p.sgbm_pre_filter_cap, p.uniqueness_ratio,
								  0, 0, sgbmMode(p.sgbm_mode));
}

std::string sizeText(const cv::Mat& m) { return std::to_string(m.cols) + "x" + std::to_string(m.rows); }

void checkInputs(const cv::Mat& left, const cv::Mat& right, int min_width)
{
	const std::string who = "CorrelationStereo::compute: ";
	if (left.empty() || right.empty()) throw std::invalid_argument(who + (left.empty() ? "left" : "right") + " image is empty");
	if (left.size() != right.size())
		throw std::invalid_argument(who + "left image " + sizeText(left) + " and right image " + sizeText(right) + " differ in size");
	if (left.type() != right.type()) throw std::invalid_argument(who + "left and right images differ in type");
	if (left.type() != CV_8UC1 && left.type() != CV_8UC3) throw std::invalid_argument(who + "images must be 8-bit grey or BGR");
	if (left.cols < min_width)
		throw std::invalid_argument(who + "image width " + std::to_string(left.cols) + " is below min_disparity + num_disparities + block size = " +
									std::to_string(min_width));
}

void toGrey(const cv::Mat& in, cv::Mat& grey)
{
	if (in.channels() == 1) grey = in;
	else cv::cvtColor(in, grey, cv::COLOR_BGR2GRAY);
}
}  // namespace

CorrelationStereo::CorrelationStereo(Matcher matcher, const Parameters& p) : matcher_(matcher), p_(p)
{
	p_.validate();
	configured_num_disparities_ = p_.num_disparities;
	buildMatchers();
}

void CorrelationStereo::buildMatchers()
{
	stereo_ = matcher_ == Matcher::BM ? makeBM(p_) : makeSGBM(p_);
	coarse_.reset();
	if (p_.multiscale) coarse_ = std::make_unique<CorrelationStereo>(matcher_, p_.halfResolution());
}

int CorrelationStereo::numDisparitiesFor(const StereoRig& rig) const
{
	if (p_.min_depth_m <= 0 || !(rig.fx > 0) || !(rig.baseline_m > 0)) return configured_num_disparities_;
	// The search covers [min_disparity, min_disparity + n - 1]; the nearest depth's disparity must be in it.
	const double d_near = std::min(rig.disparityFromDepth(p_.min_depth_m), 1024.0);	 // (a tiny min_depth_m: no int overflow)
	const int need = static_cast<int>(std::ceil(d_near)) - p_.min_disparity + 1;
	int n = std::clamp((std::max(need, configured_num_disparities_) + 15) / 16 * 16, 16, 256);
	if (rig.width <= 0) return n;
	// The matcher needs min_disparity + n + block size <= the image width, and the half-resolution
	// level of multiscale mode the same at half the width (halfResolution()).
	auto fits = [&](int k) {
		if (p_.min_disparity + k + p_.blockSize(matcher_) > rig.width) return false;
		if (!p_.multiscale) return true;
		Parameters q = p_;
		q.num_disparities = k;
		const Parameters h = q.halfResolution();
		return h.min_disparity + h.num_disparities + h.blockSize(matcher_) <= (rig.width + 1) / 2;
	};
	while (n > configured_num_disparities_ && !fits(n)) n -= 16;
	return n;
}

void CorrelationStereo::setRig(const StereoRig& rig)
{
	const int n = numDisparitiesFor(rig);
	if (n != p_.num_disparities)
	{
		p_.num_disparities = n;
		buildMatchers();
	}
	if (p_.ground_shift) setGroundShift(rig);
}

std::vector<double> CorrelationStereo::groundRowShifts(const StereoRig& rig, double margin_px)
{
	// The floor z = 0 as a disparity plane d = a c + b r + e (PlaneBasis, as SS's world planes); a
	// row's shift is the smaller of its two end columns' floor disparities less the margin (0
	// where that is not positive).
	std::vector<double> shift(std::max(0, rig.height), 0.0);
	if (!(rig.T_robot_cam.z() > 0) || !(rig.fx > 0) || !(rig.fy > 0) || !(rig.baseline_m > 0) || rig.width <= 0) return shift;
	WorldPlane floor;
	floor.kind = PlaneKind::Horizontal, floor.nz = 1, floor.w = 0;
	const auto d = PlaneBasis(rig).toDisparity(floor);
	if (!d) return shift;
	for (int v = 0; v < rig.height; ++v)
	{
		const double dv = std::min(d->at(0, v), d->at(rig.width - 1, v)) - margin_px;
		if (dv > 0) shift[v] = std::min(dv, rig.width - 2.0);
	}
	return shift;
}

void CorrelationStereo::setGroundShift(const StereoRig& rig)
{
	row_shift_ = groundRowShifts(rig, p_.ground_shift_margin_px);
	if (std::all_of(row_shift_.begin(), row_shift_.end(), [](double s) { return s == 0; })) row_shift_.clear();
	if (!coarse_) return;
	coarse_->setGroundShift(rig.resized((rig.width + 1) / 2, (rig.height + 1) / 2, 0.5, 0.5));  // the pyrDown level
}

void CorrelationStereo::shiftRightRows()
{
	// Right row v moves right by s (linear interpolation between the two nearest columns): the
	// matcher's column x - d' of it is column x - d' - s of the original, so its match d' is d - s.
	// Columns left of s repeat the first one (no data there).
	// in_right_ may still share the buffer of the last frame's shifted image (cvtColor wrote
	// into it): the shifted image needs a buffer of its own.
	if (shifted_right_.u == in_right_.u) shifted_right_.release();
	shifted_right_.create(in_right_.size(), in_right_.type());
	const int cn = in_right_.channels(), W = in_right_.cols;
	for (int v = 0; v < in_right_.rows; ++v)
	{
		const double s = row_shift_[v];
		const uchar* src = in_right_.ptr<uchar>(v);
		uchar* dst = shifted_right_.ptr<uchar>(v);
		if (s <= 0)
		{
			std::memcpy(dst, src, static_cast<size_t>(W) * cn);
			continue;
		}
		const int i = static_cast<int>(std::floor(s));
		const float f = static_cast<float>(s - i);
		for (int x = 0; x < W; ++x)
		{
			const int a = std::max(0, x - i), b = std::max(0, x - i - 1);	// dst(x) = src(x - s)
			for (int ch = 0; ch < cn; ++ch) dst[x * cn + ch] = cv::saturate_cast<uchar>((1.f - f) * src[a * cn + ch] + f * src[b * cn + ch]);
		}
	}
	in_right_ = shifted_right_;
}

void CorrelationStereo::unshiftDisparity(cv::Mat& disparity16) const
{
	const int16_t min16 = static_cast<int16_t>(p_.min_disparity * 16), invalid = invalidFixedPoint();
	const int halfBlock = p_.blockSize(matcher_) / 2;
	for (int v = 0; v < disparity16.rows; ++v)
	{
		const double s = row_shift_[v];
		if (s <= 0) continue;
		const int s16 = static_cast<int>(std::lround(16 * s));
		int16_t* d = disparity16.ptr<int16_t>(v);
		for (int c = 0; c < disparity16.cols; ++c)
		{
			if (d[c] < min16) continue;
			const int full = d[c] + s16;
			// the match's window must lie in the original right image (not in the repeated column)
			d[c] = c - ((full + 8) >> 4) < halfBlock ? invalid : static_cast<int16_t>(full);
		}
	}
}

CorrelationStereo::~CorrelationStereo() = default;

void CorrelationStereo::compute(const cv::Mat& left_bgr, const cv::Mat& right_bgr, cv::Mat& disparity_px)
{
	cv::Mat d16;
	computeFixedPoint(left_bgr, right_bgr, d16);
	detail::toFloatDisparity(d16, static_cast<int16_t>(p_.min_disparity * 16), disparity_px);
}

void CorrelationStereo::computeFixedPoint(const cv::Mat& left, const cv::Mat& right, cv::Mat& disparity16)
{
	checkInputs(left, right, p_.min_disparity + p_.num_disparities + p_.blockSize(matcher_));
	makeMatcherInputs(left, right);
	const bool shift = shifting(left.rows);
	if (shift) shiftRightRows();
	match(in_left_, in_right_, p_.pad_left_border, disparity16);
	if (p_.updown_check) applyUpDownCheck(disparity16);
	if (p_.lr_check == "full") applyLeftRightCheck(disparity16);
	if (shift) unshiftDisparity(disparity16);
	if (p_.min_texture > 0) detail::textureFilter(grey_left_, p_.blockSize(matcher_), p_.min_texture, disparity16, invalidFixedPoint());
	if (p_.min_correlation != 0)
	{
		if (in_right_.type() == CV_8UC1 && !shift) grey_right_ = in_right_;
		else toGrey(right, grey_right_);
		const int n = p_.correlation_window;
		detail::correlationFilter(grey_left_, grey_right_, n, p_.min_correlation, n * n / 4, disparity16, static_cast<int16_t>(p_.min_disparity * 16),
								  invalidFixedPoint());
	}
	if (coarse_) applyMultiscaleFill(left, right, disparity16);
	if (p_.speckle_window_size > 0)
		cv::filterSpeckles(disparity16, invalidFixedPoint(), p_.speckle_window_size, std::lround(16 * p_.speckle_range_px), speckle_buf_);
}

void CorrelationStereo::makeMatcherInputs(const cv::Mat& left, const cv::Mat& right)
{
	toGrey(left, grey_left_);
	const bool colour = matcher_ == Matcher::SGBM && p_.sgbm_use_color && left.channels() == 3;
	if (colour)
	{
		in_left_ = left;
		in_right_ = right;
		return;
	}
	in_left_ = grey_left_;
	toGrey(right, in_right_);
}

void CorrelationStereo::match(const cv::Mat& left, const cv::Mat& right, bool pad_left, cv::Mat& disparity16)
{
	if (!pad_left)
	{
		stereo_->compute(left, right, disparity16);
		return;
	}
	// OpenCV leaves the first min_disparity + num_disparities columns invalid; black padding on the
	// left lets them be matched.
	const int pad = p_.min_disparity + p_.num_disparities;
	cv::copyMakeBorder(left, pad_left_, 0, 0, pad, 0, cv::BORDER_CONSTANT, cv::Scalar::all(0));
	cv::copyMakeBorder(right, pad_right_, 0, 0, pad, 0, cv::BORDER_CONSTANT, cv::Scalar::all(0));
	stereo_->compute(pad_left_, pad_right_, pad_disp_);
	pad_disp_.colRange(pad, pad + left.cols).copyTo(disparity16);
	// The matching window around the right-image column c - d must lie inside the image.
	const int16_t invalid = invalidFixedPoint();
	const int halfBlock = p_.blockSize(matcher_) / 2;
	for (int r = 0; r < disparity16.rows; ++r)
	{
		int16_t* d = disparity16.ptr<int16_t>(r);
		for (int c = 0; c < std::min(pad + halfBlock, disparity16.cols); ++c)
			if (c - ((d[c] + 8) >> 4) < halfBlock) d[c] = invalid;
	}
}

void CorrelationStereo::applyLeftRightCheck(cv::Mat& disparity16)
{
	// Right-view disparity: matching the mirrored pair (mirrored right image as the reference)
	// gives, at mirrored column x', the disparity of right-image column W-1-x'.
	cv::flip(in_right_, flip_left_, 1);
	cv::flip(in_left_, flip_right_, 1);
	cv::Mat mirrored;
	match(flip_left_, flip_right_, true, mirrored);
	cv::flip(mirrored, disp_right_, 1);
	const auto min16 = static_cast<int16_t>(p_.min_disparity * 16);
	detail::leftRightCheck(disparity16, disp_right_, static_cast<int>(std::lround(16 * p_.lr_max_diff_px)), min16, invalidFixedPoint());
}

void CorrelationStereo::applyUpDownCheck(cv::Mat& disparity16)
{
	cv::flip(in_left_, flip_left_, 0);
	cv::flip(in_right_, flip_right_, 0);
	cv::Mat flipped;
	match(flip_left_, flip_right_, p_.pad_left_border, flipped);
	cv::flip(flipped, disp_updown_, 0);
	const int16_t invalid = invalidFixedPoint(), min16 = static_cast<int16_t>(p_.min_disparity * 16);
	const int tol = static_cast<int>(std::lround(16 * p_.updown_max_diff_px));
	for (int r = 0; r < disparity16.rows; ++r)
	{
		int16_t* a = disparity16.ptr<int16_t>(r);
		const int16_t* b = disp_updown_.ptr<int16_t>(r);
		for (int c = 0; c < disparity16.cols; ++c)
		{
			if (a[c] < min16) continue;	 // already invalid
			if (b[c] < min16 || std::abs(a[c] - b[c]) > tol)
			{
				if (!p_.updown_keep) a[c] = invalid;
			}
			else
				a[c] = static_cast<int16_t>((a[c] + b[c] + 1) >> 1);
		}
	}
}

void CorrelationStereo::applyMultiscaleFill(const cv::Mat& left, const cv::Mat& right, cv::Mat& disparity16)
{
	cv::Mat halfL, halfR, coarse16;
	cv::pyrDown(left, halfL);
	cv::pyrDown(right, halfR);
	coarse_->computeFixedPoint(halfL, halfR, coarse16);
	detail::fillFromHalfResolution(disparity16, coarse16, static_cast<int16_t>(p_.min_disparity * 16),
								   static_cast<int16_t>(coarse_->parameters().min_disparity * 16));
}

}  // namespace lsm::stereo
