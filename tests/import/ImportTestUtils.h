#pragma once
/** @file ImportTestUtils.h  Tiny generated stereo datasets for the lsm-import tests. */
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/obs/CObservationStereoImages.h>
#include <mrpt/serialization/CArchive.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "TempDirTest.h"

namespace lsm::importer::test
{
namespace fs = std::filesystem;

/** Writes `n` pairs of w x h PNGs named NNNNNN.png into `dir`/left and `dir`/right; pixel values
 * encode the pair index and side so a test can tell the copies apart. */
inline void writePairs(const fs::path& dir, int n, int w, int h, const std::string& left = "left", const std::string& right = "right")
{
	fs::create_directories(dir / left);
	fs::create_directories(dir / right);
	for (int i = 0; i < n; ++i)
	{
		char name[32];
		std::snprintf(name, sizeof(name), "%06d.png", i);
		cv::imwrite((dir / left / name).string(), cv::Mat(h, w, CV_8UC1, cv::Scalar(10 + i)));
		cv::imwrite((dir / right / name).string(), cv::Mat(h, w, CV_8UC1, cv::Scalar(100 + i)));
	}
}

/** Every stereo observation of a rawlog, read with MRPT's archive directly (not our code). */
inline std::vector<mrpt::obs::CObservationStereoImages::Ptr> readStereo(const std::string& rawlog)
{
	mrpt::io::CFileGZInputStream in;
	if (!in.open(rawlog)) throw std::runtime_error("cannot open '" + rawlog + "'");
	auto arch = mrpt::serialization::archiveFrom(in);
	std::vector<mrpt::obs::CObservationStereoImages::Ptr> out;
	while (true)
	{
		try
		{
			out.push_back(std::dynamic_pointer_cast<mrpt::obs::CObservationStereoImages>(arch.ReadObject()));
		}
		catch (const mrpt::serialization::CExceptionEOF&)
		{
			break;
		}
	}
	return out;
}

}  // namespace lsm::importer::test
