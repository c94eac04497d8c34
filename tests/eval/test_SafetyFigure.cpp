// SafetyFigure (`lsm-eval figure`): layout, colours at known cells, resampling, cropping, overlays, bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "EvalTestMaps.h"
#include "lsm/core/FileUtils.h"
#include "lsm/eval/EvalApp.h"
#include "lsm/eval/SafetyFigure.h"

namespace lsm::eval
{
namespace
{
using test::handPrediction;
using test::handTruth;
using test::makeMap;

constexpr int G = SafetyFigure::kGapPx;
constexpr int T = SafetyFigure::kTitlePx;

/** Fig. 5 grey of a label code, written out by hand (BGR equal channels). */
int greyOf(char codeDigit)
{
	switch (codeDigit)
	{
		case '0': return 200;
		case '1': return 255;
		case '2': return 0;
		case '3': return 70;
		case '4': return 135;
	}
	ADD_FAILURE() << "bad digit " << codeDigit;
	return -1;
}

/** BGR at the centre of cell (c, r) of the window (r = 0 the northern row) in map rect `rect`. */
cv::Vec3b cellPixel(const cv::Mat& img, const cv::Rect& rect, int s, int c, int r)
{
	return img.at<cv::Vec3b>(rect.y + r * s + s / 2, rect.x + c * s + s / 2);
}

/** Checks every cell of a window against rows of digits written north up. */
void expectGreys(const cv::Mat& img, const cv::Rect& rect, int s, const std::vector<std::string>& rowsNorthUp)
{
	for (size_t r = 0; r < rowsNorthUp.size(); ++r)
		for (size_t c = 0; c < rowsNorthUp[r].size(); ++c)
		{
			const int g = greyOf(rowsNorthUp[r][c]);
			EXPECT_EQ(cellPixel(img, rect, s, static_cast<int>(c), static_cast<int>(r)), cv::Vec3b(g, g, g))
				<< "cell column " << c << ", row " << r << " from the north";
		}
}

SafetyFigure::Parameters scaled(int s)
{
	SafetyFigure::Parameters p;
	p.px_per_cell = s;
	return p;
}
}  // namespace

TEST(SafetyFigure, TwoPanelsOnTheSameGridLayoutAndColours)
{
	SafetyFigure fig(handTruth(), "gt");
	fig.addMap("cs", handPrediction());
	ASSERT_EQ(fig.panelCount(), 2u);
	SafetyFigure::Layout l;
	const cv::Mat img = fig.render(scaled(20), &l);
	// Map images 80x80; short titles, so panels are as wide as the maps.
	ASSERT_EQ(img.type(), CV_8UC3);
	EXPECT_EQ(img.cols, G + 2 * (80 + G));
	EXPECT_EQ(img.rows, 2 * G + T + 80);
	ASSERT_EQ(l.map_rects.size(), 2u);
	EXPECT_EQ(l.map_rects[0], cv::Rect(G, G + T, 80, 80));
	EXPECT_EQ(l.map_rects[1], cv::Rect(G + 80 + G, G + T, 80, 80));
	EXPECT_EQ(l.cols, 4);
	EXPECT_EQ(l.rows, 4);
	expectGreys(img, l.map_rects[0], 20, {"2211", "3411", "1110", "1100"});
	expectGreys(img, l.map_rects[1], 20, {"2112", "0410", "1131", "4021"});
	// Whole blocks: the corner pixels of cell (0,0) from the north are that cell's colour too.
	EXPECT_EQ(img.at<cv::Vec3b>(G + T, G), cv::Vec3b(0, 0, 0));
	EXPECT_EQ(img.at<cv::Vec3b>(G + T + 19, G + 19), cv::Vec3b(0, 0, 0));
	// Grey frame just outside the map, white gap between the panels, dark title text in each strip.
	EXPECT_EQ(img.at<cv::Vec3b>(G + T + 40, G - 1), cv::Vec3b(128, 128, 128));
	EXPECT_EQ(img.at<cv::Vec3b>(G + T + 40, G + 80 + G / 2), cv::Vec3b(255, 255, 255));
	for (const cv::Rect& rect : l.map_rects)
	{
		int dark = 0;
		for (int y = G; y < G + T; ++y)
			for (int x = rect.x; x < rect.x + rect.width; ++x) dark += img.at<cv::Vec3b>(y, x)[0] < 100 ? 1 : 0;
		EXPECT_GT(dark, 5) << "title strip of the panel at x = " << rect.x;
	}
}

TEST(SafetyFigure, LongTitleWidensItsPanel)
{
	SafetyFigure fig(handTruth(), "a rather long ground-truth title");
	SafetyFigure::Layout l;
	const cv::Mat img = fig.render(scaled(2), &l);
	EXPECT_EQ(l.map_rects[0].width, 8);
	EXPECT_GT(img.cols, G + 8 + G + 100);
}

TEST(SafetyFigure, ResamplesACoarserShiftedMapOntoTheTruthGrid)
{
	// 2x2 cells of 0.10 m from (1.05, 2.00): GT column 0 (centre x 1.025) is outside; columns 1, 2
	// (centres 1.075, 1.125) take map column 0, column 3 (1.175) map column 1; GT rows 0-1 take the
	// southern map row, rows 2-3 the northern one.
	const SafetyMapData coarse = makeMap({"23", "41"}, 0.10, 1.05, 2.0);
	const SafetyMapData r = SafetyFigure::resampleOnto(coarse, handTruth().geom);
	const std::vector<std::string> expect = {"0223", "0223", "0441", "0441"};
	for (int iy = 0; iy < 4; ++iy)
		for (int ix = 0; ix < 4; ++ix)
			EXPECT_EQ(r.labels[r.geom.linear(ix, iy)], expect[3 - iy][ix] - '0') << "cell " << ix << "," << iy;
	SafetyFigure fig(handTruth(), "gt");
	fig.addMap("coarse", coarse);
	SafetyFigure::Layout l;
	const cv::Mat img = fig.render(scaled(10), &l);
	expectGreys(img, l.map_rects[1], 10, expect);
}

TEST(SafetyFigure, RampTintFromTheMapsSlopeLayer)
{
	SafetyMapData m = makeMap({"11", "11"}, 0.05, 0.0, 0.0);
	m.slope_deg = {0.0f, 15.0f, 9.0f, std::nanf("")};  // (0,0), (1,0), (0,1), (1,1)
	SafetyMapData gt = makeMap({"11", "11"}, 0.05, 0.0, 0.0);
	SafetyFigure fig(gt, "gt");
	fig.addMap("m", m);
	SafetyFigure::Layout l;
	const cv::Mat img = fig.render(scaled(4), &l);
	const cv::Rect& r = l.map_rects[1];
	EXPECT_EQ(cellPixel(img, r, 4, 0, 1), cv::Vec3b(255, 255, 255));  // flat
	// 15 deg: full amber, RGB (255, 255 - 70, 255 - 200) -> BGR (55, 185, 255).
	EXPECT_EQ(cellPixel(img, r, 4, 1, 1), cv::Vec3b(55, 185, 255));
	// 9 deg: t = 0.6 -> RGB (255, 213, 135).
	EXPECT_EQ(cellPixel(img, r, 4, 0, 0), cv::Vec3b(135, 213, 255));
	EXPECT_EQ(cellPixel(img, r, 4, 1, 0), cv::Vec3b(255, 255, 255));  // no data
}

TEST(SafetyFigure, CropsToTheVisibleBoxPlusMargin)
{
	// 6x6 truth, visible cells ix 2..3, iy 2..3; margin 1 cell -> window ix 1..4, iy 1..4.
	SafetyMapData gt = makeMap({"000000", "012340", "023410", "034120", "041230", "000000"}, 0.05, 0.0, 0.0);
	test::setVisible(gt, {"000000", "000000", "001100", "001100", "000000", "000000"});
	SafetyFigure fig(gt, "gt");
	SafetyFigure::Parameters p = scaled(10);
	p.crop_visible = true;
	p.margin_m = 0.05;
	SafetyFigure::Layout l;
	cv::Mat img = fig.render(p, &l);
	EXPECT_EQ(l.crop_ix, 1);
	EXPECT_EQ(l.crop_iy, 1);
	EXPECT_EQ(l.cols, 4);
	EXPECT_EQ(l.rows, 4);
	EXPECT_EQ(l.map_rects[0].size(), cv::Size(40, 40));
	EXPECT_EQ(img.rows, 2 * G + T + 40);
	expectGreys(img, l.map_rects[0], 10, {"1234", "2341", "3412", "4123"});
	p.margin_m = 0;
	img = fig.render(p, &l);
	EXPECT_EQ(l.crop_ix, 2);
	EXPECT_EQ(l.crop_iy, 2);
	expectGreys(img, l.map_rects[0], 10, {"34", "41"});
	p.margin_m = 10;  // clamped to the grid
	fig.render(p, &l);
	EXPECT_EQ(l.cols, 6);
	EXPECT_EQ(l.rows, 6);
	// The path stays in the window: a pose in cell (0, 5) and one outside the grid (ignored).
	fig.setPath({{0.025, 0.275}, {-1.0, -1.0}});
	p.margin_m = 0.05;
	img = fig.render(p, &l);
	EXPECT_EQ(l.crop_ix, 0);
	EXPECT_EQ(l.crop_iy, 1);
	EXPECT_EQ(l.cols, 5);
	EXPECT_EQ(l.rows, 5);
	// No visible layer / no visible cell.
	SafetyFigure noLayer(makeMap({"11", "11"}), "gt");
	EXPECT_THROW(noLayer.render(p), std::runtime_error);
	SafetyMapData blind = makeMap({"11", "11"});
	test::setVisible(blind, {"00", "00"});
	EXPECT_THROW(SafetyFigure(blind).render(p), std::runtime_error);
}

TEST(SafetyFigure, LegendStripBelowThePanels)
{
	SafetyFigure fig(handTruth(), "gt");
	SafetyFigure::Parameters p = scaled(20);
	p.legend = true;
	const cv::Mat img = fig.render(p);
	const int legendY = 2 * G + T + 80;
	EXPECT_EQ(img.rows, legendY + SafetyFigure::kLegendPx);
	EXPECT_GT(img.cols, 400);  // the key is wider than the one 80-px panel
	// First swatch (GROUND): grey frame, white inside, 12 px, vertically centred.
	EXPECT_EQ(img.at<cv::Vec3b>(legendY + 4, G), cv::Vec3b(128, 128, 128));
	EXPECT_EQ(img.at<cv::Vec3b>(legendY + 10, G + 6), cv::Vec3b(255, 255, 255));
}

TEST(SafetyFigure, AutoScale)
{
	SafetyFigure::Layout l;
	SafetyFigure(handTruth()).render({}, &l);
	EXPECT_EQ(l.px_per_cell, 16);  // ceil(320 / 4) = 80, at most 16
	SafetyFigure(makeMap({std::string(30, '1')})).render({}, &l);
	EXPECT_EQ(l.px_per_cell, 11);  // ceil(320 / 30)
	SafetyFigure(makeMap({std::string(380, '1')})).render({}, &l);
	EXPECT_EQ(l.px_per_cell, 2);  // at least 2
}

TEST(SafetyFigure, PathAndDropOffNumbersInEveryPanel)
{
	const SafetyMapData gt = makeMap({"1111", "1111", "1111", "1111"}, 0.05, 1.0, 2.0);
	SafetyFigure fig(gt, "gt");
	fig.addMap("same", gt);
	// Along the centre line of row iy = 1 (y = 2.075) from the centre of column 0 to that of column 3.
	fig.setPath({{1.025, 2.075}, {1.175, 2.075}});
	// Drop-off 7 along column 2's centre line; its middle point is cell (2, 2)'s centre.
	fig.setDropOffs({{7, {{1.125, 2.025}, {1.125, 2.125}, {1.125, 2.175}}}});
	SafetyFigure::Layout l;
	const cv::Mat img = fig.render(scaled(20), &l);
	for (const cv::Rect& r : l.map_rects)
	{
		// Row iy = 1 is the third from the north; the path is 10 px thick, red (BGR 0, 0, 255).
		for (int c = 1; c <= 2; ++c)
		{
			const cv::Vec3b v = cellPixel(img, r, 20, c, 2);
			EXPECT_LT(v[0], 40);
			EXPECT_LT(v[1], 40);
			EXPECT_GT(v[2], 215);
		}
		EXPECT_EQ(cellPixel(img, r, 20, 0, 3), cv::Vec3b(255, 255, 255));	 // south row, off the path
		// The id is drawn in blue up and right of (2, 2)'s centre: pixel (r.x + 50, r.y + 30).
		int blue = 0;
		for (int y = r.y; y < r.y + 30; ++y)
			for (int x = r.x + 50; x < r.x + r.width; ++x)
			{
				const cv::Vec3b v = img.at<cv::Vec3b>(y, x);
				blue += v[0] > 150 && v[2] < 100 ? 1 : 0;
			}
		EXPECT_GT(blue, 5) << "panel at x = " << r.x;
		// Nothing blue in the south-west quarter.
		int stray = 0;
		for (int y = r.y + 60; y < r.y + 80; ++y)
			for (int x = r.x; x < r.x + 40; ++x)
			{
				const cv::Vec3b v = img.at<cv::Vec3b>(y, x);
				stray += v[0] > 150 && v[2] < 100 ? 1 : 0;
			}
		EXPECT_EQ(stray, 0);
	}
}

TEST(SafetyFigure, BadInputs)
{
	SafetyMapData bad = makeMap({"11", "11"});
	bad.labels[3] = 7;
	EXPECT_THROW(SafetyFigure{bad}, std::invalid_argument);
	SafetyFigure fig(makeMap({"11", "11"}));
	try
	{
		fig.addMap("cs", bad);
		FAIL() << "expected an exception";
	}
	catch (const std::invalid_argument& e)
	{
		EXPECT_NE(std::string(e.what()).find("map 'cs'"), std::string::npos) << e.what();
	}
	SafetyMapData shortLayer = makeMap({"11", "11"});
	shortLayer.labels.pop_back();
	EXPECT_THROW(fig.addMap("x", shortLayer), std::invalid_argument);
	SafetyMapData badSlope = makeMap({"11", "11"});
	badSlope.slope_deg = {1.0f};
	EXPECT_THROW(fig.addMap("x", badSlope), std::invalid_argument);
	EXPECT_THROW(fig.render(scaled(1)), std::invalid_argument);
	SafetyFigure::Parameters p;
	p.margin_m = -1;
	EXPECT_THROW(fig.render(p), std::invalid_argument);
}

class SafetyFigureFiles : public test::TempDirTest
{
   protected:
	struct RunResult
	{
		int exit_code = -1;
		std::string output;
	};
	RunResult runBinary(const std::string& args) const
	{
		const std::string log = path("lsm-eval.log");
		const std::string cmd = std::string("'") + LSM_EVAL_BIN + "' " + args + " > '" + log + "' 2>&1";
		const int status = std::system(cmd.c_str());
		RunResult r;
		r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
		r.output = readTextFile(log);
		return r;
	}
	void writeScene()
	{
		writeSafetyMap(path("gt"), handTruth());
		writeSafetyMap(path("cs"), handPrediction());
		writeSafetyMap(path("coarse"), makeMap({"23", "41"}, 0.10, 1.05, 2.0));
		writeText("gt/trajectory.tum", "# t x y z qx qy qz qw\n0 1.025 2.075 0 0 0 0 1\n1 1.175 2.075 0 0 0 0 1\n");
		writeText("gt/dropoffs.json", R"({"dropoffs": [{"id": 1, "height_m": 0.2, "length_m": 0.1, "cells": 2,
			"polyline": [[1.075, 2.025], [1.075, 2.025]]}]})");
	}
};

TEST_F(SafetyFigureFiles, DropOffFileErrorsNameTheFile)
{
	const std::string f = writeText("d.json", R"({"dropoffs": [{"polyline": []}]})");
	try
	{
		SafetyFigure::readDropOffs(f);
		FAIL() << "expected an exception";
	}
	catch (const std::runtime_error& e)
	{
		EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what();
	}
	EXPECT_THROW(SafetyFigure::readDropOffs(path("missing.json")), std::runtime_error);
	const auto d = SafetyFigure::readDropOffs(writeText("ok.json", R"({"dropoffs": [{"id": 3, "polyline": [[1, 2], [3, 4]]}]})"));
	ASSERT_EQ(d.size(), 1u);
	EXPECT_EQ(d[0].id, 3);
	ASSERT_EQ(d[0].polyline_xy.size(), 2u);
	EXPECT_DOUBLE_EQ(d[0].polyline_xy[1].first, 3.0);
	EXPECT_DOUBLE_EQ(d[0].polyline_xy[1].second, 4.0);
}

TEST_F(SafetyFigureFiles, BinaryWritesThreePanels)
{
	writeScene();
	const RunResult r = runBinary("figure --gt " + path("gt") + " --map " + path("cs") + " --map " + path("coarse") +
								  " --name CS --name COARSE --px-per-cell 40 --out " + path("out/fig.png"));
	ASSERT_EQ(r.exit_code, 0) << r.output;
	EXPECT_NE(r.output.find("3 panels"), std::string::npos) << r.output;
	EXPECT_NE(r.output.find("path 2 poses, 1 drop-off(s)"), std::string::npos) << r.output;
	const cv::Mat img = cv::imread(path("out/fig.png"), cv::IMREAD_COLOR);
	ASSERT_FALSE(img.empty());
	// Three 160-px panels (wider than every title).
	EXPECT_EQ(img.cols, G + 3 * (160 + G));
	EXPECT_EQ(img.rows, 2 * G + T + 160);
	const cv::Rect cs(G + 160 + G, G + T, 160, 160), coarse(G + 2 * (160 + G), G + T, 160, 160);
	// Cells off the path (north rows) and away from the id: the hand colours.
	for (int c = 0; c < 4; ++c)
	{
		EXPECT_EQ(cellPixel(img, cs, 40, c, 0), cv::Vec3b::all(greyOf("2112"[c]))) << c;
		EXPECT_EQ(cellPixel(img, coarse, 40, c, 0), cv::Vec3b::all(greyOf("0223"[c]))) << c;
	}
	// Only the figure in out/ (the temporary file was renamed).
	size_t n = 0;
	for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(path("out"))) ++n;
	EXPECT_EQ(n, 1u);
	// Default names and --crop-visible (handTruth is visible everywhere but (0,0), (3,0); margin 0
	// keeps the whole 4x4 grid) at auto scale.
	const RunResult r2 =
		runBinary("figure --gt " + path("gt") + " --map " + path("cs") + " --crop-visible --margin 0 --out " + path("f2.png"));
	ASSERT_EQ(r2.exit_code, 0) << r2.output;
	EXPECT_NE(r2.output.find("4x4 cells from (0, 0) at 16 px per cell"), std::string::npos) << r2.output;
}

TEST_F(SafetyFigureFiles, BinaryBadInputsNameTheProblem)
{
	writeScene();
	// In process (EvalApp, as lsm-eval's main runs it): the error message must name the problem.
	const auto expectFailure = [&](const std::string& args, const std::string& needle) {
		std::vector<std::string> words{"lsm-eval", "figure"};
		std::istringstream in(args);
		for (std::string w; in >> w;) words.push_back(w);
		std::vector<const char*> argv;
		for (const std::string& w : words) argv.push_back(w.c_str());
		std::ostringstream out;
		EvalApp app(out);
		try
		{
			if (app.initialize(static_cast<int>(argv.size()), argv.data())) app.run();
			ADD_FAILURE() << "expected an exception for: " << args;
		}
		catch (const std::exception& e)
		{
			EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << args << "\n" << e.what();
		}
	};
	const std::string ok = " --map " + path("cs") + " --out " + path("f.png");
	expectFailure("--gt " + path("nope") + ok, path("nope"));
	expectFailure("--gt " + path("gt") + " --map " + path("nomap") + " --out " + path("f.png"), path("nomap"));
	expectFailure("--gt " + path("gt") + " --map " + path("cs") + " --out " + path("f.jpg"), "must end in .png");
	expectFailure("--gt " + path("gt") + ok + " --name A --name B", "--name");
	expectFailure("--gt " + path("gt") + ok + " --px-per-cell 1", "px_per_cell");
	// --crop-visible on a map folder without visible.png.
	expectFailure("--gt " + path("cs") + ok + " --crop-visible", "visible");
	writeText("gt/dropoffs.json", "{not json");
	expectFailure("--gt " + path("gt") + ok, path("gt/dropoffs.json"));
	writeText("gt/trajectory.tum", "0 1 2\n");
	expectFailure("--gt " + path("gt") + ok, path("gt/trajectory.tum"));
	EXPECT_FALSE(std::filesystem::exists(path("f.png")));
}

}  // namespace lsm::eval
