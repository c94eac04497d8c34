#pragma once
/** @file DisparityTruth.h
 * Rendered ground-truth disparity of a simulated stereo pair, written as a Middlebury v2 scene
 * folder so that `lsm-eval disparity --middlebury` scores any matcher on simulated frames:
 * imL.png, imR.png, groundtruth.png (16-bit, value = d * 256, 0 = unknown), info.txt (scale 256,
 * ndisp), all.png, nonocc.png and disc.png (255 = in the mask).
 */
#include <opencv2/core.hpp>
#include <string>

namespace mrpt::poses
{
class CPose3D;
}

namespace lsm::sim
{
struct DisparityTruth
{
	cv::Mat disparity_px;  //!< CV_32FC1, left view, f * B / z of the pixel-centre hit; 0 = sky or no hit
	cv::Mat nonocc;	 //!< CV_8UC1, 255 where the left pixel's surface point is also the right view's hit
	cv::Mat disc;  //!< CV_8UC1, 255 on non-occluded pixels within disc_radius_px of a disparity jump
};

/** Truth from the two views' depth maps (CV_32FC1 camera z [m], 0 = sky; a rectified pair whose
 * right camera sits baseline_m along the left one's x axis). A left pixel with disparity d is
 * non-occluded when the right view's depth at column c - d (either neighbouring pixel) gives a
 * disparity within occlusion_tol_px of d. A jump: 4-neighbours whose disparities differ by more
 * than jump_px, or a pixel with a hit beside one without. */
DisparityTruth disparityTruth(const cv::Mat& depth_left, const cv::Mat& depth_right, double f_px, double baseline_m, double occlusion_tol_px = 0.5,
							  double jump_px = 1.0, int disc_radius_px = 2);

/** Writes the Middlebury v2 scene folder `dir` (created; each file written to a temporary name,
 * then renamed). left_bgr / right_bgr: the developed 8-bit images. */
void writeMiddleburyScene(const std::string& dir, const cv::Mat& left_bgr, const cv::Mat& right_bgr, const DisparityTruth& truth);
/** The scene's rig.txt (lsm::eval::MiddleburyScene::has_rig): fx fy cx cy baseline_m, then the left
 * camera on the robot as x y z qw qx qy qz. */
void writeRigFile(const std::string& path, double fx, double fy, double cx, double cy, double baseline_m, const mrpt::poses::CPose3D& T_robot_cam);
}  // namespace lsm::sim
