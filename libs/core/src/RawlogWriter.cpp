#include "lsm/core/RawlogWriter.h"

#include <mrpt/img/CImage.h>
#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/serialization/CArchive.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "lsm/core/FileUtils.h"

namespace fs = std::filesystem;

namespace lsm
{
struct RawlogWriter::Impl
{
	mrpt::io::CFileGZOutputStream out;
};

std::string RawlogWriter::imagesDirFor(const std::string& rawlog_path)
{
	const fs::path p(rawlog_path);
	return (p.parent_path() / (p.stem().string() + "_Images")).string();
}

RawlogWriter::RawlogWriter(const std::string& rawlog_path) : impl_(std::make_unique<Impl>()), path_(rawlog_path)
{
	const fs::path p(rawlog_path);
	ensureWritableDirectory(p.parent_path().empty() ? "." : p.parent_path().string());
	images_dir_ = imagesDirFor(rawlog_path);
	ensureWritableDirectory(images_dir_);
	tmp_path_ = rawlog_path + ".part";
	if (!impl_->out.open(tmp_path_)) throw std::runtime_error("cannot create rawlog '" + tmp_path_ + "'");
}

RawlogWriter::~RawlogWriter()
{
	if (impl_ && impl_->out.fileOpenCorrectly())
	{
		impl_->out.close();
		std::error_code ec;
		fs::remove(tmp_path_, ec);
	}
}

void RawlogWriter::saveExternalImage(const cv::Mat& bgr, const std::string& images_dir, const std::string& file_name, int jpeg_quality,
									 mrpt::img::CImage& out)
{
	const std::string full = (fs::path(images_dir) / file_name).string();
	std::vector<int> opts;
	if (fs::path(file_name).extension() == ".jpg")
		opts = {cv::IMWRITE_JPEG_QUALITY, jpeg_quality};
	else
		// Fastest zlib level with run-length matching only: on lsm-sim's 640x480 frames 17 % smaller
		// and 22 % faster to decode (4.6 against 5.9 ms) than level 1 with the default strategy;
		// decoding is a tenth of lsm-build's CPU per frame
		opts = {cv::IMWRITE_PNG_COMPRESSION, 1, cv::IMWRITE_PNG_STRATEGY, cv::IMWRITE_PNG_STRATEGY_RLE};
	if (!cv::imwrite(full, bgr, opts)) throw std::runtime_error("cannot write image '" + full + "'");
	out = mrpt::img::CImage();
	out.setExternalStorage(file_name);
}

void RawlogWriter::write(const mrpt::serialization::CSerializable& obj)
{
	auto arch = mrpt::serialization::archiveFrom(impl_->out);
	arch << obj;
	++count_;
}

void RawlogWriter::close()
{
	impl_->out.close();
	std::error_code ec;
	fs::rename(tmp_path_, path_, ec);
	if (ec) throw std::runtime_error("cannot rename '" + tmp_path_ + "' to '" + path_ + "': " + ec.message());
}
}  // namespace lsm
