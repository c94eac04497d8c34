#pragma once
/** @file ImageFiles.h  Writing images without leaving half-written files. */
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace lsm
{
/** cv::imwrite(path, img, params) through writeFileAtomically (FileUtils.h): `path` is either
 * complete or untouched; throws std::runtime_error naming `path` when OpenCV cannot write it. The
 * format comes from the extension. */
void writeImageAtomically(const std::string& path, const cv::Mat& img, const std::vector<int>& params = {});
}  // namespace lsm
