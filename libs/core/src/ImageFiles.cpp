#include "lsm/core/ImageFiles.h"

#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "lsm/core/FileUtils.h"

namespace lsm
{
void writeImageAtomically(const std::string& path, const cv::Mat& img, const std::vector<int>& params)
{
	writeFileAtomically(path, [&](const std::string& tmp) {
		if (!cv::imwrite(tmp, img, params)) throw std::runtime_error("cannot write image '" + path + "'");
	});
}
}  // namespace lsm
