#pragma once
/** @file MotionTestScenes.h
 * Renders the left camera of lsm-sim (config/sim.ini camera, as Simulator.cpp mounts it) in a
 * scene file of tests/motion/data at given robot poses, and gives the matching StereoRig.
 */
#include <mrpt/poses/CPose3D.h>

#include <opencv2/core.hpp>
#include <string>

#include "lsm/core/Trajectory.h"
#include "lsm/sim/Scene.h"
#include "lsm/sim/SceneIndex.h"
#include "lsm/sim/Simulator.h"
#include "lsm/sim/StereoRenderer.h"
#include "lsm/stereo/StereoRig.h"

namespace lsm::motion::test
{
inline std::string dataFile(const std::string& name) { return std::string(LSM_SOURCE_DIR) + "/tests/motion/data/" + name; }

class SceneCamera
{
   public:
	/** Loads the scene; `width` x `height` overrides the shipped image size (0 = keep). */
	explicit SceneCamera(const std::string& scene_file, int width = 0, int height = 0)
		: scene_(sim::loadScene(scene_file)), params_(shipped(width, height)), index_(scene_), renderer_(index_, params_)
	{
		const auto cam = renderer_.camera();
		rig_.width = params_.width, rig_.height = params_.height;
		rig_.fx = cam.fx(), rig_.fy = cam.fy(), rig_.cx = cam.cx(), rig_.cy = cam.cy();
		rig_.baseline_m = params_.baseline_m;
		rig_.T_robot_cam = cameraPoseOnRobot(params_.x_m, params_.y_m, params_.z_m, 0.0, params_.pitch_down_deg * M_PI / 180) +
						   mrpt::poses::CPose3D(-params_.baseline_m / 2, 0, 0, 0, 0, 0);
	}
	const stereo::StereoRig& rig() const { return rig_; }
	const sim::StereoParams& params() const { return params_; }
	/** Left image (BGR, with sensor noise of the given seed) at robot pose (x, y, yaw). */
	cv::Mat render(const mrpt::poses::CPose3D& T_map_robot, uint64_t seed = 1) const
	{
		const auto out = renderer_.render(T_map_robot + rig_.T_robot_cam);
		return renderer_.develop(out.radiance, 1.0, 0.0, seed);
	}

   private:
	static sim::StereoParams shipped(int width, int height)
	{
		auto p = sim::loadSimParameters(std::string(LSM_SOURCE_DIR) + "/config/sim.ini").stereo;
		if (width > 0) p.width = width, p.height = height;
		return p;
	}
	sim::Scene scene_;
	sim::StereoParams params_;
	sim::SceneIndex index_;
	sim::StereoRenderer renderer_;
	stereo::StereoRig rig_;
};

}  // namespace lsm::motion::test
