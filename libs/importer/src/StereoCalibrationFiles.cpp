#include "lsm/importer/StereoCalibrationFiles.h"

#include "FiniteNumber.h"

#include <mrpt/containers/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <opencv2/core.hpp>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "lsm/core/FileUtils.h"

namespace lsm::importer
{
namespace
{
[[noreturn]] void fail(const std::string& file, const std::string& msg) { throw std::runtime_error("calibration '" + file + "': " + msg); }

/** "key: values" / "key=values" lines of a text calibration file (KITTI, Middlebury). */
std::map<std::string, std::string> readKeyValues(const std::string& path, char sep)
{
	if (!std::filesystem::exists(path)) fail(path, "file does not exist");
	std::map<std::string, std::string> kv;
	std::istringstream in(readTextFile(path));
	for (std::string line; std::getline(in, line);)
	{
		const auto p = line.find(sep);
		if (p == std::string::npos) continue;
		std::string k = line.substr(0, p);
		k.erase(0, k.find_first_not_of(" \t"));
		k.erase(k.find_last_not_of(" \t\r") + 1);
		kv[k] = line.substr(p + 1);
	}
	return kv;
}

/** Parses exactly `n` numbers (separators: blanks, ';', '[', ']', ','); throws naming file and key. */
std::vector<double> numbers(const std::string& text, size_t n, const std::string& file, const std::string& key)
{
	std::string t = text;
	for (char& c : t)
		if (c == ';' || c == '[' || c == ']' || c == ',') c = ' ';
	std::istringstream in(t);
	std::vector<double> v;
	for (std::string w; in >> w;)
	{
		const auto d = detail::finiteNumber(w);
		if (!d) fail(file, "key '" + key + "': '" + w + "' is not a finite number");
		v.push_back(*d);
	}
	if (v.size() != n) fail(file, "key '" + key + "': expected " + std::to_string(n) + " numbers, found " + std::to_string(v.size()));
	return v;
}

mrpt::img::TCamera pinhole(double fx, double fy, double cx, double cy, int w, int h)
{
	mrpt::img::TCamera c;
	c.ncols = static_cast<uint32_t>(w);
	c.nrows = static_cast<uint32_t>(h);
	c.setIntrinsicParamsFromValues(fx, fy, cx, cy);
	c.dist.fill(0.0);
	return c;
}

mrpt::img::TStereoCamera stereo(const mrpt::img::TCamera& l, const mrpt::img::TCamera& r, double baseline_m)
{
	mrpt::img::TStereoCamera s;
	s.leftCamera = l;
	s.rightCamera = r;
	s.rightCameraPose = mrpt::math::TPose3DQuat(baseline_m, 0, 0, 1, 0, 0, 0);
	return s;
}

/** Left and right 3x4 projection matrices (row-major) -> stereo calibration. */
mrpt::img::TStereoCamera fromProjections(const std::vector<double>& pl, const std::vector<double>& pr, int w, int h, const std::string& file)
{
	if (pl[0] <= 0 || pr[0] <= 0) fail(file, "projection matrix with fx <= 0");
	const double b = pl[3] / pl[0] - pr[3] / pr[0];
	return stereo(pinhole(pl[0], pl[5], pl[2], pl[6], w, h), pinhole(pr[0], pr[5], pr[2], pr[6], w, h), b);
}

/** Size and 3x4 projection matrix of one camera-info file (ROS YAML or OpenCV FileStorage). */
void readCameraInfo(const std::string& path, int& w, int& h, std::vector<double>& P)
{
	if (!std::filesystem::exists(path)) fail(path, "file does not exist");
	const std::string text = readTextFile(path);
	if (text.rfind("%YAML", 0) == 0)
	{
		cv::FileStorage fs(path, cv::FileStorage::READ);
		cv::Mat m;
		for (const char* k : {"projection_matrix", "P"})
			if (!fs[k].empty())
			{
				if (fs[k].isMap() && !fs[k]["data"].empty() && fs[k]["dt"].empty())
					fs[k]["data"] >> P;
				else
				{
					fs[k] >> m;
					m.convertTo(m, CV_64F);
					P.assign(m.begin<double>(), m.end<double>());
				}
				break;
			}
		w = fs["image_width"].empty() ? 0 : static_cast<int>(fs["image_width"]);
		h = fs["image_height"].empty() ? 0 : static_cast<int>(fs["image_height"]);
	}
	else
	{
		mrpt::containers::yaml y;
		try
		{
			y = mrpt::containers::yaml::FromText(text);
		}
		catch (const std::exception& e)
		{
			fail(path, std::string("not valid YAML: ") + e.what());
		}
		if (!y.has("projection_matrix") || !y["projection_matrix"].has("data")) fail(path, "key 'projection_matrix' (with 'data') is missing");
		for (const auto& v : y["projection_matrix"]["data"].asSequence()) P.push_back(v.as<double>());
		w = y.has("image_width") ? y["image_width"].as<int>() : 0;
		h = y.has("image_height") ? y["image_height"].as<int>() : 0;
	}
	if (P.size() != 12) fail(path, "key 'projection_matrix': expected 12 numbers (3x4), found " + std::to_string(P.size()));
	for (double v : P)
		if (!std::isfinite(v)) fail(path, "key 'projection_matrix': non-finite value");
	if (w <= 0 || h <= 0) fail(path, "keys 'image_width' and 'image_height' must be > 0");
}
}  // namespace

std::string detectCalibrationFormat(const std::string& path)
{
	if (!std::filesystem::exists(path)) fail(path, "file does not exist");
	const std::string t = readTextFile(path);
	if (t.find("P_rect_0") != std::string::npos || t.find("P0:") != std::string::npos) return "kitti";
	if (t.find("cam0=") != std::string::npos || t.find("doffs") != std::string::npos) return "middlebury";
	if (t.find("projection_matrix") != std::string::npos || t.rfind("%YAML", 0) == 0) return "ros";
	fail(path, "unknown calibration format (expected KITTI P_rect_0N:/PN:, Middlebury cam0=/doffs=, or a camera_info YAML)");
}

mrpt::img::TStereoCamera readKittiCalibration(const std::string& path, int left_cam, int width, int height)
{
	if (left_cam != 0 && left_cam != 2) fail(path, "left camera must be 0 (greyscale pair 0/1) or 2 (colour pair 2/3), not " + std::to_string(left_cam));
	const auto kv = readKeyValues(path, ':');
	const bool raw = kv.count("P_rect_0" + std::to_string(left_cam)) > 0;
	auto key = [&](int cam) { return raw ? "P_rect_0" + std::to_string(cam) : "P" + std::to_string(cam); };
	for (int cam : {left_cam, left_cam + 1})
		if (!kv.count(key(cam))) fail(path, "key '" + key(cam) + "' is missing");
	const auto pl = numbers(kv.at(key(left_cam)), 12, path, key(left_cam));
	const auto pr = numbers(kv.at(key(left_cam + 1)), 12, path, key(left_cam + 1));
	int w = width, h = height;
	const std::string skey = "S_rect_0" + std::to_string(left_cam);
	if (raw && kv.count(skey))
	{
		const auto s = numbers(kv.at(skey), 2, path, skey);
		w = static_cast<int>(std::lround(s[0]));
		h = static_cast<int>(std::lround(s[1]));
	}
	if (w <= 0 || h <= 0) fail(path, "no image size (key '" + skey + "') and none given");
	auto cal = fromProjections(pl, pr, w, h, path);
	validateRectifiedCalibration(cal, "calibration '" + path + "' (" + key(left_cam) + "/" + key(left_cam + 1) + ")");
	return cal;
}

mrpt::img::TStereoCamera readMiddleburyCalibration(const std::string& path)
{
	const auto kv = readKeyValues(path, '=');
	for (const char* k : {"cam0", "baseline", "width", "height"})
		if (!kv.count(k)) fail(path, std::string("key '") + k + "' is missing");
	const auto k0 = numbers(kv.at("cam0"), 9, path, "cam0");
	const double doffs = kv.count("doffs") ? numbers(kv.at("doffs"), 1, path, "doffs")[0] : 0.0;
	const double baseline_mm = numbers(kv.at("baseline"), 1, path, "baseline")[0];
	const int w = static_cast<int>(numbers(kv.at("width"), 1, path, "width")[0]);
	const int h = static_cast<int>(numbers(kv.at("height"), 1, path, "height")[0]);
	std::vector<double> k1 = k0;
	k1[2] += doffs;
	if (kv.count("cam1"))
	{
		k1 = numbers(kv.at("cam1"), 9, path, "cam1");
		if (std::abs(k1[2] - k0[2] - doffs) > 0.01)
			fail(path, "inconsistent: cam1 cx - cam0 cx = " + std::to_string(k1[2] - k0[2]) + " px but doffs = " + std::to_string(doffs) + " px");
	}
	if (std::abs(k0[1]) > 1e-9 || std::abs(k0[3]) > 1e-9 || k0[8] != 1.0) fail(path, "key 'cam0': expected [f 0 cx; 0 f cy; 0 0 1]");
	auto cal = stereo(pinhole(k0[0], k0[4], k0[2], k0[5], w, h), pinhole(k1[0], k1[4], k1[2], k1[5], w, h), baseline_mm * 1e-3);
	validateRectifiedCalibration(cal, "calibration '" + path + "'");
	return cal;
}

mrpt::img::TStereoCamera readCameraInfoPair(const std::string& left_path, const std::string& right_path)
{
	int wl = 0, hl = 0, wr = 0, hr = 0;
	std::vector<double> pl, pr;
	readCameraInfo(left_path, wl, hl, pl);
	readCameraInfo(right_path, wr, hr, pr);
	if (wl != wr || hl != hr)
		fail(right_path, "image size " + std::to_string(wr) + "x" + std::to_string(hr) + " differs from the left camera's (" + left_path + "): " +
							 std::to_string(wl) + "x" + std::to_string(hl));
	if (std::abs(pl[3]) > 1e-9) fail(left_path, "the left camera's projection_matrix must have P[0,3] = 0 (it is the reference camera)");
	auto cal = fromProjections(pl, pr, wl, hl, right_path);
	validateRectifiedCalibration(cal, "calibration '" + left_path + "' + '" + right_path + "'");
	return cal;
}

void validateRectifiedCalibration(const mrpt::img::TStereoCamera& cal, const std::string& source)
{
	const auto& l = cal.leftCamera;
	const auto& r = cal.rightCamera;
	auto bad = [&](const std::string& msg) { throw std::runtime_error(source + ": " + msg); };
	for (const auto* c : {&l, &r})
	{
		if (!(c->fx() > 0) || !(c->fy() > 0) || !std::isfinite(c->cx()) || !std::isfinite(c->cy())) bad("focal lengths must be > 0 and finite");
		if (c->ncols == 0 || c->nrows == 0) bad("image size must be > 0");
	}
	if (l.ncols != r.ncols || l.nrows != r.nrows) bad("left and right image sizes differ");
	if (std::abs(l.fy() - r.fy()) > 1e-6 * l.fy() || std::abs(l.cy() - r.cy()) > 0.01)
		bad("not a rectified pair: fy/cy differ between left (" + std::to_string(l.fy()) + ", " + std::to_string(l.cy()) + ") and right (" +
			std::to_string(r.fy()) + ", " + std::to_string(r.cy()) + ")");
	if (!(baselineOf(cal) > 0) || !std::isfinite(baselineOf(cal)))
		bad("baseline " + std::to_string(baselineOf(cal)) + " m: must be > 0 (right camera to the right of the left one)");
}

}  // namespace lsm::importer
