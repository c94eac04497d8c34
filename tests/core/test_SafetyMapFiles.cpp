// writeSafetyMap / readSafetyMap: every layer round trips (including no-data), the documented
// pixel encodings hold, and bad folders or pixels give errors naming the file.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <opencv2/imgcodecs.hpp>

#include "TempDirTest.h"
#include "lsm/core/SafetyMapFiles.h"

namespace lsm
{
namespace
{
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

/** A 4 x 3 map (origin (1.5, -2.25), 0.25 m cells) with every layer and every label code. */
SafetyMapData handMap()
{
	SafetyMapData m;
	m.geom.width = 4;
	m.geom.height = 3;
	m.geom.resolution_m = 0.25;
	m.geom.origin_x_m = 1.5;
	m.geom.origin_y_m = -2.25;
	m.labels = {0, 1, 2, 3, 4, 1, 1, 2, 3, 4, 0, 1};
	m.slope_deg = {0.0f, 8.25f, kNaN, 45.5f, 12.0f, kNaN, 0.01f, 3.33f, 89.99f, 1.0f, kNaN, 0.5f};
	m.height_m = {0.0f, -0.35f, 0.42f, kNaN, 1.27f, -2.5f, kNaN, 0.01f, 3.0f, -0.01f, 0.74f, kNaN};
	m.visible = {1, 0, 1, 1, 0, 0, 1, 1, 1, 0, 1, 1};
	m.first_frame = {0, -1, 7, 123, -1, -1, 1, 2, 65000, -1, 5, 0};
	m.method = "ground_truth";
	m.frames = 124;
	return m;
}

void expectSameOrBothNaN(const std::vector<float>& a, const std::vector<float>& b, float tol, const char* layer)
{
	ASSERT_EQ(a.size(), b.size()) << layer;
	for (size_t i = 0; i < a.size(); ++i)
	{
		if (std::isnan(b[i]))
			EXPECT_TRUE(std::isnan(a[i])) << layer << " cell " << i << " should be no-data, is " << a[i];
		else
			EXPECT_NEAR(a[i], b[i], tol) << layer << " cell " << i;
	}
}
}  // namespace

class SafetyMapFiles : public test::TempDirTest
{
};

TEST_F(SafetyMapFiles, EveryLayerRoundTrips)
{
	const SafetyMapData m = handMap();
	writeSafetyMap(path("map"), m);
	const SafetyMapData r = readSafetyMap(path("map"));
	EXPECT_EQ(r.geom.width, 4);
	EXPECT_EQ(r.geom.height, 3);
	EXPECT_DOUBLE_EQ(r.geom.resolution_m, 0.25);
	EXPECT_DOUBLE_EQ(r.geom.origin_x_m, 1.5);
	EXPECT_DOUBLE_EQ(r.geom.origin_y_m, -2.25);
	EXPECT_EQ(r.labels, m.labels);
	// slope in 0.01 deg, height in cm: half a unit of quantization.
	expectSameOrBothNaN(r.slope_deg, m.slope_deg, 0.005f + 1e-5f, "slope");
	expectSameOrBothNaN(r.height_m, m.height_m, 0.005f + 1e-5f, "height");
	EXPECT_EQ(r.visible, m.visible);
	EXPECT_EQ(r.first_frame, m.first_frame);
	EXPECT_EQ(r.method, "ground_truth");
	EXPECT_EQ(r.frames, 124);
	// labelAtPoint through the read geometry: (1.5 + 2.6*0.25, -2.25 + 1.5*0.25) is cell (2, 1)
	// = index 6 (GROUND), (1.5 + 1.5*0.25, -2.25 + 2.5*0.25) is cell (1, 2) = index 9 (DROP_OFF_EDGE),
	// (1.5 + 3.5*0.25, -2.25 + 1.5*0.25) is cell (3, 1) = index 7 (ABOVE_GROUND).
	EXPECT_EQ(r.labelAtPoint(1.5 + 2.6 * 0.25, -2.25 + 1.5 * 0.25), Label::Ground);
	EXPECT_EQ(r.labelAtPoint(1.5 + 3.5 * 0.25, -2.25 + 1.5 * 0.25), Label::AboveGround);
	EXPECT_EQ(r.labelAtPoint(1.5 + 1.5 * 0.25, -2.25 + 2.5 * 0.25), Label::DropOffEdge);
	EXPECT_EQ(r.labelAtPoint(0.0, 0.0), Label::Unknown);
}

TEST_F(SafetyMapFiles, PixelEncodingsAreTheDocumentedOnes)
{
	const SafetyMapData m = handMap();
	writeSafetyMap(path("map"), m);
	// North up: image row 0 is iy = 2 (the last row of the vector), row 2 is iy = 0.
	const cv::Mat labels = cv::imread(path("map/labels.png"), cv::IMREAD_UNCHANGED);
	ASSERT_EQ(labels.type(), CV_8UC1);
	ASSERT_EQ(labels.rows, 3);
	ASSERT_EQ(labels.cols, 4);
	EXPECT_EQ(labels.at<uint8_t>(0, 0), 3);	 // (0, 2) = cell 8
	EXPECT_EQ(labels.at<uint8_t>(2, 1), 1);	 // (1, 0) = cell 1
	EXPECT_EQ(labels.at<uint8_t>(1, 3), 2);	 // (3, 1) = cell 7
	const cv::Mat slope = cv::imread(path("map/slope_deg.png"), cv::IMREAD_UNCHANGED);
	ASSERT_EQ(slope.type(), CV_16UC1);
	EXPECT_EQ(slope.at<uint16_t>(2, 1), 825);	// 8.25 deg
	EXPECT_EQ(slope.at<uint16_t>(2, 2), 65535);	 // no data
	const cv::Mat height = cv::imread(path("map/height_cm.png"), cv::IMREAD_UNCHANGED);
	ASSERT_EQ(height.type(), CV_16UC1);
	EXPECT_EQ(height.at<uint16_t>(2, 1), 32768 - 35);  // -0.35 m
	EXPECT_EQ(height.at<uint16_t>(2, 3), 0);  // no data
	const cv::Mat vis = cv::imread(path("map/visible.png"), cv::IMREAD_UNCHANGED);
	EXPECT_EQ(vis.at<uint8_t>(2, 0), 255);
	EXPECT_EQ(vis.at<uint8_t>(2, 1), 0);
	const cv::Mat first = cv::imread(path("map/first_visible_frame.png"), cv::IMREAD_UNCHANGED);
	ASSERT_EQ(first.type(), CV_16UC1);
	EXPECT_EQ(first.at<uint16_t>(2, 3), 124);  // frame 123 + 1
	EXPECT_EQ(first.at<uint16_t>(2, 1), 0);	 // never
}

TEST_F(SafetyMapFiles, OptionalLayersAbsentStayAbsent)
{
	SafetyMapData m = handMap();
	m.slope_deg.clear();
	m.height_m.clear();
	m.visible.clear();
	m.first_frame.clear();
	writeSafetyMap(path("map"), m);
	EXPECT_FALSE(std::filesystem::exists(path("map/slope_deg.png")));
	EXPECT_FALSE(std::filesystem::exists(path("map/visible.png")));
	const SafetyMapData r = readSafetyMap(path("map"));
	EXPECT_EQ(r.labels, m.labels);
	EXPECT_TRUE(r.slope_deg.empty());
	EXPECT_TRUE(r.height_m.empty());
	EXPECT_TRUE(r.visible.empty());
	EXPECT_TRUE(r.first_frame.empty());
}

TEST_F(SafetyMapFiles, MissingFolderNamesIt)
{
	const std::string dir = path("no_such_map");
	try
	{
		readSafetyMap(dir);
		FAIL() << "expected an exception";
	}
	catch (const std::runtime_error& e)
	{
		EXPECT_NE(std::string(e.what()).find(dir), std::string::npos) << e.what();
		EXPECT_NE(std::string(e.what()).find("safety_map.yaml"), std::string::npos) << e.what();
	}
}

TEST_F(SafetyMapFiles, LabelValueSevenNamesLabelsPng)
{
	writeSafetyMap(path("map"), handMap());
	cv::Mat labels = cv::imread(path("map/labels.png"), cv::IMREAD_UNCHANGED);
	labels.at<uint8_t>(1, 2) = 7;
	ASSERT_TRUE(cv::imwrite(path("map/labels.png"), labels));
	try
	{
		readSafetyMap(path("map"));
		FAIL() << "expected an exception";
	}
	catch (const std::runtime_error& e)
	{
		const std::string msg = e.what();
		EXPECT_NE(msg.find("labels.png"), std::string::npos) << msg;
		EXPECT_NE(msg.find("= 7"), std::string::npos) << msg;
		EXPECT_NE(msg.find("(2,1)"), std::string::npos) << msg;	// pixel (column, row)
	}
}

TEST_F(SafetyMapFiles, LayerOfWrongSizeNamesTheFile)
{
	writeSafetyMap(path("map"), handMap());
	ASSERT_TRUE(cv::imwrite(path("map/slope_deg.png"), cv::Mat(3, 5, CV_16UC1, cv::Scalar(0))));
	try
	{
		readSafetyMap(path("map"));
		FAIL() << "expected an exception";
	}
	catch (const std::runtime_error& e)
	{
		EXPECT_NE(std::string(e.what()).find("slope_deg.png"), std::string::npos) << e.what();
	}
}

TEST_F(SafetyMapFiles, LabelLayerOfWrongSizeIsRejectedOnWrite)
{
	SafetyMapData m = handMap();
	m.labels.pop_back();
	EXPECT_THROW(writeSafetyMap(path("map"), m), std::runtime_error);
	EXPECT_FALSE(std::filesystem::exists(path("map/safety_map.yaml")));
}
}  // namespace lsm
