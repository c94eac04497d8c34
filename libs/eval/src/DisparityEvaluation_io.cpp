// DisparityEvaluation: Middlebury scene folders, KITTI ground truth, estimate files (PNG, PFM, EXR).
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "lsm/core/FileUtils.h"
#include "lsm/core/ImageFiles.h"
#include "lsm/eval/DisparityEvaluation.h"
#include "lsm/stereo/DisparityAlgorithm.h"

namespace lsm::eval
{
namespace fs = std::filesystem;

namespace
{
constexpr float kInvalid = stereo::kInvalidDisparity;

std::string sizeText(const cv::Mat& m) { return std::to_string(m.cols) + "x" + std::to_string(m.rows); }

cv::Mat readImage(const std::string& path, int flags, const std::string& what)
{
	if (!fs::exists(path)) throw std::runtime_error(what + " '" + path + "' does not exist");
	cv::Mat m = cv::imread(path, flags);
	if (m.empty()) throw std::runtime_error("cannot read " + what + " '" + path + "' as an image");
	return m;
}

/** A mask: grey 8-bit; must match the ground truth's size. */
cv::Mat readMask(const std::string& path, const cv::Size& size)
{
	cv::Mat m = readImage(path, cv::IMREAD_GRAYSCALE, "mask");
	if (m.size() != size) throw std::runtime_error("mask '" + path + "' is " + sizeText(m) + " but groundtruth.png is " + std::to_string(size.width) + "x" + std::to_string(size.height));
	return m;
}

/** Parses line `n` (1-based) of info.txt as a number > 0; integer when `integer`. */
double infoValue(const std::string& path, const std::vector<std::string>& lines, size_t n, const char* name, bool integer)
{
	const std::string where = "'" + path + "' line " + std::to_string(n) + " (" + name + ")";
	if (lines.size() < n) throw std::runtime_error(where + " is missing (expected: scale, then ndisp)");
	std::istringstream is(lines[n - 1]);
	double v = 0;
	std::string rest;
	if (!(is >> v) || (is >> rest) || !(v > 0) || !std::isfinite(v) || (integer && v != std::floor(v)))
		throw std::runtime_error(where + ": '" + lines[n - 1] + "' is not a positive " + (integer ? "integer" : "number"));
	return v;
}

/** PFM (Middlebury v3): "Pf" (grey) or "PF" (colour: first channel), width height, scale (< 0 =
 * little endian), rows bottom to top; non-finite = invalid. */
cv::Mat readPfm(const std::string& path)
{
	std::ifstream f(path, std::ios::binary);
	if (!f) throw std::runtime_error("cannot open disparity file '" + path + "'");
	std::string magic;
	int w = 0, h = 0;
	double scale = 0;
	f >> magic >> w >> h >> scale;
	if ((magic != "Pf" && magic != "PF") || w <= 0 || h <= 0 || scale == 0 || !f)
		throw std::runtime_error("'" + path + "' is not a PFM file (header: Pf|PF width height scale)");
	f.get();  // the single whitespace after the header
	const int ch = magic == "PF" ? 3 : 1;
	std::vector<float> buf(static_cast<size_t>(w) * h * ch);
	f.read(reinterpret_cast<char*>(buf.data()), static_cast<std::streamsize>(buf.size() * sizeof(float)));
	if (!f) throw std::runtime_error("PFM file '" + path + "' is shorter than its header says (" + std::to_string(w) + "x" + std::to_string(h) + ")");
	const bool swap = scale > 0;  // big endian data on this little-endian machine
	cv::Mat out(h, w, CV_32FC1);
	for (int r = 0; r < h; ++r)
		for (int c = 0; c < w; ++c)
		{
			float v = buf[(static_cast<size_t>(h - 1 - r) * w + c) * ch];
			if (swap)
			{
				uint32_t u;
				std::memcpy(&u, &v, 4);
				u = __builtin_bswap32(u);
				std::memcpy(&v, &u, 4);
			}
			out.at<float>(r, c) = std::isfinite(v) && v >= 0 ? v : kInvalid;
		}
	return out;
}
}  // namespace

namespace
{
/** rig.txt (MiddleburyScene::has_rig): two lines of 5 and 7 numbers; errors name the file. */
void readRig(const std::string& path, MiddleburyScene& s)
{
	std::vector<std::vector<double>> rows;
	std::istringstream is(readTextFile(path));
	for (std::string l; std::getline(is, l);)
	{
		const auto first = l.find_first_not_of(" \t\r");
		if (first == std::string::npos || l[first] == '#') continue;
		std::istringstream ls(l);
		std::vector<double> v;
		for (std::string tok; ls >> tok;)
		{
			char* end = nullptr;
			const double x = std::strtod(tok.c_str(), &end);
			if (end == tok.c_str() || *end != '\0' || !std::isfinite(x)) throw std::runtime_error("'" + path + "': '" + tok + "' is not a number");
			v.push_back(x);
		}
		rows.push_back(v);
	}
	if (rows.size() != 2 || rows[0].size() != 5 || rows[1].size() != 7)
		throw std::runtime_error("'" + path + "' must have two lines: fx fy cx cy baseline_m, then x y z qw qx qy qz");
	if (!(rows[0][0] > 0 && rows[0][1] > 0 && rows[0][4] > 0)) throw std::runtime_error("'" + path + "': fx, fy and baseline_m must be > 0");
	std::copy(rows[0].begin(), rows[0].end(), s.rig_intrinsics);
	std::copy(rows[1].begin(), rows[1].end(), s.rig_pose);
	s.has_rig = true;
}
}  // namespace

MiddleburyScene DisparityEvaluation::loadMiddleburyScene(const std::string& dir, bool with_images)
{
	if (!fs::is_directory(dir)) throw std::runtime_error("Middlebury scene folder '" + dir + "' does not exist");
	MiddleburyScene s;
	s.dir = dir;
	s.name = fs::path(dir).lexically_normal().filename().string();
	if (s.name.empty()) s.name = fs::path(dir).lexically_normal().parent_path().filename().string();
	const std::string info = dir + "/info.txt";
	if (!fs::exists(info)) throw std::runtime_error("'" + info + "' does not exist (expected: scale, then ndisp)");
	std::vector<std::string> lines;
	{
		std::istringstream is(readTextFile(info));
		for (std::string l; std::getline(is, l);)
			if (l.find_first_not_of(" \t\r") != std::string::npos) lines.push_back(l);
	}
	s.scale = infoValue(info, lines, 1, "scale", false);
	s.ndisp = static_cast<int>(infoValue(info, lines, 2, "ndisp", true));
	// 8-bit (Middlebury's own) or 16-bit (lsm-sim's, scale 256) grey; 0 = unknown either way
	const cv::Mat gt_raw = readImage(dir + "/groundtruth.png", cv::IMREAD_ANYDEPTH, "ground truth");
	if (gt_raw.type() != CV_8UC1 && gt_raw.type() != CV_16UC1) throw std::runtime_error("ground truth '" + dir + "/groundtruth.png' is neither 8-bit nor 16-bit grey");
	gt_raw.convertTo(s.gt_px, CV_32F, 1.0 / s.scale);
	s.nonocc = readMask(dir + "/nonocc.png", gt_raw.size());
	s.all = readMask(dir + "/all.png", gt_raw.size());
	s.disc = readMask(dir + "/disc.png", gt_raw.size());
	const std::string rig = dir + "/rig.txt";
	if (fs::exists(rig)) readRig(rig, s);
	if (with_images)
	{
		s.left = readImage(dir + "/imL.png", cv::IMREAD_COLOR, "left image");
		s.right = readImage(dir + "/imR.png", cv::IMREAD_COLOR, "right image");
		if (s.left.size() != gt_raw.size() || s.right.size() != gt_raw.size())
			throw std::runtime_error("images of '" + dir + "': imL.png " + sizeText(s.left) + ", imR.png " + sizeText(s.right) + ", groundtruth.png " + sizeText(gt_raw) +
									 " (all must be equal)");
	}
	return s;
}

std::vector<std::string> DisparityEvaluation::middleburySceneDirs(const std::string& dir)
{
	if (!fs::is_directory(dir)) throw std::runtime_error("Middlebury folder '" + dir + "' does not exist");
	if (fs::exists(fs::path(dir) / "groundtruth.png")) return {dir};
	std::vector<std::string> out;
	for (const auto& e : fs::directory_iterator(dir))
		if (e.is_directory() && fs::exists(e.path() / "groundtruth.png")) out.push_back(e.path().string());
	std::sort(out.begin(), out.end());
	if (out.empty()) throw std::runtime_error("'" + dir + "' is neither a Middlebury scene (groundtruth.png) nor a folder of scenes");
	return out;
}

cv::Mat DisparityEvaluation::readKittiGroundTruth(const std::string& path)
{
	const cv::Mat m = readImage(path, cv::IMREAD_UNCHANGED, "KITTI ground truth");
	if (m.type() != CV_16UC1) throw std::runtime_error("KITTI ground truth '" + path + "' is not a 16-bit single-channel PNG");
	cv::Mat out;
	m.convertTo(out, CV_32F, 1.0 / 256.0);
	return out;
}

cv::Mat DisparityEvaluation::readDisparity(const std::string& path, double png8_scale)
{
	const std::string ext = fs::path(path).extension().string();
	if (!fs::exists(path)) throw std::runtime_error("disparity file '" + path + "' does not exist");
	if (ext == ".pfm") return readPfm(path);
	const cv::Mat m = readImage(path, cv::IMREAD_UNCHANGED | cv::IMREAD_ANYDEPTH, "disparity file");
	if (m.channels() != 1) throw std::runtime_error("disparity file '" + path + "' has " + std::to_string(m.channels()) + " channels (expected 1)");
	cv::Mat out;
	if (m.depth() == CV_32F)  // EXR
	{
		out = m.clone();
		out.forEach<float>([](float& v, const int*) { v = std::isfinite(v) && v >= 0 ? v : kInvalid; });
		return out;
	}
	double scale = 0;
	if (m.depth() == CV_16U) scale = 256.0;
	else if (m.depth() == CV_8U)
	{
		if (!(png8_scale > 0)) throw std::runtime_error("disparity file '" + path + "' is 8-bit: only a Middlebury scene gives its scale");
		scale = png8_scale;
	}
	else throw std::runtime_error("disparity file '" + path + "': unsupported pixel type (expected 16-bit or 8-bit PNG, PFM or EXR)");
	m.convertTo(out, CV_32F, 1.0 / scale);
	out.setTo(kInvalid, m == 0);
	return out;
}

void DisparityEvaluation::writeDisparityPng(const std::string& path, const cv::Mat& d)
{
	if (d.type() != CV_32FC1) throw std::invalid_argument("writeDisparityPng('" + path + "'): disparity must be CV_32FC1");
	cv::Mat out(d.size(), CV_16UC1);
	for (int r = 0; r < d.rows; ++r)
		for (int c = 0; c < d.cols; ++c)
		{
			const float v = d.at<float>(r, c);
			out.at<uint16_t>(r, c) = !(v >= 0) ? 0 : static_cast<uint16_t>(std::clamp<double>(std::lround(v * 256.0), 1, 65535));
		}
	writeImageAtomically(path, out);
}

}  // namespace lsm::eval
