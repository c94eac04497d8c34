#pragma once
/** @file DisparityAlgorithm.h
 * One small interface for every disparity method of lsm (correlation stereo "bm" / "sgbm",
 * segmentation stereo "ss"), after OpenCV's StereoMatcher, plus the factory that builds a
 * method from an .ini section.
 *
 * Output encoding (every implementation): CV_32FC1, same size as the left image, disparity in
 * pixels of the left image (left column minus the matching right column, >= 0). Pixels without an
 * estimate hold kInvalidDisparity (-1); consumers test with isValidDisparity() (which also rejects
 * NaN), never by equality.
 */
#include <functional>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace mrpt::config
{
class CConfigFileBase;
}

namespace lsm::stereo
{
struct StereoRig;

/** Value of a pixel without a disparity estimate in every lsm disparity map. */
constexpr float kInvalidDisparity = -1.0f;

/** True for a usable disparity (>= 0); false for kInvalidDisparity, any negative value and NaN. */
inline bool isValidDisparity(float d) { return d >= 0.0f; }

/** A dense disparity method on a rectified pair.
 * Thread safety: an instance keeps scratch buffers and matcher state; use one instance per thread.
 * Timing is the caller's job. */
class DisparityAlgorithm
{
   public:
	virtual ~DisparityAlgorithm() = default;

	/** Disparity of the rectified pair (8-bit BGR or grey, same size and type) into `disparity_px`
	 * (CV_32FC1, encoding in the file comment). Throws std::invalid_argument naming the problem for
	 * empty, mismatched or unsupported images. */
	virtual void compute(const cv::Mat& left_bgr, const cv::Mat& right_bgr, cv::Mat& disparity_px) = 0;

	/** The method name the factory knows it by ("bm", "sgbm", ...). */
	virtual std::string name() const = 0;

	/** Largest disparity [px] the method can return (for range and memory planning). */
	virtual double maxDisparityPx() const = 0;

	/** Rectified geometry of the pairs to come (methods that need it, e.g. "ss" with world planes,
	 * keep it; the default ignores it). */
	virtual void setRig(const StereoRig& rig) {}
};

/** @name Factory: method name -> algorithm configured from an .ini section. @{ */

/** Builds a method from `section` of `cfg` (the method validates its own keys). */
using DisparityAlgorithmCreator = std::function<std::unique_ptr<DisparityAlgorithm>(const mrpt::config::CConfigFileBase&, const std::string&)>;

/** Adds (or replaces) a method name. Built in: "bm", "sgbm" (CorrelationStereo), "ss" (SegmentationStereo). Thread-safe. */
void registerDisparityAlgorithm(const std::string& method, DisparityAlgorithmCreator creator);

/** Registered method names, sorted. */
std::vector<std::string> disparityAlgorithmNames();

/** Creates `method` configured from `section`. Throws lsm::ConfigError naming [section] method for an
 * unknown name, or when the section has a `method` key that disagrees with `method`; the method's
 * own loader throws for its bad keys. */
std::unique_ptr<DisparityAlgorithm> createDisparityAlgorithm(const std::string& method, const mrpt::config::CConfigFileBase& cfg,
															 const std::string& section);

/** Same, reading the method name from key `method` of `section` (required). */
std::unique_ptr<DisparityAlgorithm> createDisparityAlgorithm(const mrpt::config::CConfigFileBase& cfg, const std::string& section);
/** @} */

}  // namespace lsm::stereo
