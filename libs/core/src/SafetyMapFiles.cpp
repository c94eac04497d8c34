#include "lsm/core/SafetyMapFiles.h"

#include <cmath>
#include <filesystem>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>

#include "lsm/core/FileUtils.h"
#include "lsm/core/ImageFiles.h"
#include "lsm/core/YamlHelpers.h"

namespace fs = std::filesystem;

namespace lsm
{
Label SafetyMapData::labelAtPoint(double x, double y) const
{
	const auto c = geom.cellOf(x, y);
	return c ? labelAt(c->ix, c->iy) : Label::Unknown;
}

namespace
{
constexpr uint16_t kNoSlope = 65535;
constexpr int kHeightOffset = 32768;

/** Converts a south-first row-major layer into a north-up image. */
template <typename T, typename F>
cv::Mat toImage(const GridGeometry& g, const std::vector<T>& v, int cvType, F&& convert)
{
	cv::Mat img(g.height, g.width, cvType);
	for (int iy = 0; iy < g.height; ++iy)
		for (int ix = 0; ix < g.width; ++ix)
		{
			const T val = v[g.linear(ix, iy)];
			const int r = g.height - 1 - iy;
			if (cvType == CV_8UC1)
				img.at<uint8_t>(r, ix) = static_cast<uint8_t>(convert(val));
			else
				img.at<uint16_t>(r, ix) = static_cast<uint16_t>(convert(val));
		}
	return img;
}

void writePng(const std::string& path, const cv::Mat& img) { writeImageAtomically(path, img, {cv::IMWRITE_PNG_COMPRESSION, 3}); }

cv::Mat readLayer(const std::string& path, int depth, const GridGeometry& g)
{
	cv::Mat img = cv::imread(path, cv::IMREAD_UNCHANGED);
	if (img.empty()) throw std::runtime_error("cannot read image '" + path + "'");
	if (img.channels() != 1 || img.depth() != depth)
		throw std::runtime_error("image '" + path + "' must be single-channel " + (depth == CV_8U ? "8-bit" : "16-bit"));
	if (img.cols != g.width || img.rows != g.height)
		throw std::runtime_error("image '" + path + "' is " + std::to_string(img.cols) + "x" + std::to_string(img.rows) +
								 " but the map is " + std::to_string(g.width) + "x" + std::to_string(g.height));
	return img;
}

std::string yamlText(const SafetyMapData& m)
{
	std::ostringstream s;
	s.precision(9);
	s << "# lsm safety map (format: README, lsm-build Outputs). Cell (0,0) is the lower-left (south-west) cell; images are north up.\n"
	  << "image: labels.png\n"
	  << "resolution: " << m.geom.resolution_m << "\n"
	  << "origin: [" << m.geom.origin_x_m << ", " << m.geom.origin_y_m << ", 0.0]\n"
	  << "width: " << m.geom.width << "\n"
	  << "height: " << m.geom.height << "\n"
	  << "labels:\n";
	for (int c = 0; c < kNumLabels; ++c) s << "  " << c << ": " << labelName(static_cast<Label>(c)) << "\n";
	s << "method: " << m.method << "\n"
	  << "frames: " << m.frames << "\n";
	if (!m.slope_deg.empty()) s << "slope_image: slope_deg.png  # 16-bit, 0.01 deg, 65535 = no data\n";
	if (!m.height_m.empty()) s << "height_image: height_cm.png  # 16-bit, height_cm + 32768, 0 = no data\n";
	if (!m.visible.empty()) s << "visible_image: visible.png  # 255 = seen by a camera\n";
	if (!m.first_frame.empty()) s << "first_visible_frame_image: first_visible_frame.png  # 16-bit, frame + 1, 0 = never\n";
	return s.str();
}
}  // namespace

void writeSafetyMap(const std::string& dir, const SafetyMapData& m)
{
	const auto& g = m.geom;
	if (m.labels.size() != g.cellCount()) throw std::runtime_error("writeSafetyMap: label layer size does not match the grid");
	ensureWritableDirectory(dir);
	const fs::path d(dir);
	writePng((d / "labels.png").string(), toImage(g, m.labels, CV_8UC1, [](uint8_t v) { return v; }));
	if (!m.slope_deg.empty())
		writePng((d / "slope_deg.png").string(), toImage(g, m.slope_deg, CV_16UC1, [](float v) {
					 return std::isfinite(v) ? std::min<int>(65534, static_cast<int>(std::lround(std::abs(v) * 100))) : kNoSlope;
				 }));
	if (!m.height_m.empty())
		writePng((d / "height_cm.png").string(), toImage(g, m.height_m, CV_16UC1, [](float v) {
					 if (!std::isfinite(v)) return 0;
					 return std::clamp<int>(static_cast<int>(std::lround(v * 100)) + kHeightOffset, 1, 65535);
				 }));
	if (!m.visible.empty())
		writePng((d / "visible.png").string(), toImage(g, m.visible, CV_8UC1, [](uint8_t v) { return v ? 255 : 0; }));
	if (!m.first_frame.empty())
		writePng((d / "first_visible_frame.png").string(), toImage(g, m.first_frame, CV_16UC1, [](int32_t v) {
					 return v < 0 ? 0 : std::min<int>(65535, v + 1);
				 }));
	writeTextFileAtomically((d / "safety_map.yaml").string(), yamlText(m));
}

SafetyMapData readSafetyMap(const std::string& dir)
{
	const fs::path d(dir);
	const std::string yamlPath = (d / "safety_map.yaml").string();
	if (!fs::exists(yamlPath)) throw std::runtime_error("map folder '" + dir + "' has no safety_map.yaml");
	const YamlNode y = YamlNode::loadFile(yamlPath);
	SafetyMapData m;
	m.geom.resolution_m = y.getDouble("resolution");
	if (!(m.geom.resolution_m > 0)) y.fail("resolution", "must be > 0");
	const auto origin = y.getVector("origin", 3);
	if (std::abs(origin[2]) > 1e-9) y.fail("origin", "a rotated map (yaw != 0) is not supported");
	m.geom.origin_x_m = origin[0];
	m.geom.origin_y_m = origin[1];
	m.method = y.getString("method", "unknown");
	m.frames = y.getInt("frames", 0);
	const std::string labelsPath = (d / y.getString("image")).string();
	cv::Mat img = cv::imread(labelsPath, cv::IMREAD_UNCHANGED);
	if (img.empty()) throw std::runtime_error("cannot read label image '" + labelsPath + "'");
	if (img.channels() != 1 || img.depth() != CV_8U)
		throw std::runtime_error("label image '" + labelsPath + "' must be 8-bit single-channel");
	m.geom.width = img.cols;
	m.geom.height = img.rows;
	const auto& g = m.geom;
	m.labels.resize(g.cellCount());
	for (int iy = 0; iy < g.height; ++iy)
		for (int ix = 0; ix < g.width; ++ix)
		{
			const int v = img.at<uint8_t>(g.height - 1 - iy, ix);
			if (v >= kNumLabels)
				throw std::runtime_error("label image '" + labelsPath + "': pixel (" + std::to_string(ix) + "," +
										 std::to_string(g.height - 1 - iy) + ") = " + std::to_string(v) + " is not a label code 0..4");
			m.labels[g.linear(ix, iy)] = static_cast<uint8_t>(v);
		}
	auto forEach = [&](const cv::Mat& im, auto&& fn) {
		for (int iy = 0; iy < g.height; ++iy)
			for (int ix = 0; ix < g.width; ++ix) fn(g.linear(ix, iy), im, g.height - 1 - iy, ix);
	};
	if (y.has("slope_image"))
	{
		const cv::Mat im = readLayer((d / y.getString("slope_image")).string(), CV_16U, g);
		m.slope_deg.resize(g.cellCount());
		forEach(im, [&](size_t i, const cv::Mat& a, int r, int c) {
			const uint16_t v = a.at<uint16_t>(r, c);
			m.slope_deg[i] = v == kNoSlope ? std::numeric_limits<float>::quiet_NaN() : v * 0.01f;
		});
	}
	if (y.has("height_image"))
	{
		const cv::Mat im = readLayer((d / y.getString("height_image")).string(), CV_16U, g);
		m.height_m.resize(g.cellCount());
		forEach(im, [&](size_t i, const cv::Mat& a, int r, int c) {
			const uint16_t v = a.at<uint16_t>(r, c);
			m.height_m[i] = v == 0 ? std::numeric_limits<float>::quiet_NaN() : (static_cast<int>(v) - kHeightOffset) * 0.01f;
		});
	}
	if (y.has("visible_image"))
	{
		const cv::Mat im = readLayer((d / y.getString("visible_image")).string(), CV_8U, g);
		m.visible.resize(g.cellCount());
		forEach(im, [&](size_t i, const cv::Mat& a, int r, int c) { m.visible[i] = a.at<uint8_t>(r, c) ? 1 : 0; });
	}
	if (y.has("first_visible_frame_image"))
	{
		const cv::Mat im = readLayer((d / y.getString("first_visible_frame_image")).string(), CV_16U, g);
		m.first_frame.resize(g.cellCount());
		forEach(im, [&](size_t i, const cv::Mat& a, int r, int c) { m.first_frame[i] = static_cast<int32_t>(a.at<uint16_t>(r, c)) - 1; });
	}
	return m;
}

Rgb cellDisplayColour(const SafetyMapData& m, size_t i)
{
	const Label l = static_cast<Label>(m.labels[i]);
	Rgb c = labelColour(l);
	if (l == Label::Ground && !m.slope_deg.empty() && std::isfinite(m.slope_deg[i]) && m.slope_deg[i] >= 3.0f)
	{
		// Ramps: tint towards amber, stronger with slope (full at 15 deg).
		const float t = std::min(1.0f, m.slope_deg[i] / 15.0f);
		c = {255, static_cast<uint8_t>(255 - 70 * t), static_cast<uint8_t>(255 - 200 * t)};
	}
	return c;
}

void writeSafetyMapPng(const std::string& path, const SafetyMapData& m, const std::vector<std::pair<double, double>>& path_xy)
{
	const auto& g = m.geom;
	cv::Mat img(g.height, g.width, CV_8UC3);
	for (int iy = 0; iy < g.height; ++iy)
		for (int ix = 0; ix < g.width; ++ix)
		{
			const Rgb c = cellDisplayColour(m, g.linear(ix, iy));
			img.at<cv::Vec3b>(g.height - 1 - iy, ix) = cv::Vec3b(c.b, c.g, c.r);
		}
	std::vector<cv::Point> pts;
	for (const auto& [x, y] : path_xy)
		pts.emplace_back(static_cast<int>(std::floor((x - g.origin_x_m) / g.resolution_m)),
						 g.height - 1 - static_cast<int>(std::floor((y - g.origin_y_m) / g.resolution_m)));
	if (pts.size() > 1) cv::polylines(img, pts, false, cv::Scalar(0, 0, 255), 1, cv::LINE_8);
	writePng(path, img);
}
}  // namespace lsm
