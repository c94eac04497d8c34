#pragma once
/** @file SafetyFigure.h
 * A figure in the style of the 2008 paper's Fig. 5 (`lsm-eval figure`): the ground-truth safety map
 * beside one or more predicted maps, each resampled onto the ground truth's grid, in the colours of
 * safety_map.png (cellDisplayColour(): Fig. 5 greys, GROUND tinted amber on ramps).
 *
 * Layout (all in pixels, s = px_per_cell, G = kGapPx, T = kTitlePx): panels left to right; panel k
 * starts at x = G + sum over earlier panels of (panel width + G); its title (the panel name) is in the
 * strip y in [G, G + T); its map image is at (x, G + T), (cols * s) x (rows * s) pixels, north up, one
 * s x s block per ground-truth cell of the (optionally cropped) window. A panel is as wide as its map
 * image, or as its title when that is wider. The image is (G + sum(panel width + G)) x (2 G + T +
 * rows * s) pixels on white (plus kLegendPx below for the colour key, which may also widen it); a
 * grey 1-px frame surrounds every map image. Drawn over every map: the robot path in red and each
 * ground-truth drop-off's id in blue next to the middle vertex of its lip polyline.
 *
 * Resampling: every ground-truth cell takes the label (and slope) of the predicted-map cell that
 * contains its centre, UNKNOWN outside the predicted grid (as `lsm-eval cells`, CellEvaluation.h).
 */
#include <opencv2/core.hpp>
#include <string>
#include <utility>
#include <vector>

#include "lsm/core/SafetyMapFiles.h"

namespace lsm::eval
{
class SafetyFigure
{
   public:
	static constexpr int kGapPx = 8;  //!< white space around and between panels
	static constexpr int kTitlePx = 22;	 //!< height of a panel's title strip
	static constexpr int kLegendPx = 20;  //!< height of the colour key strip (Parameters::legend)

	struct Parameters
	{
		int px_per_cell = 0;  //!< pixels per cell side, >= 2; 0 = auto: max(2, ceil(320 / longer window side)), at most 16
		bool crop_visible = false;	//!< crop to the bounding box of the ground truth's visible cells and the path, plus margin_m
		bool legend = false;  //!< add a colour key strip (kLegendPx) below the panels
		double margin_m = 0.5;	//!< margin around the visible box when cropping [m], >= 0
		/** Throws std::invalid_argument naming the field. */
		void validate() const;
	};

	/** One ground-truth drop-off instance (dropoffs.json of lsm-sim). */
	struct DropOff
	{
		int id = 0;
		std::vector<std::pair<double, double>> polyline_xy;	 //!< along the lip, map frame [m]
	};

	/** Where render() put things. */
	struct Layout
	{
		int px_per_cell = 0;
		int crop_ix = 0, crop_iy = 0;  //!< ground-truth cell at the window's south-west corner
		int cols = 0, rows = 0;	 //!< window size in cells
		std::vector<cv::Rect> map_rects;  //!< per panel, the map image in the figure
	};

	/** The ground truth sets the grid; its panel is the first one. Throws std::invalid_argument if
	 * its layers do not match its grid. */
	explicit SafetyFigure(SafetyMapData truth, std::string truth_name = "ground truth");

	/** Adds a panel: `map` resampled onto the ground truth's grid. */
	void addMap(const std::string& name, const SafetyMapData& map);
	/** Robot path, map-frame (x, y) points [m]. */
	void setPath(std::vector<std::pair<double, double>> path_xy) { path_xy_ = std::move(path_xy); }
	void setDropOffs(std::vector<DropOff> d) { dropoffs_ = std::move(d); }
	size_t panelCount() const { return panels_.size(); }

	/** Draws the figure (8-bit BGR). Throws std::invalid_argument on bad parameters, std::runtime_error
	 * when cropping is asked for but the ground truth has no visible layer or no visible cell. */
	cv::Mat render(const Parameters& p, Layout* layout = nullptr) const;

	/** `map` on grid `g`: labels and slope of the cell containing each centre of `g`. */
	static SafetyMapData resampleOnto(const SafetyMapData& map, const GridGeometry& g);
	/** Reads dropoffs.json ({"dropoffs": [{id, polyline: [[x, y], ...], ...}]}); throws naming the file. */
	static std::vector<DropOff> readDropOffs(const std::string& path);
	/** Writes `img` as PNG atomically; throws naming the file. */
	static void writePng(const std::string& path, const cv::Mat& img);

   private:
	struct Panel
	{
		std::string name;
		SafetyMapData map;	//!< on the ground truth's grid
	};
	GridGeometry geom_;
	std::vector<uint8_t> visible_;
	std::vector<Panel> panels_;
	std::vector<std::pair<double, double>> path_xy_;
	std::vector<DropOff> dropoffs_;
};

}  // namespace lsm::eval
