#include "lsm/stereo/DisparityToPoints.h"

#include <mrpt/config/CConfigFileBase.h>

#include <cmath>
#include <stdexcept>

#include "lsm/core/Params.h"
#include "lsm/stereo/DisparityAlgorithm.h"

namespace lsm::stereo
{
namespace
{
void checkInputs(const cv::Mat& disparity_px, const StereoRig& rig, const cv::Mat& mask)
{
	const std::string who = "DisparityToPoints: ";
	if (!(rig.fx > 0 && rig.fy > 0 && rig.baseline_m > 0)) throw std::invalid_argument(who + "rig focal lengths and baseline must be > 0");
	if (disparity_px.type() != CV_32FC1) throw std::invalid_argument(who + "disparity must be CV_32FC1 (DisparityAlgorithm encoding)");
	if (disparity_px.cols != rig.width || disparity_px.rows != rig.height)
		throw std::invalid_argument(who + "disparity " + std::to_string(disparity_px.cols) + "x" + std::to_string(disparity_px.rows) +
									" does not match the rig's " + std::to_string(rig.width) + "x" + std::to_string(rig.height));
	if (!mask.empty() && (mask.type() != CV_8UC1 || mask.size() != disparity_px.size()))
		throw std::invalid_argument(who + "mask must be CV_8UC1 of the disparity's size");
}

/** A rigid transform in float, row-major rotation. */
struct Transform
{
	float R[9];
	float t[3];
	explicit Transform(const mrpt::poses::CPose3D& T)
	{
		const auto M = T.getRotationMatrix();
		for (int i = 0; i < 3; ++i)
		{
			for (int j = 0; j < 3; ++j) R[3 * i + j] = static_cast<float>(M(i, j));
			t[i] = static_cast<float>(T.m_coords[i]);
		}
	}
	mrpt::math::TPoint3Df apply(float x, float y, float z) const
	{
		return {R[0] * x + R[1] * y + R[2] * z + t[0], R[3] * x + R[4] * y + R[5] * z + t[1], R[6] * x + R[7] * y + R[8] * z + t[2]};
	}
};
}  // namespace

void DisparityToPoints::Parameters::loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section)
{
	requireKnownKeys(cfg, section, {"step_px", "border_px", "min_range_m", "max_range_m", "max_height_sigma_m", "disparity_sigma_px"});
	LSM_LOAD_PARAM(step_px);
	LSM_LOAD_PARAM(border_px);
	LSM_LOAD_PARAM(min_range_m);
	LSM_LOAD_PARAM(max_range_m);
	LSM_LOAD_PARAM(max_height_sigma_m);
	LSM_LOAD_PARAM(disparity_sigma_px);
	validate(section);
}

void DisparityToPoints::Parameters::saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const
{
	MRPT_SAVE_CONFIG_VAR_COMMENT(step_px, "use every step-th row and column, [1, 64]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(border_px, "pixels skipped at each image edge");
	MRPT_SAVE_CONFIG_VAR_COMMENT(min_range_m, "nearest point kept, distance from the camera [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(max_range_m, "farthest point kept, distance from the camera [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(max_height_sigma_m, "drop points whose height error from disparity_sigma_px exceeds this [m], 0 = off");
	MRPT_SAVE_CONFIG_VAR_COMMENT(disparity_sigma_px, "expected disparity error of the matcher [px]");
}

void DisparityToPoints::Parameters::validate(const std::string& section) const
{
	requireInRange(section, "step_px", step_px, 1, 64);
	requireInRange(section, "border_px", border_px, 0, 1000);
	requireInRange(section, "min_range_m", min_range_m, 0, 1e6);
	requireInRange(section, "max_range_m", max_range_m, min_range_m + 1e-9, 1e6);
	requireInRange(section, "max_height_sigma_m", max_height_sigma_m, 0, 100);
	requireInRange(section, "disparity_sigma_px", disparity_sigma_px, 1e-6, 100);
}

DisparityToPoints::DisparityToPoints() : DisparityToPoints(Parameters()) {}
DisparityToPoints::DisparityToPoints(const Parameters& p) : p_(p) { p_.validate(); }

std::optional<mrpt::math::TPoint3D> DisparityToPoints::pixelToCamera(double col, double row, double disparity_px, const StereoRig& rig)
{
	if (!(disparity_px > 0)) return std::nullopt;
	const double z = rig.depthFromDisparity(disparity_px);
	return mrpt::math::TPoint3D((col - rig.cx) * z / rig.fx, (row - rig.cy) * z / rig.fy, z);
}

void DisparityToPoints::compute(const cv::Mat& disparity_px, const StereoRig& rig, const mrpt::poses::CPose3D& T_target_cam, StereoPoints& out,
								const cv::Mat& mask) const
{
	checkInputs(disparity_px, rig, mask);
	out.clear();
	out.width = rig.width;
	const Transform T(T_target_cam);
	out.origin = {T.t[0], T.t[1], T.t[2]};
	const float fB = static_cast<float>(rig.fx * rig.baseline_m), invFx = static_cast<float>(1.0 / rig.fx), invFy = static_cast<float>(1.0 / rig.fy);
	const float cx = static_cast<float>(rig.cx), cy = static_cast<float>(rig.cy);
	const float min2 = static_cast<float>(p_.min_range_m * p_.min_range_m), max2 = static_cast<float>(p_.max_range_m * p_.max_range_m);
	const int b = p_.border_px, s = p_.step_px;
	// Height error of a point = |vertical offset from the camera| * Z / (f B) * sigma_d (see Parameters).
	const bool gate = p_.max_height_sigma_m > 0;
	const float gate_k = static_cast<float>(p_.disparity_sigma_px / (rig.fx * rig.baseline_m)), gate_max = static_cast<float>(p_.max_height_sigma_m);
	out.points.reserve(static_cast<size_t>((rig.width / s + 1) * (rig.height / s + 1)));
	out.pixels.reserve(out.points.capacity());
	for (int r = b; r < rig.height - b; r += s)
	{
		const float* d = disparity_px.ptr<float>(r);
		const uint8_t* m = mask.empty() ? nullptr : mask.ptr<uint8_t>(r);
		const float yPerZ = (static_cast<float>(r) - cy) * invFy;
		for (int c = b; c < rig.width - b; c += s)
		{
			if (!(d[c] > 0) || (m && !m[c])) continue;
			const float z = fB / d[c], x = (static_cast<float>(c) - cx) * invFx * z, y = yPerZ * z;
			const float range2 = x * x + y * y + z * z;
			if (range2 < min2 || range2 > max2) continue;
			const auto q = T.apply(x, y, z);
			if (gate && std::abs(q.z - T.t[2]) * z * gate_k > gate_max) continue;
			out.points.push_back(q);
			out.pixels.push_back(r * rig.width + c);
		}
	}
}

void DisparityToPoints::computeInMap(const cv::Mat& disparity_px, const StereoRig& rig, const mrpt::poses::CPose3D& T_map_robot, StereoPoints& out,
									 const cv::Mat& mask) const
{
	compute(disparity_px, rig, T_map_robot + rig.T_robot_cam, out, mask);
}

}  // namespace lsm::stereo
