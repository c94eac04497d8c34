// StereoRectifier: calibration checks with messages naming the observation, rectified pairs used
// as they are, and an unrectified pair (rotated right camera) rectified with CStereoRectifyMap
// whose 3D points land back on the rendered plane.
#include <gtest/gtest.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/img/CImage.h>
#include <mrpt/obs/CObservationStereoImages.h>
#include <mrpt/system/datetime.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <stdexcept>

#include "StereoTestData.h"
#include "lsm/core/Params.h"
#include "lsm/core/Trajectory.h"
#include "lsm/stereo/CorrelationStereo.h"
#include "lsm/stereo/DisparityToPoints.h"
#include "lsm/stereo/StereoRectifier.h"

namespace lsm::stereo
{
namespace
{
using mrpt::obs::CObservationStereoImages;
using mrpt::poses::CPose3D;

constexpr int kW = 320, kH = 240;
constexpr double kF = 300, kBaseline = 0.12, kPlaneZ = 2.5;

mrpt::img::TCamera camera()
{
	mrpt::img::TCamera c;
	c.ncols = kW;
	c.nrows = kH;
	c.fx(kF);
	c.fy(kF);
	c.cx((kW - 1) / 2.0);
	c.cy((kH - 1) / 2.0);
	c.dist.fill(0);
	return c;
}

/** View of the textured plane z = kPlaneZ (left-camera frame) by a camera at `T_left_cam`. The
 * texture spans 8 m x 6 m at 1 cm per texel. */
cv::Mat renderPlane(const cv::Mat& texture, const CPose3D& T_left_cam)
{
	cv::Mat mapX(kH, kW, CV_32FC1), mapY(kH, kW, CV_32FC1);
	const auto R = T_left_cam.getRotationMatrix();
	for (int v = 0; v < kH; ++v)
		for (int u = 0; u < kW; ++u)
		{
			const double dc[3] = {(u - (kW - 1) / 2.0) / kF, (v - (kH - 1) / 2.0) / kF, 1.0};
			double d[3];
			for (int i = 0; i < 3; ++i) d[i] = R(i, 0) * dc[0] + R(i, 1) * dc[1] + R(i, 2) * dc[2];
			const double s = (kPlaneZ - T_left_cam.z()) / d[2];
			mapX.at<float>(v, u) = static_cast<float>((T_left_cam.x() + s * d[0]) / 0.01 + texture.cols / 2.0);
			mapY.at<float>(v, u) = static_cast<float>((T_left_cam.y() + s * d[1]) / 0.01 + texture.rows / 2.0);
		}
	cv::Mat out;
	cv::remap(texture, out, mapX, mapY, cv::INTER_LINEAR, cv::BORDER_REFLECT);
	return testdata::bgr(out);
}

CPose3D robotCamera() { return cameraPoseOnRobot(0.2, 0.05, 1.0, 0.1, 0.3); }

/** A stereo observation of the plane; the right camera at `T_left_right` (baseline kBaseline). */
CObservationStereoImages makeObservation(const CPose3D& T_left_right)
{
	const cv::Mat texture = testdata::randomTexture(800, 600, 1.2, 45.0, 5);
	CObservationStereoImages obs;
	obs.sensorLabel = "STEREO";
	obs.timestamp = mrpt::Clock::fromDouble(1767225600.25);
	obs.imageLeft = mrpt::img::CImage(renderPlane(texture, CPose3D()), mrpt::img::DEEP_COPY);
	obs.imageRight = mrpt::img::CImage(renderPlane(texture, T_left_right), mrpt::img::DEEP_COPY);
	obs.hasImageRight = true;
	obs.leftCamera = obs.rightCamera = camera();
	obs.rightCameraPose = mrpt::poses::CPose3DQuat(T_left_right);
	obs.cameraPose = mrpt::poses::CPose3DQuat(robotCamera());
	return obs;
}

CPose3D rectifiedRight() { return CPose3D(kBaseline, 0, 0, 0, 0, 0); }
/** Right camera 5 deg ahead of the left camera's x axis (so the left camera too must be rotated),
 * panned 3 deg (about the camera's y axis) and rolled 1 deg (about its z axis). */
CPose3D rotatedRight()
{
	const double a = 5.0 * M_PI / 180;
	return CPose3D(kBaseline * std::cos(a), 0, kBaseline * std::sin(a), 1.0 * M_PI / 180, 3.0 * M_PI / 180, 0);
}

/** The std::invalid_argument message of StereoRectifier::prepare on `obs` ("" if none). */
std::string prepareError(const CObservationStereoImages& obs)
{
	try
	{
		StereoRectifier().prepare(obs);
	}
	catch (const std::invalid_argument& e)
	{
		return e.what();
	}
	return "";
}
bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

/** SGBM on `pair` (num_disparities) reprojected with its rig: each point's (x, z) in the original
 * left-camera frame (robotCamera()), where the rendered plane is z = kPlaneZ. */
std::vector<std::pair<double, double>> planePointsXZ(const RectifiedStereoPair& pair, int num_disparities)
{
	CorrelationStereo::Parameters p;
	p.num_disparities = num_disparities;
	CorrelationStereo cs(CorrelationStereo::Matcher::SGBM, p);
	cv::Mat d;
	cs.compute(pair.left, pair.right, d);
	StereoPoints pts;
	DisparityToPoints().compute(d, pair.rig, pair.rig.T_robot_cam, pts);
	std::vector<std::pair<double, double>> xz;
	for (const auto& q : pts.points)
	{
		double x, y, zc;
		robotCamera().inverseComposePoint(q.x, q.y, q.z, x, y, zc);
		xz.emplace_back(x, zc);
	}
	return xz;
}
}  // namespace

TEST(StereoRectifier, RectifiedObservationIsUsedAsIs)
{
	const auto obs = makeObservation(rectifiedRight());
	StereoRectifier rect;
	EXPECT_TRUE(rect.isRectified(obs));
	const auto pair = rect.prepare(obs);
	EXPECT_FALSE(pair.rectified_here);
	EXPECT_EQ(pair.left.data, obs.imageLeft.asCvMat<cv::Mat>(mrpt::img::SHALLOW_COPY).data) << "no copy";
	EXPECT_EQ(pair.rig.width, kW);
	EXPECT_EQ(pair.rig.height, kH);
	EXPECT_DOUBLE_EQ(pair.rig.fx, kF);
	EXPECT_DOUBLE_EQ(pair.rig.cx, (kW - 1) / 2.0);
	EXPECT_NEAR(pair.rig.baseline_m, kBaseline, 1e-12);
	EXPECT_NEAR(pair.rig.T_robot_cam.distanceTo(robotCamera()), 0.0, 1e-9);
	EXPECT_EQ(rect.rectifyMapBuilds(), 0);
}

TEST(StereoRectifier, DetectsUnrectifiedCalibrations)
{
	const StereoRectifier rect;
	EXPECT_FALSE(rect.isRectified(makeObservation(rotatedRight())));
	auto obs = makeObservation(rectifiedRight());
	obs.leftCamera.dist[0] = -0.1;
	EXPECT_FALSE(rect.isRectified(obs));
	obs = makeObservation(rectifiedRight());
	obs.rightCamera.fx(kF + 1);
	EXPECT_FALSE(rect.isRectified(obs));
	obs = makeObservation(CPose3D(kBaseline, 0.01, 0, 0, 0, 0));
	EXPECT_FALSE(rect.isRectified(obs));
}

TEST(StereoRectifier, RectifiesRotatedPairAndRecoversThePlane)
{
	const auto obs = makeObservation(rotatedRight());
	StereoRectifier rect;
	const auto pair = rect.prepare(obs);
	EXPECT_TRUE(pair.rectified_here);
	EXPECT_EQ(rect.rectifyMapBuilds(), 1);
	ASSERT_EQ(pair.left.size(), cv::Size(kW, kH));
	ASSERT_EQ(pair.right.size(), cv::Size(kW, kH));
	EXPECT_EQ(pair.left.type(), CV_8UC3);
	EXPECT_GT(pair.rig.fx, 0.5 * kF);
	EXPECT_NEAR(pair.rig.baseline_m, kBaseline, 1e-9);

	const auto xz = planePointsXZ(pair, 32);
	ASSERT_GT(xz.size(), static_cast<size_t>(0.7 * kW * kH));
	// Back into the original left-camera frame: every point on z = kPlaneZ, left and right alike.
	std::vector<double> z, zLeft, zRight;
	for (const auto& [x, zc] : xz)
	{
		z.push_back(zc);
		if (x < -0.4) zLeft.push_back(zc);
		if (x > 0.4) zRight.push_back(zc);
	}
	const auto median = [](std::vector<double> v) {
		std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
		return v[v.size() / 2];
	};
	ASSERT_GT(zLeft.size(), 1000u);
	ASSERT_GT(zRight.size(), 1000u);
	// SGBM's sub-pixel estimate locks towards whole pixels (here 0.25 px at d = 15.7 px: 1.6 %).
	EXPECT_NEAR(median(z), kPlaneZ, 0.05);
	// The rectified camera is rotated 5 deg from the original one: composing the rotation the wrong
	// way round (as CStereoRectifyMap::rectify(obs) does) tilts the plane by 10 deg, 0.28 m here.
	EXPECT_NEAR(median(zLeft) - median(zRight), 0.0, 0.02);
}

TEST(StereoRectifier, WidePairsAreScaledDownWithTheirIntrinsics)
{
	const auto obs = makeObservation(rectifiedRight());
	StereoRectifier::Parameters p;
	p.max_width_px = kW;  // not wider: used as it is
	EXPECT_EQ(StereoRectifier(p).prepare(obs).scale, 1.0);
	p.max_width_px = kW / 2;
	const auto pair = StereoRectifier(p).prepare(obs);
	ASSERT_EQ(pair.left.size(), cv::Size(kW / 2, kH / 2));
	ASSERT_EQ(pair.right.size(), cv::Size(kW / 2, kH / 2));
	EXPECT_DOUBLE_EQ(pair.scale, 0.5);
	// By hand: f / 2 = 150; pixel centres scale about the image corner, (159.5 + 0.5) / 2 - 0.5 = 79.5
	EXPECT_EQ(pair.rig.width, kW / 2);
	EXPECT_EQ(pair.rig.height, kH / 2);
	EXPECT_DOUBLE_EQ(pair.rig.fx, 150.0);
	EXPECT_DOUBLE_EQ(pair.rig.fy, 150.0);
	EXPECT_DOUBLE_EQ(pair.rig.cx, 79.5);
	EXPECT_DOUBLE_EQ(pair.rig.cy, 59.5);
	EXPECT_NEAR(pair.rig.baseline_m, kBaseline, 1e-12);
	// The halved pair still measures the plane: z = 2.5 m, disparity f * B / z = 7.2 px at 150 px.
	const auto xz = planePointsXZ(pair, 16);
	ASSERT_GT(xz.size(), static_cast<size_t>(0.5 * pair.left.total()));
	std::vector<double> z;
	for (const auto& [x, zc] : xz) z.push_back(zc);
	std::nth_element(z.begin(), z.begin() + z.size() / 2, z.end());
	EXPECT_NEAR(z[z.size() / 2], kPlaneZ, 0.1);
	// Odd sizes keep the aspect ratio (rounded) and scale each axis by its own factor.
	p.max_width_px = 100;
	const auto odd = StereoRectifier(p).prepare(obs);
	ASSERT_EQ(odd.left.size(), cv::Size(100, 75));
	EXPECT_DOUBLE_EQ(odd.rig.fx, kF * 100.0 / kW);
	EXPECT_DOUBLE_EQ(odd.rig.fy, kF * 75.0 / kH);
	EXPECT_DOUBLE_EQ(odd.rig.cy, (119.5 + 0.5) * 75.0 / kH - 0.5);
}

TEST(StereoRectifier, MapsAreBuiltOncePerCalibration)
{
	StereoRectifier rect;
	auto obs = makeObservation(rotatedRight());
	rect.prepare(obs);
	rect.prepare(obs);
	EXPECT_EQ(rect.rectifyMapBuilds(), 1);
	obs.rightCameraPose = mrpt::poses::CPose3DQuat(CPose3D(kBaseline, 0, 0, 0, 2.0 * M_PI / 180, 0));
	rect.prepare(obs);
	EXPECT_EQ(rect.rectifyMapBuilds(), 2);
}

TEST(StereoRectifier, BadObservationsNameTheObservationAndTheProblem)
{
	using Edit = std::function<void(CObservationStereoImages&)>;
	const std::vector<std::pair<Edit, std::string>> cases = {
		{[](auto& o) { o.leftCamera.fx(0); }, "left camera focal length fx = 0"},
		{[](auto& o) { o.rightCamera.fy(-300); }, "right camera focal length"},
		{[](auto& o) { o.imageRight = mrpt::img::CImage(kW / 2, kH / 2, mrpt::img::CH_RGB); }, "differ in size"},
		{[](auto& o) { o.hasImageRight = false; }, "right image is missing"},
		{[](auto& o) { o.imageLeft = mrpt::img::CImage(); }, "left image is missing"},
		{[](auto& o) { o.rightCameraPose = mrpt::poses::CPose3DQuat(CPose3D()); }, "baseline"},
		{[](auto& o) { o.rightCameraPose = mrpt::poses::CPose3DQuat(CPose3D(0, kBaseline, 0, 0, 0, 0)); }, "not a horizontal stereo rig"},
		{[](auto& o) { o.leftCamera.ncols = 640; }, "calibration is for 640x240 but the image is 320x240"},
		{[](auto& o) { o.cameraPose.x(std::numeric_limits<double>::quiet_NaN()); }, "cameraPose is not finite"},
	};
	for (const auto& [edit, expected] : cases)
	{
		auto obs = makeObservation(rectifiedRight());
		edit(obs);
		const std::string msg = prepareError(obs);
		EXPECT_TRUE(contains(msg, "stereo observation 'STEREO' at t=1767225600.25")) << msg;
		EXPECT_TRUE(contains(msg, expected)) << "expected '" << expected << "' in: " << msg;
	}
}

TEST(StereoRectifierParameters, LoadAndValidate)
{
	StereoRectifier::Parameters p;
	p.loadFromConfigFile(mrpt::config::CConfigFileMemory(std::string("[r]\nalpha = 0.5\n")), "r");
	EXPECT_DOUBLE_EQ(p.alpha, 0.5);
	EXPECT_THROW(p.loadFromConfigFile(mrpt::config::CConfigFileMemory(std::string("[r]\nalpha = 2\n")), "r"), ConfigError);
	EXPECT_THROW(p.loadFromConfigFile(mrpt::config::CConfigFileMemory(std::string("[r]\nalfa = 0\n")), "r"), ConfigError);
	StereoRectifier::Parameters q;
	q.loadFromConfigFile(mrpt::config::CConfigFileMemory(std::string("[r]\nmax_width_px = 640\n")), "r");
	EXPECT_EQ(q.max_width_px, 640);
	EXPECT_THROW(q.loadFromConfigFile(mrpt::config::CConfigFileMemory(std::string("[r]\nmax_width_px = -1\n")), "r"), ConfigError);
}

}  // namespace lsm::stereo
