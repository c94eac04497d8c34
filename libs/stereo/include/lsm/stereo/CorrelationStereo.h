#pragma once
/** @file CorrelationStereo.h
 * Correlation stereo (CS, 2008 paper §III-A): OpenCV StereoBM (on grey) or StereoSGBM behind the
 * DisparityAlgorithm interface, with one post-processing chain shared by both matchers:
 *
 *  1. matching (OpenCV fixed-point disparity x16; OpenCV's own speckle filter off). OpenCV leaves
 *     the leftmost min_disparity + num_disparities columns invalid; with `pad_left_border` the pair
 *     is padded there with black columns so that they are matched too, and a disparity whose
 *     matching window would reach left of the right image is invalid. Off by default: near
 *     surfaces in that strip have their match outside the right image and get wrong disparities
 *     (measured on lsm-sim renders: 40 % of the strip's estimates off by > 1 px, with either
 *     left-right check); Middlebury-style scoring, which counts the strip, wants it on;
 *  2. left-right consistency (`lr_check`): "full" matches the horizontally flipped, swapped pair with
 *     the same matcher to get the right-view disparity dR and keeps a left pixel x only if
 *     |dL(x) - dR(x - dL(x))| <= lr_max_diff_px (twice the matching time); "fast" uses OpenCV's
 *     built-in check, disp12MaxDiff = ceil(lr_max_diff_px), from the same matching (nearly free);
 *     "none" skips it. Note: OpenCV 4.6's StereoSGBM always runs its built-in check with
 *     disp12MaxDiff >= 1, so for SGBM "none" equals "fast" with lr_max_diff_px <= 1;
 *  3. texture filter (`min_texture`, both matchers): a pixel is invalid when the mean absolute
 *     horizontal gradient |I(x+1) - I(x-1)| / 2 of the grey left image over the matcher's block is
 *     below `min_texture` grey levels per pixel (BM has OpenCV's own `bm_texture_threshold` too).
 *     Sensor noise of std s alone gives about 0.56 s; the default 1.0 suits the lsm-sim cameras
 *     (s = 2), whose blank walls and floors otherwise fill with wrong SGBM disparities (measured:
 *     35 % of SGBM's estimates off by > 1 px without the filter, 9 % with it). On noise-free images
 *     (Middlebury) set it to 0: SGBM then matches smooth surfaces that the filter would remove;
 *  3b. match confidence (`min_correlation`, 0 = off): a pixel is invalid when the zero-mean
 *     normalized cross-correlation of the left image and the right image warped by the disparity
 *     map, over the valid pixels of a `correlation_window` square, is below `min_correlation`
 *     (or fewer than a quarter of the window is valid). Semi-global smoothing carries
 *     disparities from an object's edge far into texture-less noise (sky beside a pole, a blank
 *     wall); the two views' noise there is independent, so those pixels correlate near 0
 *     (measured on the sidewalk scene, 15 px window: sky median 0.05, concrete 0.66, asphalt 0.68);
 *  4. multi-scale fill (`multiscale`): the pair is halved (cv::pyrDown), matched with the same chain
 *     at half resolution with half the disparity range (rounded up to a multiple of 16) and the same
 *     block size (so the block covers 4x the scene area, which succeeds where full resolution lacks
 *     texture), and every pixel still invalid at full resolution takes 2x the disparity of its
 *     half-resolution pixel when that one is valid;
 *  5. speckle filter (cv::filterSpeckles): connected regions of at most `speckle_window_size` pixels
 *     whose neighbours differ by <= `speckle_range_px` are invalidated;
 *  6. conversion to the DisparityAlgorithm encoding (CV_32F pixels, kInvalidDisparity).
 *
 * Thread safety: compute() is not re-entrant (matcher state and buffers); one instance per thread.
 */
#include <mrpt/config/CLoadableOptions.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "lsm/stereo/DisparityAlgorithm.h"

namespace cv
{
class StereoMatcher;
}

namespace lsm::stereo
{
class CorrelationStereo : public DisparityAlgorithm
{
   public:
	enum class Matcher
	{
		BM,	 //!< cv::StereoBM on grey images
		SGBM  //!< cv::StereoSGBM (mode from sgbm_mode)
	};

	/** One .ini section (e.g. [stereo_cs]) for both matchers; keys prefixed bm_ / sgbm_ are used by
	 * that matcher only. Field name = .ini key. The key `method` (read by createDisparityAlgorithm)
	 * is accepted in the section and ignored here. */
	struct Parameters : mrpt::config::CLoadableOptions
	{
		/** @name Both matchers @{ */
		int num_disparities = 64;  //!< disparities searched [px], multiple of 16 in [16, 256]; 64 -> Z >= f*B/64
		/** Nearest depth the search must cover [m]; 0 = num_disparities as given. Otherwise setRig()
		 * widens the search, when the pair's rig needs it, until it includes the disparity
		 * f * baseline / min_depth_m (the count rounded up to 16; at most 256 and what the image
		 * width, and in multiscale mode its half-resolution level, allow): num_disparities is then
		 * the smallest search. A rig with a longer baseline or focal length (KITTI: f * B = 388 px m,
		 * 64 disparities only reach 6 m) no longer loses everything nearer without a word. The
		 * matcher's time grows with the count (256: about 4x of 64) and, without pad_left_border,
		 * so does the invalid strip at the left border. [0, 100] */
		double min_depth_m = 0.0;
		int min_disparity = 0;	//!< smallest disparity searched [px], [0, 256]
		int uniqueness_ratio = 10;	//!< best cost must beat the 2nd best by this margin [%], [0, 100]
		std::string lr_check = "fast";	//!< left-right check: none | fast | full
		double lr_max_diff_px = 1.0;  //!< largest |dL - dR| kept by the left-right check [px], [0, 16]
		double min_texture = 1.0;  //!< mean |dI/dx| over the block below which a pixel is invalid [grey levels/px], [0, 255]; 0 = off
		double min_correlation = 0.0;  //!< smallest ZNCC of a pixel's match over correlation_window (step 3b), [-1, 1]; 0 = off
		int correlation_window = 15;  //!< window of the match confidence [px], odd, [3, 51]
		int speckle_window_size = 100;	//!< largest speckle region removed [px], [0, 100000]; 0 = off
		double speckle_range_px = 1.0;	//!< disparity step that separates speckle regions [px], [0, 64]
		bool multiscale = false;  //!< fill invalid pixels from a half-resolution match
		bool pad_left_border = false;  //!< also match the leftmost min_disparity + num_disparities columns (step 1)
		/** Step 1b: also match the upside-down pair and keep the mean of the two where they agree
		 * within updown_max_diff_px (else invalid). SGBM's 3-way and 5-path modes aggregate costs
		 * along paths from above only; their smoothness then tilts a floor (measured on lsm-sim
		 * renders, 1-4 m ahead: -0.5 to -1.3 deg for 3way, -1.8 to -2.7 for sgbm), the flipped
		 * pair tilts it the other way by as much. Twice the matching time. */
		bool updown_check = false;
		double updown_max_diff_px = 1.0;  //!< [0, 16]
		bool updown_keep = false;  //!< where the two disagree: keep the upright match (true) or invalidate (false)
		/** Step 0b, floor alignment (not in OpenCV): each row of the right image is shifted left by
		 * the whole pixels of the floor's disparity in that row (the robot's ground plane z = 0 seen
		 * through the rig's T_robot_cam, setRig()) less ground_shift_margin_px, and the shift is
		 * added back to the match. The floor then has nearly the same disparity in every row, so a
		 * matcher whose smoothness runs along columns (SGBM) no longer drags the strongly slanted
		 * floor towards the disparity of the rows above it (the tilt updown_check measures) and a
		 * near obstacle in the lower rows is still within the search. Rows above the horizon are
		 * not shifted; without a rig (setRig() not called), nothing is. The shift is sub-pixel
		 * (linear interpolation; whole pixels would leave a 1 px sawtooth every few rows); about
		 * 1 ms per 640 x 480 frame, no extra matching. */
		bool ground_shift = false;
		/** Points this far beyond the floor (in disparity) stay within the search: a drop's lower
		 * side [px], [0, 64] */
		int ground_shift_margin_px = 12;
		/** @} */
		/** @name StereoBM only @{ */
		int bm_block_size = 11;	 //!< matching window [px], odd, [5, 51]
		int bm_pre_filter_cap = 31;	 //!< x-Sobel prefilter clip, [1, 63]
		int bm_texture_threshold = 10;	//!< OpenCV's texture threshold (sum over the window), [0, 100000]
		/** @} */
		/** @name StereoSGBM only @{ */
		int sgbm_block_size = 5;  //!< matching window [px], odd, [1, 21]
		std::string sgbm_mode = "3way";	 //!< sgbm | hh | 3way | hh4 (OpenCV MODE_SGBM, _HH, _SGBM_3WAY, _HH4)
		int sgbm_p1 = 0;  //!< smoothness penalty for |dd| = 1; 0 = 8 * channels * block^2
		int sgbm_p2 = 0;  //!< smoothness penalty for |dd| > 1, > sgbm_p1; 0 = 32 * channels * block^2
		int sgbm_pre_filter_cap = 63;  //!< x-derivative clip, [1, 255]
		bool sgbm_use_color = false;  //!< match BGR (3 channels) instead of grey
		/** @} */

		void loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section) override;
		void saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const override;
		/** Throws lsm::ConfigError naming [section] key for any value out of range. */
		void validate(const std::string& section = "stereo_cs") const;
		/** Block size of `m` [px]. */
		int blockSize(Matcher m) const { return m == Matcher::BM ? bm_block_size : sgbm_block_size; }
		/** The parameters of the half-resolution level of multiscale mode (multiscale off). */
		Parameters halfResolution() const;
	};

	/** Validates `p` (section name "stereo_cs" in messages) and builds the matcher(s). */
	CorrelationStereo(Matcher matcher, const Parameters& p);
	~CorrelationStereo() override;

	void compute(const cv::Mat& left_bgr, const cv::Mat& right_bgr, cv::Mat& disparity_px) override;
	std::string name() const override { return matcher_ == Matcher::BM ? "bm" : "sgbm"; }
	double maxDisparityPx() const override { return p_.min_disparity + p_.num_disparities - 1 + maxRowShift(); }
	/** Widens the search for `rig` as min_depth_m asks (rebuilding the matcher when it changes);
	 * with ground_shift, sets the per-row shifts for the rig's image size. */
	void setRig(const StereoRig& rig) override;
	/** Disparities the search needs to reach min_depth_m with `rig`: at least the configured
	 * num_disparities, rounded up to 16, at most 256 (= the configured count when min_depth_m = 0). */
	int numDisparitiesFor(const StereoRig& rig) const;

	const Parameters& parameters() const { return p_; }
	Matcher matcher() const { return matcher_; }
	/** The ground_shift shift of each image row [px] (empty: no shift). */
	const std::vector<double>& rowShifts() const { return row_shift_; }
	/** Shift of each row for `rig` (ground_shift's rule; all 0 above the horizon or for a rig
	 * without height above its ground). Exposed for tests. */
	static std::vector<double> groundRowShifts(const StereoRig& rig, double margin_px);

   private:
	/** Steps 1-5 in OpenCV's fixed point: CV_16SC1, disparity x16, invalid = invalidFixedPoint(). */
	void computeFixedPoint(const cv::Mat& left, const cv::Mat& right, cv::Mat& disparity16);
	/** The fixed-point value of an invalid pixel: (min_disparity - 1) * 16, as OpenCV writes it. */
	int16_t invalidFixedPoint() const { return static_cast<int16_t>((p_.min_disparity - 1) * 16); }
	void makeMatcherInputs(const cv::Mat& left, const cv::Mat& right);
	/** Step 1; with `pad` the pair is padded on the left so that the leftmost columns are matched too. */
	void match(const cv::Mat& left, const cv::Mat& right, bool pad, cv::Mat& disparity16);
	void applyLeftRightCheck(cv::Mat& disparity16);
	void applyMultiscaleFill(const cv::Mat& left, const cv::Mat& right, cv::Mat& disparity16);

	void buildMatchers();
	int maxRowShift() const { return row_shift_.empty() ? 0 : static_cast<int>(std::ceil(*std::max_element(row_shift_.begin(), row_shift_.end()))); }
	/** Sets row_shift_ for `rig` (this level and the multiscale level's, at half size). */
	void setGroundShift(const StereoRig& rig);
	/** True when row_shift_ applies to images of `rows` rows. */
	bool shifting(int rows) const { return !row_shift_.empty() && static_cast<int>(row_shift_.size()) == rows; }
	/** Step 0b on in_right_; then, after matching, back on the match. */
	void shiftRightRows();
	void unshiftDisparity(cv::Mat& disparity16) const;

	Matcher matcher_;
	Parameters p_;
	int configured_num_disparities_ = 0;  //!< num_disparities of the parameters (setRig only widens)
	cv::Ptr<cv::StereoMatcher> stereo_;
	std::unique_ptr<CorrelationStereo> coarse_;	 //!< half-resolution level (multiscale)
	cv::Mat grey_left_, grey_right_, in_left_, in_right_, flip_left_, flip_right_, disp_right_, speckle_buf_, disp_updown_;
	void applyUpDownCheck(cv::Mat& disparity16);
	cv::Mat pad_left_, pad_right_, pad_disp_, shifted_right_;
	std::vector<double> row_shift_;	//!< ground_shift: shift of each row [px]
};

}  // namespace lsm::stereo
