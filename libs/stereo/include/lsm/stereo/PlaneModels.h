#pragma once
/** @file PlaneModels.h
 * Planes of segmentation stereo (2008 paper §IV-B-1): world planes in the robot frame, disparity
 * planes d = a c + b r + e of the rectified left image, the conversion between them, and the
 * robust per-segment fit.
 *
 * Geometry (StereoRig.h, MRPT camera axes): the pixel (c, r) sees the camera ray
 * ray_cam = ((c - cx) / fx, (r - cy) / fy, 1), in the robot frame g(c, r) = R * ray_cam = A (c, r, 1)
 * with A = R K^-1 (R, t: rotation and position of T_robot_cam). A robot-frame plane n . p + w = 0
 * (|n| = 1) at signed distance k = n . t + w from the left camera centre then has the disparity
 *   d(c, r) = theta . g(c, r),  theta = -(fx * baseline / k) n,
 * which is linear in (c, r): (a, b, e) = A^T theta. A fit of d_i ~ theta . g_i to the 3D points of
 * a segment (given as pixels + disparities) is thus linear: theta = (0, 0, gamma) for a horizontal
 * plane z + q3 = 0, (alpha, beta, 0) for a vertical plane q1 x + q2 y + q3 = 0, any theta for a
 * general plane. Residuals are in disparity pixels, where stereo noise is roughly uniform (a
 * Euclidean fit would weight far points' Z error, which grows with Z^2, like near ones).
 *
 * Thread safety: all functions are pure; PlaneBasis is immutable after construction.
 */
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "lsm/stereo/StereoRig.h"

namespace lsm::stereo
{
/** Kind of a segment's plane; the values are those of SegmentationStereo's plane-kind mask. */
enum class PlaneKind : uint8_t
{
	None = 0,  //!< no plane (pixel or segment without estimate)
	Horizontal = 1,	 //!< z + q3 = 0 in the robot frame
	Vertical = 2,  //!< q1 x + q2 y + q3 = 0 in the robot frame
	General = 3	 //!< any orientation (disparity-space plane)
};

/** d = a c + b r + e [px] at column c, row r of the rectified left image. */
struct DisparityPlane
{
	double a = 0, b = 0, e = 0;
	double at(double c, double r) const { return a * c + b * r + e; }
	bool isFinite() const;
};

/** Robot-frame plane n . p + w = 0 with |n| = 1: horizontal n = (0, 0, 1) (q3 = w, height z = -w);
 * vertical n = (q1, q2, 0), q3 = w, sign chosen so that w <= 0 (n points from the robot origin
 * to the plane, |w| = distance from the origin); general: any n, w <= 0. */
struct WorldPlane
{
	PlaneKind kind = PlaneKind::None;
	double nx = 0, ny = 0, nz = 0, w = 0;
	/** Height z [m] of a horizontal plane. */
	double heightM() const { return -w; }
	/** Signed distance n . p + w of a point [m]. */
	double distance(double x, double y, double z) const { return nx * x + ny * y + nz * z + w; }
};

/** The linear map g(c, r) = A (c, r, 1) from pixels to fit features, and theta <-> plane conversions.
 * World mode: A = R K^-1 of a rig (g = robot-frame ray). Disparity mode: a fixed scaling of pixel
 * coordinates (for conditioning only; theta then has no metric meaning). */
class PlaneBasis
{
   public:
	/** World mode from a rectified rig (fx, baseline > 0). Throws std::invalid_argument otherwise. */
	explicit PlaneBasis(const StereoRig& rig);
	/** Disparity mode for an image of `width` x `height`. */
	PlaneBasis(int width, int height);

	bool isWorld() const { return world_; }
	/** Feature g(c, r) = A (c, r, 1). */
	std::array<double, 3> feature(double c, double r) const;
	/** Disparity plane (a, b, e) = A^T theta. */
	DisparityPlane disparityPlane(const std::array<double, 3>& theta) const;
	/** World plane of theta (world mode; kind as given); nullopt for theta ~ 0 (plane at infinity). */
	std::optional<WorldPlane> worldPlane(const std::array<double, 3>& theta, PlaneKind kind) const;
	/** theta of a world plane (world mode); nullopt when the plane passes through the camera centre. */
	std::optional<std::array<double, 3>> theta(const WorldPlane& plane) const;
	/** World plane -> disparity plane (world mode); nullopt when it passes through the camera centre. */
	std::optional<DisparityPlane> toDisparity(const WorldPlane& plane) const;

   private:
	bool world_ = false;
	double A_[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
	double fB_ = 1;	 //!< fx * baseline [px m]
	double t_[3] = {0, 0, 0};  //!< left camera centre in the robot frame [m]
};

/** Settings of the robust fit (fields of SegmentationStereo::Parameters). */
struct PlaneFitSettings
{
	double inlier_px = 1.0;	 //!< residual [px] that counts as inlier; IRLS uses Tukey weights with c = 3 inlier_px
	int ransac_iterations = 24;	 //!< random minimal-set hypotheses before IRLS
	int irls_iterations = 6;  //!< iteratively reweighted least-squares steps
	int min_points = 12;  //!< fewer samples -> no fit
	double min_inlier_fraction = 0.4;  //!< fewer inliers (fraction of samples) -> no fit
};

/** Result of one fit: theta, the inlier count and the robust cost (sum of min(r^2, (2 inlier_px)^2)). */
struct PlaneFit
{
	std::array<double, 3> theta{0, 0, 0};
	int inliers = 0;
	double cost = 0;
};

/** Robust fit of d_i ~ theta . g_i over the components of theta marked in `free` (others stay 0):
 * RANSAC over minimal sets (deterministic in `seed`), then IRLS with Tukey weights. `g` holds
 * 3 values per sample. nullopt for too few samples or inliers, or a degenerate (rank-deficient)
 * system; never returns non-finite numbers. */
std::optional<PlaneFit> fitPlaneRobust(const std::vector<float>& g, const std::vector<float>& d, const std::array<bool, 3>& free,
									   const PlaneFitSettings& s, uint32_t seed);

}  // namespace lsm::stereo
