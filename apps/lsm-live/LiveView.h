#pragma once
/** @file LiveView.h
 * lsm-live's window (MRPT CDisplayWindow3D): the 3D model (voxels), the safety map and the robot,
 * with the left camera image in a corner viewport, hazard cells of the safety map projected onto
 * it (ground plane, label colours). Updated from the processing thread at most `max_hz` times a
 * second (rendering the voxels costs time). Windows belong to apps (DESIGN §3), hence here.
 */
#include <mrpt/gui/CDisplayWindow3D.h>

#include <chrono>

#include "lsm/live/LiveRunner.h"

namespace lsm::live
{
class LiveView
{
   public:
	explicit LiveView(double max_hz = 4);
	void update(const pipeline::MapBuilder& mb, const mrpt::obs::CObservationStereoImages& obs, const mrpt::poses::CPose3D& T_map_robot);
	bool isOpen() const { return win_->isOpen(); }

   private:
	mrpt::gui::CDisplayWindow3D::Ptr win_;
	double max_hz_;
	std::chrono::steady_clock::time_point last_{};
};

}  // namespace lsm::live
