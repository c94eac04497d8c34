#include "lsm/eval/SafetyFigure.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "lsm/core/FileUtils.h"

namespace lsm::eval
{
namespace
{
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kTitleScale = 0.5;
constexpr double kNumberScale = 0.5;
const cv::Scalar kPathBgr(0, 0, 255);
const cv::Scalar kNumberBgr(200, 60, 0);

void requireConsistent(const SafetyMapData& m, const std::string& which)
{
	const size_t n = m.geom.cellCount();
	if (!(m.geom.resolution_m > 0)) throw std::invalid_argument(which + ": resolution must be > 0");
	if (m.labels.size() != n)
		throw std::invalid_argument(which + ": label layer has " + std::to_string(m.labels.size()) + " cells but the grid is " +
									std::to_string(m.geom.width) + "x" + std::to_string(m.geom.height));
	if (!m.slope_deg.empty() && m.slope_deg.size() != n)
		throw std::invalid_argument(which + ": slope layer size does not match the grid");
	if (!m.visible.empty() && m.visible.size() != n)
		throw std::invalid_argument(which + ": visible layer size does not match the grid");
	for (size_t i = 0; i < n; ++i)
		if (m.labels[i] >= kNumLabels)
			throw std::invalid_argument(which + ": cell (" + std::to_string(i % m.geom.width) + "," +
										std::to_string(i / m.geom.width) + ") has label code " + std::to_string(m.labels[i]) +
										", not 0..4");
}

/** The window of ground-truth cells to draw: the whole grid, or the visible box plus margin. */
void chooseWindow(const GridGeometry& g, const std::vector<uint8_t>& visible,
				  const std::vector<std::pair<double, double>>& path, const SafetyFigure::Parameters& p, SafetyFigure::Layout& l)
{
	l.crop_ix = 0;
	l.crop_iy = 0;
	l.cols = g.width;
	l.rows = g.height;
	if (!p.crop_visible) return;
	if (visible.empty()) throw std::runtime_error("cannot crop to the visible cells: the ground truth has no visible layer (visible.png)");
	int x0 = g.width, y0 = g.height, x1 = -1, y1 = -1;
	for (int iy = 0; iy < g.height; ++iy)
		for (int ix = 0; ix < g.width; ++ix)
			if (visible[g.linear(ix, iy)])
			{
				x0 = std::min(x0, ix);
				x1 = std::max(x1, ix);
				y0 = std::min(y0, iy);
				y1 = std::max(y1, iy);
			}
	if (x1 < 0) throw std::runtime_error("cannot crop to the visible cells: the ground truth has no visible cell");
	for (const auto& [x, y] : path)	 // the robot's own track stays in the picture
		if (const auto c = g.cellOf(x, y))
		{
			x0 = std::min(x0, c->ix);
			x1 = std::max(x1, c->ix);
			y0 = std::min(y0, c->iy);
			y1 = std::max(y1, c->iy);
		}
	const int m = static_cast<int>(std::ceil(p.margin_m / g.resolution_m - 1e-9));
	x0 = std::max(0, x0 - m);
	y0 = std::max(0, y0 - m);
	x1 = std::min(g.width - 1, x1 + m);
	y1 = std::min(g.height - 1, y1 + m);
	l.crop_ix = x0;
	l.crop_iy = y0;
	l.cols = x1 - x0 + 1;
	l.rows = y1 - y0 + 1;
}

/** The window of one panel's map as an s-times enlarged BGR image (nearest neighbour). */
cv::Mat mapImage(const SafetyMapData& m, const SafetyFigure::Layout& l)
{
	const int s = l.px_per_cell;
	cv::Mat img(l.rows * s, l.cols * s, CV_8UC3);
	for (int r = 0; r < l.rows; ++r)
	{
		const int iy = l.crop_iy + l.rows - 1 - r;	// north up
		cv::Vec3b* row0 = img.ptr<cv::Vec3b>(r * s);
		for (int c = 0; c < l.cols; ++c)
		{
			const Rgb col = cellDisplayColour(m, m.geom.linear(l.crop_ix + c, iy));
			std::fill(row0 + c * s, row0 + (c + 1) * s, cv::Vec3b(col.b, col.g, col.r));
		}
		for (int k = 1; k < s; ++k) img.row(r * s).copyTo(img.row(r * s + k));
	}
	return img;
}

constexpr int kShift = 4;  //!< sub-pixel bits for cv drawing

/** Pixel (in the map image, 2^kShift fixed point) of a map-frame point. */
cv::Point toPixel(const GridGeometry& g, const SafetyFigure::Layout& l, double x, double y)
{
	const double s = l.px_per_cell;
	const double u = ((x - g.origin_x_m) / g.resolution_m - l.crop_ix) * s;
	const double v = (l.rows - ((y - g.origin_y_m) / g.resolution_m - l.crop_iy)) * s;
	const double k = 1 << kShift;
	const auto fixed = [k](double d) { return static_cast<int>(std::lround(std::clamp(d * k, -1e8, 1e8))); };
	return {fixed(u), fixed(v)};
}

void drawOverlays(cv::Mat roi, const GridGeometry& g, const SafetyFigure::Layout& l,
				  const std::vector<std::pair<double, double>>& path, const std::vector<SafetyFigure::DropOff>& drops)
{
	if (path.size() > 1)
	{
		std::vector<cv::Point> pts;
		pts.reserve(path.size());
		for (const auto& [x, y] : path) pts.push_back(toPixel(g, l, x, y));
		const int thick = std::max(1, l.px_per_cell / 2);
		cv::polylines(roi, pts, false, kPathBgr, thick, cv::LINE_AA, kShift);
	}
	for (const SafetyFigure::DropOff& d : drops)
	{
		if (d.polyline_xy.empty()) continue;
		const auto& [x, y] = d.polyline_xy[d.polyline_xy.size() / 2];
		const cv::Point p = toPixel(g, l, x, y);
		const std::string txt = std::to_string(d.id);
		int base = 0;
		const cv::Size ts = cv::getTextSize(txt, kFont, kNumberScale, 1, &base);
		// Right of and above the lip's middle point, kept inside the panel.
		const int off = std::max(3, l.px_per_cell);
		int tx = (p.x >> kShift) + off, ty = (p.y >> kShift) - off;
		tx = std::clamp(tx, 1, std::max(1, roi.cols - ts.width - 1));
		ty = std::clamp(ty, ts.height + 1, std::max(ts.height + 1, roi.rows - base - 1));
		cv::putText(roi, txt, {tx, ty}, kFont, kNumberScale, cv::Scalar(255, 255, 255), 3, cv::LINE_AA);
		cv::putText(roi, txt, {tx, ty}, kFont, kNumberScale, kNumberBgr, 1, cv::LINE_AA);
	}
}
/** Draws the colour key at (x, top) of `img` (measures only when img is null); returns its width. */
int drawLegend(cv::Mat* img, int x, int top)
{
	struct Key
	{
		cv::Scalar bgr;
		const char* text;
		bool line;
	};
	const auto bgr = [](Label l, float slope_deg) {
		SafetyMapData one;
		one.geom.width = one.geom.height = 1;
		one.labels = {code(l)};
		one.slope_deg = {slope_deg};
		const Rgb c = cellDisplayColour(one, 0);
		return cv::Scalar(c.b, c.g, c.r);
	};
	const auto grey = [&](Label l) { return bgr(l, 0.0f); };
	const std::vector<Key> keys = {{grey(Label::Ground), "ground", false},
								   {bgr(Label::Ground, 15.0f), "ramp (15 deg)", false},
								   {grey(Label::AboveGround), "above ground", false},
								   {grey(Label::BelowGround), "below ground", false},
								   {grey(Label::DropOffEdge), "drop-off edge", false},
								   {grey(Label::Unknown), "unknown", false},
								   {kPathBgr, "robot path", true},
								   {kNumberBgr, "drop-off id (ground truth)", false}};
	const int box = 12, y0 = top + (SafetyFigure::kLegendPx - box) / 2;
	const int x0 = x;
	for (const Key& k : keys)
	{
		int base = 0;
		const cv::Size ts = cv::getTextSize(k.text, kFont, 0.4, 1, &base);
		if (img)
		{
			if (k.line)
				cv::line(*img, {x, y0 + box / 2}, {x + box, y0 + box / 2}, k.bgr, 2);
			else if (k.bgr == kNumberBgr)
				cv::putText(*img, "1", {x + 2, y0 + box}, kFont, kNumberScale, kNumberBgr, 1, cv::LINE_AA);
			else
			{
				cv::rectangle(*img, cv::Rect(x, y0, box, box), k.bgr, cv::FILLED);
				cv::rectangle(*img, cv::Rect(x, y0, box, box), cv::Scalar(128, 128, 128), 1);
			}
			cv::putText(*img, k.text, {x + box + 4, y0 + box - 2}, kFont, 0.4, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
		}
		x += box + 4 + ts.width + 14;
	}
	return x - x0;
}
}  // namespace

void SafetyFigure::Parameters::validate() const
{
	if (px_per_cell != 0 && (px_per_cell < 2 || px_per_cell > 64))
		throw std::invalid_argument("figure parameter px_per_cell = " + std::to_string(px_per_cell) + " must be 0 (auto) or 2..64");
	if (!(margin_m >= 0) || !std::isfinite(margin_m))
		throw std::invalid_argument("figure parameter margin_m = " + std::to_string(margin_m) + " must be >= 0");
}

SafetyFigure::SafetyFigure(SafetyMapData truth, std::string truth_name)
{
	requireConsistent(truth, "ground-truth map");
	geom_ = truth.geom;
	visible_ = truth.visible;
	panels_.push_back({std::move(truth_name), std::move(truth)});
}

void SafetyFigure::addMap(const std::string& name, const SafetyMapData& map)
{
	requireConsistent(map, "map '" + name + "'");
	panels_.push_back({name, resampleOnto(map, geom_)});
}

SafetyMapData SafetyFigure::resampleOnto(const SafetyMapData& map, const GridGeometry& g)
{
	SafetyMapData out;
	out.geom = g;
	out.method = map.method;
	out.frames = map.frames;
	out.labels.assign(g.cellCount(), code(Label::Unknown));
	const bool slope = !map.slope_deg.empty();
	if (slope) out.slope_deg.assign(g.cellCount(), std::numeric_limits<float>::quiet_NaN());
	for (int iy = 0; iy < g.height; ++iy)
		for (int ix = 0; ix < g.width; ++ix)
		{
			const auto c = map.geom.cellOf(g.centreX(ix), g.centreY(iy));
			if (!c) continue;
			const size_t src = map.geom.linear(c->ix, c->iy), dst = g.linear(ix, iy);
			out.labels[dst] = map.labels[src];
			if (slope) out.slope_deg[dst] = map.slope_deg[src];
		}
	return out;
}

cv::Mat SafetyFigure::render(const Parameters& p, Layout* layoutOut) const
{
	p.validate();
	Layout l;
	chooseWindow(geom_, visible_, path_xy_, p, l);
	l.px_per_cell = p.px_per_cell;
	if (l.px_per_cell == 0)
		l.px_per_cell = std::clamp(static_cast<int>(std::ceil(320.0 / std::max(l.cols, l.rows))), 2, 16);
	const int s = l.px_per_cell, mapW = l.cols * s, mapH = l.rows * s;

	std::vector<int> panelW;
	int width = kGapPx;
	for (const Panel& pn : panels_)
	{
		int base = 0;
		const int tw = cv::getTextSize(pn.name, kFont, kTitleScale, 1, &base).width + 4;
		panelW.push_back(std::max(mapW, tw));
		width += panelW.back() + kGapPx;
	}
	const int legendY = 2 * kGapPx + kTitlePx + mapH;
	const int height = legendY + (p.legend ? kLegendPx : 0);
	if (p.legend) width = std::max(width, 2 * kGapPx + drawLegend(nullptr, 0, 0));
	cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
	if (p.legend) drawLegend(&img, kGapPx, legendY);
	int x0 = kGapPx;
	for (size_t k = 0; k < panels_.size(); ++k)
	{
		const cv::Rect rect(x0, kGapPx + kTitlePx, mapW, mapH);
		l.map_rects.push_back(rect);
		cv::putText(img, panels_[k].name, {x0 + 2, kGapPx + kTitlePx - 7}, kFont, kTitleScale, cv::Scalar(0, 0, 0), 1,
					cv::LINE_AA);
		cv::rectangle(img, cv::Rect(rect.x - 1, rect.y - 1, rect.width + 2, rect.height + 2), cv::Scalar(128, 128, 128), 1);
		cv::Mat roi = img(rect);
		mapImage(panels_[k].map, l).copyTo(roi);
		drawOverlays(roi, geom_, l, path_xy_, dropoffs_);
		x0 += panelW[k] + kGapPx;
	}
	if (layoutOut) *layoutOut = l;
	return img;
}

std::vector<SafetyFigure::DropOff> SafetyFigure::readDropOffs(const std::string& path)
{
	std::vector<DropOff> out;
	try
	{
		const auto j = nlohmann::json::parse(readTextFile(path));
		for (const auto& e : j.at("dropoffs"))
		{
			DropOff d;
			d.id = e.at("id").get<int>();
			for (const auto& q : e.at("polyline")) d.polyline_xy.emplace_back(q.at(0).get<double>(), q.at(1).get<double>());
			out.push_back(std::move(d));
		}
	}
	catch (const nlohmann::json::exception& e)
	{
		throw std::runtime_error("drop-off file '" + path + "': " + e.what());
	}
	return out;
}

void SafetyFigure::writePng(const std::string& path, const cv::Mat& img)
{
	std::vector<uchar> bytes;
	if (img.empty() || !cv::imencode(".png", img, bytes, {cv::IMWRITE_PNG_COMPRESSION, 9}))
		throw std::runtime_error("cannot encode the figure for '" + path + "'");
	writeFileAtomically(path, [&](const std::string& tmp) {
		std::ofstream f(tmp, std::ios::binary);
		if (!f) throw std::runtime_error("cannot open '" + path + "' for writing");
		f.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
		if (!f) throw std::runtime_error("cannot write '" + path + "'");
	});
}

}  // namespace lsm::eval
