#pragma once
/** @file StereoRectifier.h
 * Turns a `CObservationStereoImages` into a rectified pair plus its StereoRig, from the
 * observation's own calibration (leftCamera, rightCamera, rightCameraPose, cameraPose):
 *
 *  - validate(): images present and of one size and type, calibration size equal to the image size,
 *    finite positive focal lengths, a finite non-zero mostly-horizontal baseline, a finite
 *    cameraPose; otherwise std::invalid_argument naming the observation's label and timestamp (the
 *    caller adds the frame number);
 *  - isRectified(): zero distortion on both cameras, identical intrinsics (within
 *    `rectified_tol_px`) and rightCameraPose a pure +x translation (rotation and y/z offset within
 *    `rectified_tol_deg`) -> the images are used as they are (no copy);
 *  - otherwise the pair is rectified with mrpt::vision::CStereoRectifyMap (both principal points made
 *    to coincide, `alpha` as set), whose maps are built once per calibration and cached; the rig
 *    then holds the rectified intrinsics and the rectified left camera's pose
 *    T_robot_cam = cameraPose (+) R1^T, R1 being the rotation OpenCV's stereoRectify applies to the
 *    left camera. (MRPT's in-place CStereoRectifyMap::rectify(obs) composes R1 itself, which is the
 *    inverse rotation, and shares a static buffer between threads; neither is used here.)
 *  - a pair wider than `max_width_px` (> 0) is then scaled down to that width (cv::INTER_AREA, the
 *    same factor on both axes) and the rig's intrinsics with it (f * s, (c + 0.5) * s - 0.5), so
 *    everything downstream (disparity, points, motion cue, lsm-build's overlays) works at that
 *    size: camera rate from a high-resolution camera at an accuracy cost (measured on a 1280 x 720
 *    render of the auditorium scene: 7.8 frames/s at full size, 22.2 at 640 px with more of the
 *    lower floors missed, docs/RIGS.md).
 *  - camera_pitch_offset_deg / camera_roll_offset_deg / camera_z_offset_m (non-zero) correct the
 *    rig's T_robot_cam: R' = R_y(pitch) R_x(roll) R (robot axes, about the camera centre), z' = z + dz.
 *
 * Thread safety: prepare() updates the map cache; use one instance per thread.
 */
#include <mrpt/config/CLoadableOptions.h>

#include <memory>
#include <opencv2/core.hpp>
#include <string>

#include "lsm/stereo/StereoRig.h"

namespace mrpt::obs
{
class CObservationStereoImages;
}

namespace lsm::stereo
{
/** A rectified pair ready for a DisparityAlgorithm, with the geometry to reproject it. */
struct RectifiedStereoPair
{
	cv::Mat left, right;  //!< 8-bit BGR or grey; share the observation's pixels when it was rectified
	StereoRig rig;
	bool rectified_here = false;  //!< true when CStereoRectifyMap was applied
	double scale = 1.0;	 //!< max_width_px: the factor the pair was scaled by (1 = not scaled)
};

class StereoRectifier
{
   public:
	/** .ini section e.g. [stereo_rectify]. Field name = .ini key. */
	struct Parameters : mrpt::config::CLoadableOptions
	{
		double alpha = 0.0;	 //!< CStereoRectifyMap zoom: 0 = only valid pixels, 1 = all source pixels, -1 = OpenCV's choice; [-1, 1]
		double rectified_tol_px = 1e-3;	 //!< intrinsics of both cameras equal within this [px], (0, 10]
		double rectified_tol_deg = 1e-3;  //!< right-camera rotation and y/z direction within this [deg], (0, 10]
		int max_width_px = 0;  //!< wider pairs are scaled down to this width, [0, 100000]; 0 = never
		/** Correction of the observation's cameraPose (a rig whose recorded mounting is off): the
		 * camera is turned, about its own centre and the robot's axes, by this much more pitch
		 * (positive = down) and roll, and raised by camera_z_offset_m. [-30, 30] deg, [-5, 5] m. */
		double camera_pitch_offset_deg = 0.0;
		double camera_roll_offset_deg = 0.0;
		double camera_z_offset_m = 0.0;

		void loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section) override;
		void saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const override;
		void validate(const std::string& section = "stereo_rectify") const;
	};

	StereoRectifier();
	explicit StereoRectifier(const Parameters& p);
	~StereoRectifier();
	StereoRectifier(StereoRectifier&&) noexcept;
	StereoRectifier& operator=(StereoRectifier&&) noexcept;

	/** Validates, rectifies if needed, and returns the pair with its rig. Throws std::invalid_argument
	 * (see validate()). */
	RectifiedStereoPair prepare(const mrpt::obs::CObservationStereoImages& obs);

	/** Throws std::invalid_argument naming the observation and the problem; loads external images. */
	static void validate(const mrpt::obs::CObservationStereoImages& obs);
	/** The rectification test in the file comment (calibration only, no image access). */
	bool isRectified(const mrpt::obs::CObservationStereoImages& obs) const;
	/** "stereo observation 'LABEL' at t=<UNIX seconds>", the prefix of every error message. */
	static std::string describe(const mrpt::obs::CObservationStereoImages& obs);

	/** How many times rectification maps were built (once per distinct calibration). */
	int rectifyMapBuilds() const;
	const Parameters& parameters() const { return p_; }
	/** T_robot_cam turned by pitch (positive = down) and roll about the robot's y and x axes
	 * through the camera centre, and raised by dz (the camera_*_offset keys). */
	static mrpt::poses::CPose3D correctedMounting(const mrpt::poses::CPose3D& T_robot_cam, double pitch_rad, double roll_rad, double dz_m);
	/** A further correction of the same form, applied after the camera_*_offset keys (e.g. the
	 * GroundCalibration verdict of the run); zeros = none. */
	void setMountingCorrection(double pitch_rad, double roll_rad, double dz_m) { correction_ = {pitch_rad, roll_rad, dz_m}; }

   private:
	RectifiedStereoPair rectify(const mrpt::obs::CObservationStereoImages& obs);
	/** Scales the pair to `width` (max_width_px) and its rig's intrinsics with it. */
	static void scaleDown(RectifiedStereoPair& pair, int width);
	struct Impl;
	struct Correction
	{
		double pitch_rad = 0, roll_rad = 0, dz_m = 0;
	} correction_;
	Parameters p_;
	std::unique_ptr<Impl> impl_;
};

}  // namespace lsm::stereo
