// GroundCalibration: the floor of an analytic disparity map (a camera whose true mounting differs
// from the recorded one) gives back the difference; obstacles do not move it; the verdict rules on
// hand-made fits; parameter errors. CorrelationStereo's up-down check, whose effect on the floor
// the same fit measures.
#include <gtest/gtest.h>
#include <mrpt/config/CConfigFileMemory.h>

#include <cmath>
#include <iostream>

#include "SsTestScene.h"
#include "lsm/core/Params.h"
#include "lsm/core/Trajectory.h"
#include "lsm/stereo/CorrelationStereo.h"
#include "lsm/stereo/DisparityAlgorithm.h"
#include "lsm/stereo/GroundCalibration.h"
#include "lsm/stereo/StereoRectifier.h"

namespace lsm::stereo
{
namespace
{
constexpr double kDeg = M_PI / 180.0;

/** 640 x 480, 60 deg, baseline 0.12 m: the lsm-sim camera, mounted as given. */
StereoRig rigAt(double z_m, double pitch_down_deg, double roll_deg = 0)
{
	StereoRig rig;
	rig.width = 640, rig.height = 480;
	rig.fx = rig.fy = 320 / std::tan(30 * kDeg);
	rig.cx = 319.5, rig.cy = 239.5;
	rig.baseline_m = 0.12;
	rig.T_robot_cam = cameraPoseOnRobot(0.1, 0.0, z_m, 0.0, pitch_down_deg * kDeg, roll_deg * kDeg);
	return rig;
}

/** The disparity a camera mounted at `truth` sees of the floor z = 0 (invalid above the horizon). */
cv::Mat floorDisparity(const StereoRig& truth)
{
	cv::Mat d(truth.height, truth.width, CV_32FC1, cv::Scalar(kInvalidDisparity));
	const auto R = truth.T_robot_cam.getRotationMatrix();
	const double cz = truth.T_robot_cam.z();
	for (int v = 0; v < truth.height; ++v)
		for (int u = 0; u < truth.width; ++u)
		{
			// ray (X/Z, Y/Z, 1) in the camera; its robot-frame z component per unit of depth Z
			const double rx = (u - truth.cx) / truth.fx, ry = (v - truth.cy) / truth.fy;
			const double dz = R(2, 0) * rx + R(2, 1) * ry + R(2, 2);
			if (dz >= -1e-6) continue;
			const double Z = -cz / dz;	// depth where the ray meets z = 0
			d.at<float>(v, u) = static_cast<float>(truth.fx * truth.baseline_m / Z);
		}
	return d;
}

GroundCalibration::Parameters defaults()
{
	GroundCalibration::Parameters p;
	p.mode = "correct";
	return p;
}
}  // namespace

TEST(GroundCalibration, RecoversPitchRollAndHeightOfTheTrueMounting)
{
	const GroundCalibration cal(defaults());
	const StereoRig recorded = rigAt(1.2, 20.0);
	// Pitch only: the camera is really pitched 22 deg down, so the correction is +2 deg (more down).
	{
		const auto f = cal.fitFrame(floorDisparity(rigAt(1.2, 22.0)), recorded);
		ASSERT_TRUE(f.ok) << f.points << " points, " << f.inliers << " inliers";
		EXPECT_NEAR(f.pitch_rad / kDeg, 2.0, 0.02);
		EXPECT_NEAR(f.roll_rad / kDeg, 0.0, 0.02);
		EXPECT_NEAR(f.dz_m, 0.0, 0.002);
		EXPECT_LT(f.rms_m, 1e-3);
	}
	// Height only: 1.3 m instead of 1.2.
	{
		const auto f = cal.fitFrame(floorDisparity(rigAt(1.3, 20.0)), recorded);
		ASSERT_TRUE(f.ok);
		EXPECT_NEAR(f.pitch_rad / kDeg, 0.0, 0.02);
		EXPECT_NEAR(f.dz_m, 0.1, 0.002);
	}
	// All three at once, the truth made by correctedMounting itself: the fit returns its arguments,
	// and the recorded rig corrected by them sees a level floor at z = 0.
	StereoRig truth = recorded;
	truth.T_robot_cam = StereoRectifier::correctedMounting(recorded.T_robot_cam, -1.5 * kDeg, 1.0 * kDeg, -0.05);
	const cv::Mat disparity = floorDisparity(truth);
	const auto f = cal.fitFrame(disparity, recorded);
	ASSERT_TRUE(f.ok);
	EXPECT_NEAR(f.pitch_rad / kDeg, -1.5, 0.02);
	EXPECT_NEAR(f.roll_rad / kDeg, 1.0, 0.02);
	EXPECT_NEAR(f.dz_m, -0.05, 0.002);
	StereoRig corrected = recorded;
	corrected.T_robot_cam = StereoRectifier::correctedMounting(recorded.T_robot_cam, f.pitch_rad, f.roll_rad, f.dz_m);
	const auto again = cal.fitFrame(disparity, corrected);
	ASSERT_TRUE(again.ok);
	EXPECT_NEAR(again.pitch_rad / kDeg, 0.0, 0.01);
	EXPECT_NEAR(again.roll_rad / kDeg, 0.0, 0.01);
	EXPECT_NEAR(again.dz_m, 0.0, 0.001);
}

TEST(GroundCalibration, ObstaclesInTheBoxDoNotMoveTheFit)
{
	const GroundCalibration cal(defaults());
	const StereoRig recorded = rigAt(1.2, 20.0);
	cv::Mat d = floorDisparity(rigAt(1.2, 21.0));
	// A fronto-parallel box face 2.5 m ahead filling a quarter of the lower image (its points lie
	// in the ground box up to z_band_m): 30 % of the box's points.
	const float box = static_cast<float>(recorded.fx * recorded.baseline_m / 2.5);
	d(cv::Rect(200, 300, 240, 120)).setTo(box);
	const auto f = cal.fitFrame(d, recorded);
	ASSERT_TRUE(f.ok);
	EXPECT_NEAR(f.pitch_rad / kDeg, 1.0, 0.05);
	EXPECT_NEAR(f.dz_m, 0.0, 0.005);
	EXPECT_LT(f.inliers, f.points);	 // the box's points were left out
}

TEST(GroundCalibration, TooLittleFloorDoesNotFit)
{
	const GroundCalibration cal(defaults());
	const StereoRig recorded = rigAt(1.2, 20.0);
	cv::Mat d(480, 640, CV_32FC1, cv::Scalar(kInvalidDisparity));
	floorDisparity(recorded)(cv::Rect(300, 470, 20, 10)).copyTo(d(cv::Rect(300, 470, 20, 10)));  // 200 pixels, 12 samples
	const auto f = cal.fitFrame(d, recorded);
	EXPECT_FALSE(f.ok);
	EXPECT_LT(f.points, 300);
	// A camera looking at the sky (pitched up 40 deg) sees no floor in the box either.
	EXPECT_FALSE(cal.fitFrame(floorDisparity(rigAt(1.2, -40.0)), recorded).ok);
}

TEST(GroundCalibration, VerdictRules)
{
	auto fit = [](double pitch_deg, double roll_deg, double dz, bool ok = true) {
		GroundFrameFit f;
		f.ok = ok, f.pitch_rad = pitch_deg * kDeg, f.roll_rad = roll_deg * kDeg, f.dz_m = dz;
		return f;
	};
	auto p = defaults();
	ASSERT_DOUBLE_EQ(p.dead_band_deg, 1.0);
	ASSERT_DOUBLE_EQ(p.dead_band_m, 0.03);
	ASSERT_DOUBLE_EQ(p.max_spread_deg, 0.5);
	GroundCalibration cal(p);
	// Median of the fitted frames (an outlier frame and a frame that did not fit left out).
	auto r = cal.combine({fit(2.0, 0.2, 0.03), fit(2.1, 0.1, 0.02), fit(1.9, 0.3, 0.04), fit(7.0, 3.0, 0.5), fit(0, 0, 0, false)});
	EXPECT_EQ(r.frames, 5);
	EXPECT_EQ(r.frames_fitted, 4);
	EXPECT_NEAR(r.pitch_deg, 2.05, 1e-9);  // median of 1.9, 2.0, 2.1, 7.0
	EXPECT_NEAR(r.roll_deg, 0.25, 1e-9);
	EXPECT_NEAR(r.dz_m, 0.035, 1e-9);
	EXPECT_NEAR(r.pitch_spread_deg, 0.1, 1e-9);	 // |x - 2.05|: 0.05, 0.05, 0.15, 4.95 -> 0.1
	EXPECT_TRUE(r.applied) << r.reason;
	// Pitch and height corrected; roll is within the dead band and stays as recorded.
	EXPECT_NEAR(r.correction_pitch_deg, 2.05, 1e-9);
	EXPECT_EQ(r.correction_roll_deg, 0.0);
	EXPECT_NEAR(r.correction_dz_m, 0.035, 1e-9);
	EXPECT_NE(r.reason.find("roll within the dead band"), std::string::npos) << r.reason;
	// Roll beyond the dead band but measured inconsistently (spread 1.5): pitch only.
	r = cal.combine({fit(2.0, 0.0, 0), fit(2.0, 1.5, 0), fit(2.0, 3.0, 0)});
	EXPECT_TRUE(r.applied) << r.reason;
	EXPECT_NEAR(r.correction_pitch_deg, 2.0, 1e-9);
	EXPECT_EQ(r.correction_roll_deg, 0.0);
	EXPECT_NE(r.reason.find("roll too noisy"), std::string::npos) << r.reason;
	// The same in report mode: measured, not applied.
	p.mode = "report";
	r = GroundCalibration(p).combine({fit(2.0, 0, 0), fit(2.1, 0, 0), fit(1.9, 0, 0)});
	EXPECT_FALSE(r.applied);
	EXPECT_NEAR(r.correction_pitch_deg, 2.0, 1e-9);	 // what it would have corrected
	EXPECT_NE(r.reason.find("report"), std::string::npos) << r.reason;
	// Too few frames, disagreeing frames, too large, within the dead band.
	r = cal.combine({fit(2.0, 0, 0), fit(2.0, 0, 0), fit(0, 0, 0, false)});
	EXPECT_FALSE(r.applied);
	EXPECT_NE(r.reason.find("only 2 of 3"), std::string::npos) << r.reason;
	r = cal.combine({fit(0.0, 0, 0), fit(2.0, 0, 0), fit(4.0, 0, 0)});
	EXPECT_FALSE(r.applied);
	EXPECT_NE(r.reason.find("disagree"), std::string::npos) << r.reason;
	r = cal.combine({fit(6.0, 0, 0), fit(6.0, 0, 0), fit(6.0, 0, 0)});
	EXPECT_FALSE(r.applied);
	EXPECT_NE(r.reason.find("max_correction_deg"), std::string::npos) << r.reason;
	r = cal.combine({fit(0.0, 0, 0.3), fit(0.0, 0, 0.3), fit(0.0, 0, 0.3)});
	EXPECT_FALSE(r.applied);
	r = cal.combine({fit(0.8, -0.8, 0.02), fit(0.8, -0.8, 0.02), fit(0.8, -0.8, 0.02)});
	EXPECT_FALSE(r.applied);
	EXPECT_NE(r.reason.find("dead band"), std::string::npos) << r.reason;
	r = cal.combine({fit(0.8, -0.8, 0.05), fit(0.8, -0.8, 0.05), fit(0.8, -0.8, 0.05)});	 // the height is out of its band
	EXPECT_TRUE(r.applied) << r.reason;
	EXPECT_EQ(r.correction_pitch_deg, 0.0);
	EXPECT_NEAR(r.correction_dz_m, 0.05, 1e-9);
	r = cal.combine({});
	EXPECT_FALSE(r.applied);
	EXPECT_EQ(r.frames_fitted, 0);
}

TEST(GroundCalibration, ParametersAreCheckedByName)
{
	mrpt::config::CConfigFileMemory cfg;
	cfg.write("camera_calibration", "mode", "always");
	GroundCalibration::Parameters p;
	try
	{
		p.loadFromConfigFile(cfg, "camera_calibration");
		FAIL() << "mode 'always' accepted";
	}
	catch (const ConfigError& e)
	{
		EXPECT_NE(std::string(e.what()).find("[camera_calibration] mode"), std::string::npos) << e.what();
	}
	mrpt::config::CConfigFileMemory typo;
	typo.write("camera_calibration", "frame", "10");
	EXPECT_THROW(p.loadFromConfigFile(typo, "camera_calibration"), ConfigError);
	mrpt::config::CConfigFileMemory mode;
	mode.write("camera_calibration", "sgbm_mode", "5way");
	EXPECT_THROW(p.loadFromConfigFile(mode, "camera_calibration"), ConfigError);
	mrpt::config::CConfigFileMemory range;
	range.write("camera_calibration", "max_x_m", "0.2");  // below min_x_m
	EXPECT_THROW(p.loadFromConfigFile(range, "camera_calibration"), ConfigError);
}

TEST(StereoRectifier, MountingOffsetsTurnTheCameraAboutItsCentre)
{
	const StereoRig rig = rigAt(1.2, 20.0);
	// More pitch down: the same as recording 23 deg; higher by 5 cm; the centre's x, y kept.
	const auto T = StereoRectifier::correctedMounting(rig.T_robot_cam, 3 * kDeg, 0.0, 0.05);
	const auto ref = rigAt(1.25, 23.0).T_robot_cam;
	EXPECT_NEAR((T.getRotationMatrix() - ref.getRotationMatrix()).norm(), 0.0, 1e-9);
	EXPECT_NEAR(T.x(), 0.1, 1e-12);
	EXPECT_NEAR(T.y(), 0.0, 1e-12);
	EXPECT_NEAR(T.z(), 1.25, 1e-12);
	// Roll turns about the robot's x axis: the optical axis (camera z) keeps its elevation for a
	// level camera, while the camera's x axis gains a vertical component of sin(roll).
	const auto level = rigAt(1.2, 0.0).T_robot_cam;
	const auto rolled = StereoRectifier::correctedMounting(level, 0.0, 4 * kDeg, 0.0).getRotationMatrix();
	EXPECT_NEAR(rolled(2, 2), 0.0, 1e-12);	// optical axis still horizontal
	EXPECT_NEAR(std::abs(rolled(2, 0)), std::sin(4 * kDeg), 1e-12);
}

}  // namespace lsm::stereo

namespace lsm::stereo
{
TEST(CorrelationStereoUpDown, TheUpsideDownMatchRemovesOutliersAndKeepsTheFloor)
{
	// updown_check matches the pair upside down too and keeps the mean where both agree. On a
	// rendered two-plane scene with camera noise (std 2 grey levels) on a low-contrast texture:
	// most of the pixels stay, the outliers (> 1 px from the truth) mostly go, and the floor the
	// points show stays level. (Its purpose, SGBM's floor tilt on lsm-sim's renders, is measured
	// in the README: that tilt does not show on this analytic rendering.)
	auto scene = testdata::renderTwoPlaneScene(640, 480);
	cv::RNG rng(7);
	for (cv::Mat* im : {&scene.left, &scene.right})
	{
		cv::Mat f, n(im->size(), CV_32FC3);
		im->convertTo(f, CV_32FC3, 0.3, 90);
		rng.fill(n, cv::RNG::NORMAL, 0, 2);
		cv::Mat(f + n).convertTo(*im, CV_8UC3);
	}
	auto cp = defaults();
	cp.max_x_m = scene.wall_x_m - 0.5;	// the floor only
	const GroundCalibration cal(cp);
	struct Run
	{
		double coverage, bad, pitch_deg;
	};
	auto run = [&](bool updown, bool keep = false) {
		CorrelationStereo::Parameters p;
		p.sgbm_mode = "3way";
		p.min_texture = 0;
		p.num_disparities = 128;
		p.updown_check = updown;
		p.updown_keep = keep;
		CorrelationStereo cs(CorrelationStereo::Matcher::SGBM, p);
		cv::Mat d;
		cs.compute(scene.left, scene.right, d);
		int valid = 0, bad = 0;
		for (int r = 0; r < d.rows; ++r)
			for (int c = 0; c < d.cols; ++c)
				if (d.at<float>(r, c) >= 0)
				{
					++valid;
					bad += std::abs(d.at<float>(r, c) - scene.gt_px.at<float>(r, c)) > 1.0f;
				}
		const auto f = cal.fitFrame(d, scene.rig);
		EXPECT_TRUE(f.ok);
		const Run out{static_cast<double>(valid) / d.total(), static_cast<double>(bad) / std::max(1, valid), f.pitch_rad / kDeg};
		std::cout << "[ updown ] " << (updown ? "with" : "without") << ": coverage " << out.coverage << ", bad " << out.bad << ", floor pitch "
				  << out.pitch_deg << " deg\n";
		return out;
	};
	const auto truth = cal.fitFrame(scene.gt_px, scene.rig);
	ASSERT_TRUE(truth.ok);
	ASSERT_NEAR(truth.pitch_rad / kDeg, 0.0, 0.01);	 // the rendering's floor is level
	const Run plain = run(false), updown = run(true);
	ASSERT_GT(plain.bad, 0.01);	 // there are outliers to remove
	EXPECT_LT(updown.bad, 0.5 * plain.bad);
	EXPECT_GT(updown.coverage, 0.9 * plain.coverage);
	EXPECT_NEAR(updown.pitch_deg, 0.0, 0.2);
	EXPECT_NEAR(plain.pitch_deg, 0.0, 0.2);
	// updown_keep: where the two disagree the upright match stays, so the upright pixels are kept
	// (but for the few the speckle filter, run afterwards, now splits off).
	const Run keep = run(true, true);
	EXPECT_NEAR(keep.coverage, plain.coverage, 0.005);
	EXPECT_LT(keep.bad, plain.bad);	 // the agreeing ones are averaged
}
}  // namespace lsm::stereo
