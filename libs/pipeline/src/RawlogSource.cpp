#include "lsm/pipeline/RawlogSource.h"

#include <mrpt/img/CImage.h>
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/serialization/CArchive.h>

#include <filesystem>
#include <stdexcept>

#include "lsm/core/RawlogWriter.h"

namespace lsm::pipeline
{
struct RawlogSource::Impl
{
	mrpt::io::CFileGZInputStream in;
	mrpt::poses::CPose2D odo;  //!< accumulated odometry of action/SF rawlogs
};

RawlogSource::RawlogSource(const std::string& path) : impl_(std::make_unique<Impl>()), path_(path)
{
	if (!std::filesystem::exists(path)) throw std::runtime_error("rawlog '" + path + "' does not exist");
	if (!impl_->in.open(path)) throw std::runtime_error("cannot open rawlog '" + path + "'");
	images_dir_ = RawlogWriter::imagesDirFor(path);
	if (std::filesystem::is_directory(images_dir_)) mrpt::img::CImage::setImagesPathBase(images_dir_);
	// Read ahead the first object: a file that does not start with one is not a rawlog (an empty
	// file is an empty rawlog).
	readMore();
	if (truncated_ && objects_ == 0) throw std::runtime_error("'" + path + "' is not an MRPT rawlog: " + problem_);
}

RawlogSource::~RawlogSource() = default;

bool RawlogSource::readMore()
{
	if (ended_) return false;
	mrpt::serialization::CSerializable::Ptr obj;
	const uint64_t pos0 = impl_->in.getPosition();
	try
	{
		auto arch = mrpt::serialization::archiveFrom(impl_->in);
		obj = arch.ReadObject();
	}
	catch (const std::exception& e)
	{
		ended_ = true;
		// Nothing consumed: the file ended between two objects (a clean end). Otherwise the last
		// object is cut short (a truncated file) or unreadable.
		if (impl_->in.getPosition() == pos0) return false;
		truncated_ = true;
		std::string what = e.what();
		const auto nl = what.find("Message:");
		if (nl != std::string::npos) what = what.substr(nl + 9, what.find('\n', nl) - nl - 9);
		problem_ = "rawlog '" + path_ + "' is truncated or corrupt after " + std::to_string(objects_) + " objects (" + what.substr(0, 160) + ")";
		return false;
	}
	++objects_;
	if (auto o = std::dynamic_pointer_cast<mrpt::obs::CObservation>(obj))
		pending_.push_back(o);
	else if (auto sf = std::dynamic_pointer_cast<mrpt::obs::CSensoryFrame>(obj))
	{
		for (const auto& so : *sf) pending_.push_back(so);
	}
	else if (auto acts = std::dynamic_pointer_cast<mrpt::obs::CActionCollection>(obj))
	{
		// Odometry increments of action/SF rawlogs become odometry observations.
		if (auto mv = acts->getBestMovementEstimation())
		{
			impl_->odo = impl_->odo + mv->rawOdometryIncrementReading;
			auto odo = mrpt::obs::CObservationOdometry::Create();
			odo->timestamp = mv->timestamp;
			odo->sensorLabel = "ODOMETRY";
			odo->odometry = impl_->odo;
			pending_.push_back(odo);
		}
	}
	return true;
}

mrpt::obs::CObservation::Ptr RawlogSource::next()
{
	while (pending_.empty())
		if (!readMore()) return nullptr;
	auto o = pending_.front();
	pending_.pop_front();
	return o;
}
}  // namespace lsm::pipeline
