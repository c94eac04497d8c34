#pragma once
/** @file RawlogWriter.h
 * Writes an observations-only MRPT rawlog (gz-compressed stream of serialized observations) with
 * images stored externally in `<rawlog stem>_Images/` beside it — the layout RawLogViewer and
 * rawlog-edit expect. The rawlog is written under a temporary name and renamed by close(), so an
 * interrupted run never leaves a truncated `.rawlog` behind. Not thread-safe.
 */
#include <memory>
#include <string>

namespace cv
{
class Mat;
}
namespace mrpt::img
{
class CImage;
}
namespace mrpt::serialization
{
class CSerializable;
}

namespace lsm
{
class RawlogWriter
{
   public:
	/** Creates the images folder; throws naming the path if it or the rawlog cannot be created. */
	explicit RawlogWriter(const std::string& rawlog_path);
	~RawlogWriter();
	RawlogWriter(const RawlogWriter&) = delete;
	RawlogWriter& operator=(const RawlogWriter&) = delete;

	/** `<dir>/<stem>_Images` (computed here: MRPT 2.5.8's detectImagesDirectory drops a '/'). */
	static std::string imagesDirFor(const std::string& rawlog_path);
	const std::string& imagesDir() const { return images_dir_; }
	const std::string& path() const { return path_; }

	/** Saves `bgr` as `file_name` in the images folder (PNG, or JPEG at `jpeg_quality` 1..100 when
	 * the name ends in .jpg) and returns an image that refers to it externally. */
	static void saveExternalImage(const cv::Mat& bgr, const std::string& images_dir, const std::string& file_name, int jpeg_quality,
								  mrpt::img::CImage& out);

	void write(const mrpt::serialization::CSerializable& obj);
	/** Flushes and renames to the final name. Image files of the images folder named as lsm's
	 * writers name them (<label>_<NNNNNN>_left|right|disp.<ext>) that no written stereo or image
	 * observation refers to (left by an earlier rawlog of the same name) are removed; nothing is
	 * removed when the images folder is a symbolic link (it may be shared). */
	void close();
	size_t objectsWritten() const { return count_; }
	/** Image files close() removed from the images folder. */
	size_t staleImagesRemoved() const { return stale_removed_; }

   private:
	struct Impl;
	std::unique_ptr<Impl> impl_;
	std::string path_, tmp_path_, images_dir_;
	size_t count_ = 0, stale_removed_ = 0;
};

}  // namespace lsm
