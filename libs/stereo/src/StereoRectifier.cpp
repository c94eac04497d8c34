#include "lsm/stereo/StereoRectifier.h"

#include <opencv2/imgproc.hpp>

#include <mrpt/config/CConfigFileBase.h>
#include <mrpt/img/CImage.h>
#include <mrpt/obs/CObservationStereoImages.h>
#include <mrpt/system/datetime.h>
#include <mrpt/vision/CStereoRectifyMap.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "lsm/core/Params.h"
#include "lsm/core/Trajectory.h"

namespace lsm::stereo
{
namespace
{
bool sameCamera(const mrpt::img::TCamera& a, const mrpt::img::TCamera& b)
{
	for (int i = 0; i < 3; ++i)
		for (int j = 0; j < 3; ++j)
			if (a.intrinsicParams(i, j) != b.intrinsicParams(i, j)) return false;
	return a.ncols == b.ncols && a.nrows == b.nrows && a.dist == b.dist;
}

bool sameCalibration(const mrpt::img::TStereoCamera& a, const mrpt::img::TStereoCamera& b)
{
	for (int i = 0; i < 7; ++i)
		if (a.rightCameraPose[i] != b.rightCameraPose[i]) return false;
	return sameCamera(a.leftCamera, b.leftCamera) && sameCamera(a.rightCamera, b.rightCamera);
}

bool zeroDistortion(const mrpt::img::TCamera& c)
{
	for (const double k : c.dist)
		if (k != 0) return false;
	return true;
}

/** Rotation angle of a pose [rad]. */
double rotationAngle(const mrpt::poses::CPose3D& p)
{
	const auto R = p.getRotationMatrix();
	return std::acos(std::clamp((R(0, 0) + R(1, 1) + R(2, 2) - 1.0) / 2.0, -1.0, 1.0));
}

/** The "Message:" line of an MRPT exception (without its call stack), else the whole text. */
std::string shortMessage(const std::exception& e)
{
	const std::string s = e.what();
	const auto b = s.find("Message:");
	if (b == std::string::npos) return s;
	const auto start = s.find_first_not_of(' ', b + 8);
	return s.substr(start, s.find('\n', start) - start);
}

/** The observation's image as a cv::Mat sharing its pixels (loads external images); empty if none. */
cv::Mat imageOf(const mrpt::img::CImage& img, const mrpt::obs::CObservationStereoImages& obs, const char* which)
{
	// CImage::isEmpty() is also true for a not yet loaded external image (MRPT 2.5).
	if (!img.isExternallyStored() && img.isEmpty()) return cv::Mat();
	try
	{
		return img.asCvMat<cv::Mat>(mrpt::img::SHALLOW_COPY);
	}
	catch (const std::exception& e)
	{
		throw std::invalid_argument(StereoRectifier::describe(obs) + ": cannot load the " + which + " image: " + shortMessage(e));
	}
}

void checkCamera(const mrpt::img::TCamera& c, const cv::Mat& img, const mrpt::obs::CObservationStereoImages& obs, const std::string& which)
{
	const std::string who = StereoRectifier::describe(obs) + ": " + which + " camera ";
	if (!(c.fx() > 0 && c.fy() > 0 && std::isfinite(c.fx()) && std::isfinite(c.fy())))
		throw std::invalid_argument(who + "focal length fx = " + std::to_string(c.fx()) + ", fy = " + std::to_string(c.fy()) + " must be finite and > 0");
	if (!std::isfinite(c.cx()) || !std::isfinite(c.cy())) throw std::invalid_argument(who + "principal point is not finite");
	for (const double k : c.dist)
		if (!std::isfinite(k)) throw std::invalid_argument(who + "distortion is not finite");
	if (static_cast<int>(c.ncols) != img.cols || static_cast<int>(c.nrows) != img.rows)
		throw std::invalid_argument(who + "calibration is for " + std::to_string(c.ncols) + "x" + std::to_string(c.nrows) + " but the image is " +
									std::to_string(img.cols) + "x" + std::to_string(img.rows));
}

void checkPoses(const mrpt::obs::CObservationStereoImages& obs)
{
	const std::string who = StereoRectifier::describe(obs) + ": ";
	const mrpt::poses::CPose3D right(obs.rightCameraPose);
	if (!isFinitePose(right)) throw std::invalid_argument(who + "rightCameraPose is not finite");
	if (!isFinitePose(mrpt::poses::CPose3D(obs.cameraPose))) throw std::invalid_argument(who + "cameraPose is not finite");
	const double b = obs.rightCameraPose.m_coords.norm();
	if (!(b > 1e-6)) throw std::invalid_argument(who + "baseline (norm of rightCameraPose translation) = " + std::to_string(b) + " m must be > 0");
	const auto& t = obs.rightCameraPose.m_coords;
	if (!(std::abs(t[0]) > std::abs(t[1]) && std::abs(t[0]) > std::abs(t[2])))
		throw std::invalid_argument(who + "rightCameraPose translation is not mostly along the camera x axis (not a horizontal stereo rig)");
}

StereoRig rigFrom(const mrpt::img::TCamera& left, double baseline_m, const mrpt::poses::CPose3D& T_robot_cam)
{
	StereoRig r;
	r.width = static_cast<int>(left.ncols);
	r.height = static_cast<int>(left.nrows);
	r.fx = left.fx();
	r.fy = left.fy();
	r.cx = left.cx();
	r.cy = left.cy();
	r.baseline_m = baseline_m;
	r.T_robot_cam = T_robot_cam;
	return r;
}
}  // namespace

struct StereoRectifier::Impl
{
	mrpt::vision::CStereoRectifyMap map;
	int builds = 0;
};

void StereoRectifier::Parameters::loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section)
{
	requireKnownKeys(cfg, section, {"alpha", "rectified_tol_px", "rectified_tol_deg", "max_width_px", "camera_pitch_offset_deg", "camera_roll_offset_deg",
								  "camera_z_offset_m"});
	LSM_LOAD_PARAM(alpha);
	LSM_LOAD_PARAM(rectified_tol_px);
	LSM_LOAD_PARAM(rectified_tol_deg);
	LSM_LOAD_PARAM(max_width_px);
	LSM_LOAD_PARAM(camera_pitch_offset_deg);
	LSM_LOAD_PARAM(camera_roll_offset_deg);
	LSM_LOAD_PARAM(camera_z_offset_m);
	validate(section);
}

void StereoRectifier::Parameters::saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const
{
	MRPT_SAVE_CONFIG_VAR_COMMENT(alpha, "rectification zoom: 0 = only valid pixels, 1 = all source pixels, -1 = OpenCV's choice");
	MRPT_SAVE_CONFIG_VAR_COMMENT(rectified_tol_px, "intrinsics equal within this to count as rectified [px]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(rectified_tol_deg, "right-camera rotation within this to count as rectified [deg]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(max_width_px, "wider pairs are scaled down to this width (intrinsics with them) [px]; 0 = never");
	MRPT_SAVE_CONFIG_VAR_COMMENT(camera_pitch_offset_deg, "cameraPose correction: more downward pitch [deg]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(camera_roll_offset_deg, "cameraPose correction: more roll [deg]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(camera_z_offset_m, "cameraPose correction: camera higher by this [m]");
}

void StereoRectifier::Parameters::validate(const std::string& section) const
{
	requireInRange(section, "alpha", alpha, -1, 1);
	requireInRange(section, "rectified_tol_px", rectified_tol_px, 1e-12, 10);
	requireInRange(section, "rectified_tol_deg", rectified_tol_deg, 1e-12, 10);
	requireInRange(section, "max_width_px", max_width_px, 0, 100000);
	requireInRange(section, "camera_pitch_offset_deg", camera_pitch_offset_deg, -30, 30);
	requireInRange(section, "camera_roll_offset_deg", camera_roll_offset_deg, -30, 30);
	requireInRange(section, "camera_z_offset_m", camera_z_offset_m, -5, 5);
}

StereoRectifier::StereoRectifier() : StereoRectifier(Parameters()) {}
StereoRectifier::StereoRectifier(const Parameters& p) : p_(p), impl_(std::make_unique<Impl>()) { p_.validate(); }
StereoRectifier::~StereoRectifier() = default;
StereoRectifier::StereoRectifier(StereoRectifier&&) noexcept = default;
StereoRectifier& StereoRectifier::operator=(StereoRectifier&&) noexcept = default;

int StereoRectifier::rectifyMapBuilds() const { return impl_->builds; }

std::string StereoRectifier::describe(const mrpt::obs::CObservationStereoImages& obs)
{
	char t[64];
	std::snprintf(t, sizeof(t), "%.6f", mrpt::Clock::toDouble(obs.timestamp));
	return "stereo observation '" + obs.sensorLabel + "' at t=" + t;
}

void StereoRectifier::validate(const mrpt::obs::CObservationStereoImages& obs)
{
	const std::string who = describe(obs) + ": ";
	const cv::Mat left = imageOf(obs.imageLeft, obs, "left");
	if (left.empty()) throw std::invalid_argument(who + "left image is missing");
	if (!obs.hasImageRight) throw std::invalid_argument(who + "right image is missing (hasImageRight = false)");
	const cv::Mat right = imageOf(obs.imageRight, obs, "right");
	if (right.empty()) throw std::invalid_argument(who + "right image is missing");
	if (left.size() != right.size())
		throw std::invalid_argument(who + "left image " + std::to_string(left.cols) + "x" + std::to_string(left.rows) + " and right image " +
									std::to_string(right.cols) + "x" + std::to_string(right.rows) + " differ in size");
	if (left.type() != right.type()) throw std::invalid_argument(who + "left and right images differ in type");
	if (left.depth() != CV_8U || (left.channels() != 1 && left.channels() != 3)) throw std::invalid_argument(who + "images must be 8-bit grey or colour");
	checkCamera(obs.leftCamera, left, obs, "left");
	checkCamera(obs.rightCamera, right, obs, "right");
	checkPoses(obs);
}

bool StereoRectifier::isRectified(const mrpt::obs::CObservationStereoImages& obs) const
{
	const auto &l = obs.leftCamera, &r = obs.rightCamera;
	if (!zeroDistortion(l) || !zeroDistortion(r)) return false;
	const double tol = p_.rectified_tol_px;
	if (std::abs(l.fx() - r.fx()) > tol || std::abs(l.fy() - r.fy()) > tol || std::abs(l.cx() - r.cx()) > tol || std::abs(l.cy() - r.cy()) > tol)
		return false;
	const double tolRad = p_.rectified_tol_deg * M_PI / 180.0;
	const auto& t = obs.rightCameraPose.m_coords;
	const double b = t.norm();
	if (!(t[0] > 0) || std::abs(t[1]) > tolRad * b || std::abs(t[2]) > tolRad * b) return false;
	return rotationAngle(mrpt::poses::CPose3D(obs.rightCameraPose)) <= tolRad;
}

RectifiedStereoPair StereoRectifier::prepare(const mrpt::obs::CObservationStereoImages& obs)
{
	RectifiedStereoPair out = rectify(obs);
	if (p_.max_width_px > 0 && out.left.cols > p_.max_width_px) scaleDown(out, p_.max_width_px);
	if (p_.camera_pitch_offset_deg != 0 || p_.camera_roll_offset_deg != 0 || p_.camera_z_offset_m != 0)
		out.rig.T_robot_cam = correctedMounting(out.rig.T_robot_cam, p_.camera_pitch_offset_deg * M_PI / 180, p_.camera_roll_offset_deg * M_PI / 180,
												p_.camera_z_offset_m);
	if (correction_.pitch_rad != 0 || correction_.roll_rad != 0 || correction_.dz_m != 0)
		out.rig.T_robot_cam = correctedMounting(out.rig.T_robot_cam, correction_.pitch_rad, correction_.roll_rad, correction_.dz_m);
	return out;
}

mrpt::poses::CPose3D StereoRectifier::correctedMounting(const mrpt::poses::CPose3D& T_robot_cam, double pitch_rad, double roll_rad, double dz_m)
{
	const mrpt::poses::CPose3D turn(0, 0, 0, 0, pitch_rad, roll_rad);
	mrpt::poses::CPose3D out;
	out.setRotationMatrix(turn.getRotationMatrix() * T_robot_cam.getRotationMatrix());
	out.x(T_robot_cam.x()), out.y(T_robot_cam.y()), out.z(T_robot_cam.z() + dz_m);
	return out;
}

void StereoRectifier::scaleDown(RectifiedStereoPair& pair, int width)
{
	const double s = static_cast<double>(width) / pair.left.cols;
	const cv::Size size(width, std::max(1, static_cast<int>(std::lround(pair.left.rows * s))));
	// per-axis factors of the actual sizes; pixel centres: x' + 0.5 = (x + 0.5) * s
	const double sx = static_cast<double>(size.width) / pair.left.cols, sy = static_cast<double>(size.height) / pair.left.rows;
	cv::Mat l, r;
	cv::resize(pair.left, l, size, 0, 0, cv::INTER_AREA);
	cv::resize(pair.right, r, size, 0, 0, cv::INTER_AREA);
	pair.left = l, pair.right = r;
	pair.rig = pair.rig.resized(size.width, size.height, sx, sy);
	pair.scale = s;
}

RectifiedStereoPair StereoRectifier::rectify(const mrpt::obs::CObservationStereoImages& obs)
{
	validate(obs);
	RectifiedStereoPair out;
	const double baseline = obs.rightCameraPose.m_coords.norm();
	const mrpt::poses::CPose3D T_robot_cam(obs.cameraPose);
	if (isRectified(obs))
	{
		out.left = imageOf(obs.imageLeft, obs, "left");
		out.right = imageOf(obs.imageRight, obs, "right");
		out.rig = rigFrom(obs.leftCamera, baseline, T_robot_cam);
		return out;
	}
	auto& map = impl_->map;
	const mrpt::img::TStereoCamera calib = obs.getStereoCameraParams();
	if (!map.isSet() || !sameCalibration(map.getCameraParams(), calib))
	{
		map.setAlpha(p_.alpha);
		map.enableBothCentersCoincide(true);
		map.setFromCamParams(calib);
		++impl_->builds;
	}
	mrpt::img::CImage left, right;
	map.rectify(obs.imageLeft, obs.imageRight, left, right);
	out.left = left.asCvMat<cv::Mat>(mrpt::img::SHALLOW_COPY);
	out.right = right.asCvMat<cv::Mat>(mrpt::img::SHALLOW_COPY);
	// R1 (getLeftCameraRot) maps original left-camera coordinates to rectified ones, so the
	// rectified camera's pose in the original camera frame is the inverse rotation.
	mrpt::poses::CPose3D T_cam_rect(map.getLeftCameraRot());
	T_cam_rect.inverse();
	out.rig = rigFrom(map.getRectifiedLeftImageParams(), baseline, T_robot_cam + T_cam_rect);
	out.rectified_here = true;
	return out;
}

}  // namespace lsm::stereo
