#include "lsm/core/RawlogWriter.h"

#include <mrpt/img/CImage.h>
#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/obs/CObservationImage.h>
#include <mrpt/obs/CObservationStereoImages.h>
#include <mrpt/serialization/CArchive.h>

#include <filesystem>
#include <regex>
#include <set>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "lsm/core/FileUtils.h"

namespace fs = std::filesystem;

namespace lsm
{
struct RawlogWriter::Impl
{
	mrpt::io::CFileGZOutputStream out;
	std::set<std::string> images;  //!< external image files the written observations refer to
};

namespace
{
void addExternal(const mrpt::img::CImage& im, std::set<std::string>& files)
{
	if (im.isExternallyStored()) files.insert(fs::path(im.getExternalStorageFile()).filename().string());
}

/** An image file as lsm's writers name them: <label>_<6 digits>_left|right|disp.<image extension>. */
bool isLsmImageFile(const fs::path& p)
{
	if (!hasImageExtension(p)) return false;
	static const std::regex name(R"(.+_[0-9]{6}_(left|right|disp))");
	return std::regex_match(p.stem().string(), name);
}
}  // namespace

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
	if (const auto* st = dynamic_cast<const mrpt::obs::CObservationStereoImages*>(&obj))
	{
		addExternal(st->imageLeft, impl_->images);
		if (st->hasImageRight) addExternal(st->imageRight, impl_->images);
		if (st->hasImageDisparity) addExternal(st->imageDisparity, impl_->images);
	}
	else if (const auto* im = dynamic_cast<const mrpt::obs::CObservationImage*>(&obj))
		addExternal(im->image, impl_->images);
}

void RawlogWriter::close()
{
	impl_->out.close();
	std::error_code ec;
	fs::rename(tmp_path_, path_, ec);
	if (ec) throw std::runtime_error("cannot rename '" + tmp_path_ + "' to '" + path_ + "': " + ec.message());
	// A rawlog written over an earlier one (fewer frames) leaves its images behind. Only files named
	// as lsm's writers name them, and never through a linked folder (it may be shared).
	if (fs::is_symlink(images_dir_, ec)) return;
	for (const auto& e : fs::directory_iterator(images_dir_, ec))
		if (!e.is_symlink(ec) && e.is_regular_file(ec) && isLsmImageFile(e.path()) && !impl_->images.count(e.path().filename().string()))
			if (fs::remove(e.path(), ec)) ++stale_removed_;
}
}  // namespace lsm
