// StereoRenderer geometry: disparity of a fronto-parallel wall (OpenCV SGBM) equals f*B/Z, and
// rendered pixels hit the points the pinhole model of camera() predicts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "SimTestScenes.h"
#include "lsm/core/Trajectory.h"
#include "lsm/sim/SceneIndex.h"
#include "lsm/sim/StereoRenderer.h"

namespace lsm::sim
{
namespace
{
using Eigen::Vector3d;
using mrpt::poses::CPose3D;

/** Left and right camera poses at robot pose (0, 0, 0), exactly as Simulator.cpp mounts them. */
struct StereoPoses
{
	CPose3D left, right;
};
StereoPoses mount(const StereoParams& sp)
{
	const CPose3D rig = cameraPoseOnRobot(sp.x_m, sp.y_m, sp.z_m, 0.0, sp.pitch_down_deg * M_PI / 180);
	const CPose3D left = rig + CPose3D(-sp.baseline_m / 2, 0, 0, 0, 0, 0);
	return {left, left + CPose3D(sp.baseline_m, 0, 0, 0, 0, 0)};
}

StereoParams smallCamera(double pitch_down_deg)
{
	StereoParams sp = test::shippedParameters().stereo;
	sp.width = 320;
	sp.height = 240;
	sp.hfov_deg = 60;
	sp.baseline_m = 0.12;
	sp.pitch_down_deg = pitch_down_deg;
	return sp;
}

/** Map-frame direction of the pinhole ray through pixel (u, v) of camera `cam` at pose T. */
Vector3d pinholeRay(const mrpt::img::TCamera& cam, const CPose3D& T, double u, double v)
{
	const auto R = T.getRotationMatrix();
	const Vector3d rc((u - cam.cx()) / cam.fx(), (v - cam.cy()) / cam.fy(), 1.0);
	Vector3d d;
	for (int i = 0; i < 3; ++i) d[i] = R(i, 0) * rc.x() + R(i, 1) * rc.y() + R(i, 2) * rc.z();
	return d;  // camera z component 1: the ray parameter is the depth
}

cv::Mat grey(const cv::Mat& bgr)
{
	cv::Mat g;
	cv::cvtColor(bgr, g, cv::COLOR_BGR2GRAY);
	return g;
}
}  // namespace

class StereoRendererTest : public test::SceneFileTest
{
   protected:
	/** A wall whose front face is the plane x = face_x (y in [-4, 4], z in [-1, 3]). */
	Scene wallScene(double face_x, bool with_ground)
	{
		const std::string wall = "  - {type: box, center: [" + std::to_string(face_x + 0.1) +
								 ", 0], size: [0.2, 8, 4], base_z: -1, texture: {type: grass, contrast: 3}}\n";
		const std::string ground = "  - {type: ground, rect: [-1, -4, " + std::to_string(face_x) + ", 4], height: 0, texture: tiles}\n";
		return load(test::sceneText(wall + (with_ground ? ground : "")));
	}
};

TEST_F(StereoRendererTest, FrontoParallelWallDisparityIsFocalTimesBaselineOverDepth)
{
	const StereoParams sp = smallCamera(0.0);
	const double Z = 4.0;
	const Scene scene = wallScene(sp.x_m + Z, false);
	const SceneIndex index(scene);
	const StereoRenderer renderer(index, sp);
	const StereoPoses cams = mount(sp);
	const RenderOutput L = renderer.render(cams.left), R = renderer.render(cams.right);
	// The renderer's own depth agrees (camera z of the wall = Z everywhere).
	EXPECT_NEAR(L.depth_z.at<float>(120, 160), Z, 1e-4);
	EXPECT_NEAR(R.depth_z.at<float>(10, 300), Z, 1e-4);
	const cv::Mat imL = renderer.develop(L.radiance, 1.0, 0.0, 11), imR = renderer.develop(R.radiance, sp.right_gain, sp.right_bias, 12);

	const int block = 7;
	auto sgbm = cv::StereoSGBM::create(0, 32, block, 8 * block * block, 32 * block * block, 1, 0, 10, 100, 1);
	cv::Mat disp16;
	sgbm->compute(grey(imL), grey(imR), disp16);
	ASSERT_EQ(disp16.type(), CV_16S);
	std::vector<float> central;
	for (int r = sp.height / 4; r < 3 * sp.height / 4; ++r)
		for (int c = sp.width / 4; c < 3 * sp.width / 4; ++c)
			if (disp16.at<int16_t>(r, c) > 0) central.push_back(disp16.at<int16_t>(r, c) / 16.0f);
	ASSERT_GT(central.size(), static_cast<size_t>(0.9 * sp.width * sp.height / 4)) << "too few valid disparities";
	std::nth_element(central.begin(), central.begin() + central.size() / 2, central.end());
	const double median = central[central.size() / 2];
	const double expected = renderer.camera().fx() * sp.baseline_m / Z;
	EXPECT_NEAR(expected, 0.5 * 320 / std::tan(30 * M_PI / 180) * 0.12 / 4.0, 1e-9);	 // 8.31 px
	EXPECT_LT(std::abs(median - expected), 0.25) << "median disparity " << median << " px, expected " << expected;
}

TEST_F(StereoRendererTest, KnownPointLandsOnThePredictedPixelInBothViews)
{
	const StereoParams sp = smallCamera(0.0);
	// A depth where the disparity is exactly 8 px, so the point falls on pixel centres in both views
	// (focal length from the field of view, as CameraIntrinsicsFromFieldOfView checks).
	const double Z = 0.5 * sp.width / std::tan(0.5 * sp.hfov_deg * M_PI / 180) * sp.baseline_m / 8.0;
	const Scene scene = wallScene(sp.x_m + Z, false);
	const SceneIndex index(scene);
	const StereoRenderer renderer(index, sp);
	const auto cam = renderer.camera();
	const StereoPoses cams = mount(sp);
	const RenderOutput L = renderer.render(cams.left), R = renderer.render(cams.right);
	for (const auto& [u, v] : {std::pair{20, 30}, std::pair{160, 120}, std::pair{301, 211}, std::pair{77, 5}})
	{
		SCOPED_TRACE(::testing::Message() << "left pixel (" << u << ", " << v << ")");
		const Vector3d C(cams.left.x(), cams.left.y(), cams.left.z());
		const Vector3d P = C + pinholeRay(cam, cams.left, u, v) * Z;
		EXPECT_NEAR(P.x(), sp.x_m + Z, 1e-9);
		// The pinhole projection of P in the right view: same row, 8 px to the left.
		double xr, yr, zr;
		cams.right.inverseComposePoint(P.x(), P.y(), P.z(), xr, yr, zr);
		const double ur = cam.fx() * xr / zr + cam.cx(), vr = cam.fy() * yr / zr + cam.cy();
		EXPECT_NEAR(ur, u - 8.0, 1e-9);
		EXPECT_NEAR(vr, v, 1e-9);
		const cv::Vec3f pl = L.points_map.at<cv::Vec3f>(v, u), pr = R.points_map.at<cv::Vec3f>(v, u - 8);
		EXPECT_LT((Vector3d(pl[0], pl[1], pl[2]) - P).norm(), 1e-3);
		EXPECT_LT((Vector3d(pr[0], pr[1], pr[2]) - P).norm(), 1e-3);
		EXPECT_NEAR(L.depth_z.at<float>(v, u), Z, 1e-4);
		// shadeRay through the pixel centre hits P too.
		SurfaceHit h;
		int id;
		renderer.shadeRay(C, pinholeRay(cam, cams.left, u, v).normalized(), 1.0 / cam.fx(), id, &h);
		ASSERT_GE(id, 0);
		EXPECT_LT((h.point - P).norm(), 1e-3);
	}
}

TEST_F(StereoRendererTest, PitchedCameraPixelsHitTheAnalyticSurface)
{
	// Shipped pitch (20 deg): a ground plane z = 0 and a wall face at x = 6.
	const StereoParams sp = smallCamera(20.0);
	const double wx = 6.0;
	const Scene scene = wallScene(wx, true);
	const SceneIndex index(scene);
	const StereoRenderer renderer(index, sp);
	const auto cam = renderer.camera();
	const StereoPoses cams = mount(sp);
	int checked = 0, ground = 0;
	for (const CPose3D& T : {cams.left, cams.right})
	{
		const RenderOutput out = renderer.render(T);
		const Vector3d C(T.x(), T.y(), T.z());
		for (int v = 0; v < sp.height; v += 17)
			for (int u = 0; u < sp.width; u += 23)
			{
				const Vector3d d = pinholeRay(cam, T, u, v);
				// Nearest of: the wall plane x = wx (if within its face) and the floor z = 0 in front of it.
				double s = std::numeric_limits<double>::infinity();
				const double sw = (wx - C.x()) / d.x();
				if (sw > 0 && std::abs(C.y() + sw * d.y()) < 4 && C.z() + sw * d.z() > -1 && C.z() + sw * d.z() < 3) s = sw;
				const double sg = -C.z() / d.z();
				const bool onGround = sg > 0 && sg < s && C.x() + sg * d.x() < wx;
				if (onGround) s = sg, ++ground;
				SCOPED_TRACE(::testing::Message() << "pixel (" << u << ", " << v << ")");
				ASSERT_TRUE(std::isfinite(s));
				const Vector3d P = C + d * s;
				const cv::Vec3f p = out.points_map.at<cv::Vec3f>(v, u);
				EXPECT_LT((Vector3d(p[0], p[1], p[2]) - P).norm(), 1e-3);
				EXPECT_NEAR(out.depth_z.at<float>(v, u), s, 1e-3);
				++checked;
			}
	}
	EXPECT_GT(checked, 200);
	EXPECT_GT(ground, checked / 4);	 // both surfaces are exercised
}

TEST_F(StereoRendererTest, CameraIntrinsicsFromFieldOfView)
{
	const StereoParams sp = smallCamera(0.0);
	const Scene scene = load(test::sceneText("  - {type: ground, rect: [0, 0, 1, 1]}\n"));
	const SceneIndex index(scene);
	const auto cam = StereoRenderer(index, sp).camera();
	EXPECT_EQ(cam.ncols, 320u);
	EXPECT_EQ(cam.nrows, 240u);
	EXPECT_NEAR(cam.fx(), 160.0 / std::tan(30 * M_PI / 180), 1e-9);
	EXPECT_NEAR(cam.fy(), cam.fx(), 1e-12);
	EXPECT_NEAR(cam.cx(), 159.5, 1e-12);  // pixel centres at integer coordinates
	EXPECT_NEAR(cam.cy(), 119.5, 1e-12);
	for (double k : cam.dist) EXPECT_EQ(k, 0.0);
}
}  // namespace lsm::sim
