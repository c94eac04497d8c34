#include "LiveView.h"

#include <mrpt/img/CImage.h>
#include <mrpt/maps/CMetricMap.h>
#include <mrpt/opengl/CSetOfObjects.h>
#include <mrpt/opengl/COpenGLScene.h>
#include <mrpt/opengl/stock_objects.h>

#include <opencv2/imgproc.hpp>

#include "lsm/core/Labels.h"
#include "lsm/maps/CLogOddsVoxelMap.h"
#include "lsm/maps/CSafetyGridMap.h"

namespace lsm::live
{
namespace
{
/** BGR colour of a label in the overlay (ground green, obstacles red, below blue, edges yellow). */
cv::Scalar overlayColour(uint8_t code)
{
	switch (code)
	{
		case 1: return {60, 200, 60};
		case 2: return {40, 40, 230};
		case 3: return {230, 90, 40};
		default: return {0, 220, 255};
	}
}

/** The left image with the labelled cells within 10 m projected onto it (at ground height). */
cv::Mat overlay(const pipeline::MapBuilder& mb, const mrpt::obs::CObservationStereoImages& obs, const mrpt::poses::CPose3D& T_map_robot)
{
	cv::Mat img = obs.imageLeft.asCvMatRef().clone();
	if (img.channels() == 1) cv::cvtColor(img, img, cv::COLOR_GRAY2BGR);
	cv::Mat tint = img.clone();
	const auto& d = mb.safetyMap().data();
	const mrpt::poses::CPose3D T_cam_map = -(T_map_robot + mrpt::poses::CPose3D(obs.cameraPose));
	const auto& K = obs.leftCamera;
	const double r = d.geom.resolution_m;
	for (int iy = 0; iy < d.geom.height; ++iy)
		for (int ix = 0; ix < d.geom.width; ++ix)
		{
			const uint8_t code = d.labels[d.geom.linear(ix, iy)];
			if (code == 0) continue;
			const double x = d.geom.centreX(ix), y = d.geom.centreY(iy);
			if (std::hypot(x - T_map_robot.x(), y - T_map_robot.y()) > 10) continue;
			double cx, cy, cz;
			T_cam_map.composePoint(x, y, 0.0, cx, cy, cz);
			if (cz < 0.3) continue;
			const int u = static_cast<int>(K.fx() * cx / cz + K.cx()), v = static_cast<int>(K.fy() * cy / cz + K.cy());
			const int half = std::max(1, static_cast<int>(0.5 * K.fx() * r / cz));
			if (u < 0 || v < 0 || u >= img.cols || v >= img.rows) continue;
			cv::rectangle(tint, {u - half, v - half}, {u + half, v + half}, overlayColour(code), cv::FILLED);
		}
	cv::addWeighted(img, 0.55, tint, 0.45, 0, img);
	return img;
}
}  // namespace

LiveView::LiveView(double max_hz) : win_(mrpt::gui::CDisplayWindow3D::Create("lsm-live", 1024, 700)), max_hz_(max_hz)
{
	win_->setCameraZoom(12);
	win_->setCameraElevationDeg(55);
	auto scene = win_->get3DSceneAndLock();
	scene->createViewport("image")->setViewportPosition(0.0, 0.0, 0.4, 0.4);
	win_->unlockAccess3DScene();
}

void LiveView::update(const pipeline::MapBuilder& mb, const mrpt::obs::CObservationStereoImages& obs, const mrpt::poses::CPose3D& T_map_robot)
{
	const auto now = std::chrono::steady_clock::now();
	if (std::chrono::duration<double>(now - last_).count() < 1.0 / max_hz_ || !win_->isOpen()) return;
	last_ = now;
	auto voxels = mrpt::opengl::CSetOfObjects::Create();
	mb.model3D().getVisualizationInto(*voxels);
	auto safety = mrpt::opengl::CSetOfObjects::Create();
	mb.safetyMap().getVisualizationInto(*safety);
	auto robot = mrpt::opengl::stock_objects::RobotPioneer();
	robot->setPose(T_map_robot);
	const cv::Mat img = overlay(mb, obs, T_map_robot);
	auto scene = win_->get3DSceneAndLock();
	auto main = scene->getViewport("main");
	main->clear();
	main->insert(safety);
	main->insert(voxels);
	main->insert(robot);
	scene->getViewport("image")->setImageView(mrpt::img::CImage(img, mrpt::img::DEEP_COPY));
	win_->setCameraPointingToPoint(T_map_robot.x(), T_map_robot.y(), 0);
	win_->unlockAccess3DScene();
	win_->repaint();
}

}  // namespace lsm::live
