#pragma once
/** @file StereoRenderer.h
 * Ray-casting camera for lsm-sim: pinhole, no distortion (the pair is rendered rectified),
 * Lambert shading with ambient light, band-limited textures, adaptive 4x rotated-grid
 * supersampling on geometric and contrast edges, then exposure gain, bias, Gaussian noise and
 * 8-bit quantization. Stateless after construction; render() runs rows in parallel (OpenMP).
 */
#include <mrpt/img/TCamera.h>
#include <mrpt/poses/CPose3D.h>

#include <cstdint>
#include <opencv2/core.hpp>

#include "lsm/sim/SceneIndex.h"
#include "lsm/sim/SimParameters.h"

namespace lsm::sim
{
struct RenderOutput
{
	cv::Mat radiance;  //!< CV_32FC3, RGB, linear grey levels before exposure
	cv::Mat depth_z;  //!< CV_32FC1, camera z of the pixel-centre hit [m]; 0 = sky
	cv::Mat points_map;	 //!< CV_32FC3, map-frame point of the pixel-centre hit; NaN = sky
};

class StereoRenderer
{
   public:
	StereoRenderer(const SceneIndex& index, const StereoParams& params);

	/** Intrinsics of both cameras (identical, rectified). */
	mrpt::img::TCamera camera() const;
	/** Renders the camera at T_map_cam (MRPT camera axes: z forward, x right, y down). */
	RenderOutput render(const mrpt::poses::CPose3D& T_map_cam) const;
	/** Exposure and sensor noise: out = radiance * gain + bias + N(0, noise_sigma), BGR 8-bit.
	 * Deterministic in `noise_seed`. */
	cv::Mat develop(const cv::Mat& radiance, double gain, double bias, uint64_t noise_seed) const;
	/** Radiance of one ray (map frame, unit direction); also returns the hit id (-1 = sky). */
	Eigen::Vector3f shadeRay(const Eigen::Vector3d& o, const Eigen::Vector3d& dir, double pixel_angle, int& hit_id,
							 SurfaceHit* hit_out = nullptr) const;

   private:
	const SceneIndex& index_;
	StereoParams p_;
	double f_px_, cx_, cy_;
};

}  // namespace lsm::sim
