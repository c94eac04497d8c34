#pragma once
/** @file GroundCalibration.h
 * The camera's mounting checked against the floor (beyond the papers, which assume a calibrated
 * rig). A recorded cameraPose that is off by 2 deg of pitch tilts the whole map: over 5 m the floor
 * rises or falls 17 cm, and on the shipped auditorium scene (lsm-build cs) the true-negative rate
 * drops from 81 to 46 %. Real rigs are rarely known to a degree.
 *
 * At the start of a run the robot stands on its floor, so the ground in front of it lies in the
 * robot frame's z = 0 plane. Per frame, fitFrame() takes the frame's stereo points in the robot
 * frame (with the recorded mounting), keeps those in a box ahead of the robot near z = 0
 * ([min_x_m, max_x_m] x [-half_width_m, half_width_m] x [-z_band_m, z_band_m]), fits a plane
 * z = a x + b y + c to them by RANSAC (deterministic) and least squares on the inliers, and turns
 * it into the correction that makes it the z = 0 plane: a turn of the camera about its centre by
 * pitch = atan2(a, sqrt(1 + b^2)) (positive = more downward), roll = atan2(-b, 1), then a height
 * change dz = (camera's distance to the plane) - (its recorded height). These are the
 * StereoRectifier::correctedMounting() arguments.
 *
 * combine() takes the median of the frames that fitted (enough points, enough inliers) and decides:
 * too few frames, or a correction beyond max_correction_deg / max_height_correction_m (the floor
 * ahead is not the robot's: a ramp, a kerb) -> nothing applied. Otherwise pitch and roll each
 * count when beyond dead_band_deg with the frames agreeing on it (median absolute deviation at
 * most max_spread_deg; a narrow view measures roll worse than pitch), the height when an angle
 * counts or it is beyond dead_band_m; what counts is applied if the mode is "correct".
 */
#include <mrpt/config/CLoadableOptions.h>

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "lsm/stereo/StereoRig.h"

namespace lsm::stereo
{
/** One frame's floor fit, as a mounting correction. */
struct GroundFrameFit
{
	bool ok = false;
	double pitch_rad = 0, roll_rad = 0, dz_m = 0;
	int points = 0;	 //!< candidate points in the box
	int inliers = 0;
	double rms_m = 0;  //!< of the inliers to the fitted plane
};

/** The run's verdict from its first frames. */
struct GroundCalibrationResult
{
	std::string mode;  //!< the Parameters::mode it was made with
	int frames = 0, frames_fitted = 0;
	double pitch_deg = 0, roll_deg = 0, dz_m = 0;  //!< median correction (0 when no frame fitted)
	double pitch_spread_deg = 0, roll_spread_deg = 0;  //!< median absolute deviations over the fitted frames
	/** The correction the verdict makes (an angle in the dead band or too noisy stays 0); applied
	 * to the run's frames when `applied` (mode correct). */
	double correction_pitch_deg = 0, correction_roll_deg = 0, correction_dz_m = 0;
	bool applied = false;
	std::string reason;	 //!< why it is or is not applied, one sentence
};

class GroundCalibration
{
   public:
	/** [camera_calibration] section. Field name = .ini key. */
	struct Parameters : mrpt::config::CLoadableOptions
	{
		/** off: nothing is measured | report: measured and reported, not applied | correct: applied
		 * to every frame of the run when the verdict allows it. */
		std::string mode = "off";
		int frames = 10;  //!< first stereo frames measured, [1, 100]
		double min_x_m = 0.5, max_x_m = 6.0;  //!< ground box ahead of the robot [m]
		double half_width_m = 1.5;	//!< and to both sides [m]
		double z_band_m = 0.4;	//!< and around z = 0 (the recorded mounting's ground) [m]
		double inlier_m = 0.04;	 //!< RANSAC inlier distance [m]
		int sample_step_px = 4;	 //!< every n-th row and column of the disparity, [1, 64]
		/** The fit's disparity: [stereo_cs] with its updown_check on (SGBM's top-down aggregation
		 * tilts the floor by up to 2 deg; matched upside down too it does not at 640 px, but at
		 * 320 x 240 the fit gets noisier and biased; see config/build-cs.ini). */
		bool updown_check = false;
		/** The fit's SGBM mode, when [stereo_cs] uses SGBM: empty = [stereo_cs]'s own; hh4 (four
		 * paths, both ways vertically) does not tilt the floor, at about 9x the time of 3way. */
		std::string sgbm_mode;
		int min_points = 300;  //!< a frame fits with at least this many inliers
		double min_inlier_fraction = 0.5;  //!< ... and this share of the box's points
		int min_frames = 3;	 //!< frames that fitted, at least, [1, frames]
		double max_spread_deg = 0.5;  //!< frames disagreeing more than this: not applied
		double max_correction_deg = 5.0;  //!< larger pitch or roll corrections: not applied
		double max_height_correction_m = 0.2;  //!< larger height corrections: not applied
		double dead_band_deg = 1.0;	 //!< pitch or roll within this: not corrected [deg]
		double dead_band_m = 0.03;	//!< height within this (and no angle corrected): not corrected [m]

		void loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section) override;
		void saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const override;
		void validate(const std::string& section = "camera_calibration") const;
	};

	GroundCalibration() = default;
	explicit GroundCalibration(const Parameters& p);

	/** One frame: `disparity_px` of a pair with geometry `rig` (its T_robot_cam the mounting to check). */
	GroundFrameFit fitFrame(const cv::Mat& disparity_px, const StereoRig& rig) const;
	/** The verdict from the frames' fits. */
	GroundCalibrationResult combine(const std::vector<GroundFrameFit>& fits) const;
	const Parameters& parameters() const { return p_; }

   private:
	Parameters p_;
};

}  // namespace lsm::stereo
