// Felzenszwalb-Huttenlocher segmentation: hand-made images and the own backend against ximgproc.
#include <gtest/gtest.h>

#include "StereoTestData.h"
#include "lsm/stereo/GraphSegmenter.h"

namespace lsm::stereo
{
TEST(GraphSegmenter, TwoColourHalvesGiveTwoSegments)
{
	// sigma 0.1: no blur, so no intermediate-colour column at the edge
	cv::Mat img(40, 60, CV_8UC3, cv::Scalar(20, 30, 40));
	img.colRange(30, 60).setTo(cv::Scalar(200, 180, 160));
	for (auto b : {GraphSegmenter::Backend::Own, GraphSegmenter::Backend::XImgProc})
	{
		cv::Mat labels;
		EXPECT_EQ(GraphSegmenter(b, 0.1, 100, 10).segment(img, labels), 2) << GraphSegmenter::backendName(b);
		ASSERT_EQ(labels.type(), CV_32SC1);
		EXPECT_EQ(labels.at<int>(0, 0), 0);	 // numbered in raster order
		EXPECT_EQ(labels.at<int>(39, 29), 0);
		EXPECT_EQ(labels.at<int>(0, 30), 1);
		EXPECT_EQ(labels.at<int>(39, 59), 1);
	}
}

TEST(GraphSegmenter, SmallComponentsAreMerged)
{
	cv::Mat img(50, 50, CV_8UC1, cv::Scalar(100));
	img(cv::Rect(10, 10, 3, 3)).setTo(250);	 // 9 px island < min_size 20 -> merged
	img(cv::Rect(30, 30, 10, 10)).setTo(250);  // 100 px stays
	cv::Mat labels;
	EXPECT_EQ(GraphSegmenter(GraphSegmenter::Backend::Own, 0.1, 50, 20).segment(img, labels), 2);
	EXPECT_EQ(labels.at<int>(11, 11), labels.at<int>(0, 0));
	EXPECT_NE(labels.at<int>(35, 35), labels.at<int>(0, 0));
}

TEST(GraphSegmenter, OwnAgreesWithXImgProcOnMiddlebury)
{
	const auto s = testdata::loadMiddlebury(std::string(LSM_SHARED_DIR) + "/data/middlebury_v2/tsukuba");
	cv::Mat a, b;
	const int na = GraphSegmenter(GraphSegmenter::Backend::Own, 0.5, 60, 20).segment(s.left, a);
	const int nb = GraphSegmenter(GraphSegmenter::Backend::XImgProc, 0.5, 60, 20).segment(s.left, b);
	const double agree = partitionAgreement(a, b);
	std::printf("[ measured ] segments own %d ximgproc %d, partition agreement %.5f\n", na, nb, agree);
	EXPECT_NEAR(na, nb, 0.02 * nb);
	EXPECT_GT(agree, 0.995);
	EXPECT_DOUBLE_EQ(partitionAgreement(a, a), 1.0);
}

TEST(GraphSegmenter, RejectsBadInput)
{
	cv::Mat labels;
	EXPECT_THROW(GraphSegmenter(GraphSegmenter::Backend::Own, 0.5, 100, 10).segment(cv::Mat(), labels), std::invalid_argument);
	EXPECT_THROW(GraphSegmenter(GraphSegmenter::Backend::Own, 0.5, 100, 10).segment(cv::Mat(5, 5, CV_32F), labels), std::invalid_argument);
	EXPECT_THROW(GraphSegmenter(GraphSegmenter::Backend::Own, 0, 100, 10), std::invalid_argument);
}
}  // namespace lsm::stereo
