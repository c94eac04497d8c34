#include "LiveRecorder.h"

#include <mrpt/obs/CObservationStereoImages.h>

#include <stdexcept>

namespace lsm::live
{
LiveRecorder::LiveRecorder(const std::string& rawlog, double window_s) : writer_(rawlog), window_s_(window_s), thread_([this] { loop(); }) {}

LiveRecorder::~LiveRecorder()
{
	try
	{
		close();
	}
	catch (const std::exception&)
	{
	}
}

void LiveRecorder::push(const mrpt::obs::CObservation::Ptr& obs)
{
	std::lock_guard<std::mutex> lk(mtx_);
	const double t = mrpt::Clock::toDouble(obs->timestamp);
	queue_.emplace(t, obs);
	newest_t_ = std::max(newest_t_, t);
	cv_.notify_one();
}

void LiveRecorder::writeOne(const mrpt::obs::CObservation::Ptr& obs)
{
	auto st = std::dynamic_pointer_cast<mrpt::obs::CObservationStereoImages>(obs);
	if (!st)
	{
		writer_.write(*obs);
		return;
	}
	// A copy whose images refer to files in the recording's own <name>_Images folder.
	mrpt::obs::CObservationStereoImages copy(*st);
	char base[96];
	std::snprintf(base, sizeof(base), "%s_%06zu", st->sensorLabel.c_str(), stereo_++);
	st->imageLeft.forceLoad();
	RawlogWriter::saveExternalImage(st->imageLeft.asCvMatRef(), writer_.imagesDir(), std::string(base) + "_left.png", 95, copy.imageLeft);
	if (st->hasImageRight)
	{
		st->imageRight.forceLoad();
		RawlogWriter::saveExternalImage(st->imageRight.asCvMatRef(), writer_.imagesDir(), std::string(base) + "_right.png", 95, copy.imageRight);
	}
	copy.hasImageDisparity = false;
	writer_.write(copy);
}

void LiveRecorder::loop()
{
	std::unique_lock<std::mutex> lk(mtx_);
	while (true)
	{
		cv_.wait(lk, [&] { return closing_ || (!queue_.empty() && queue_.begin()->first < newest_t_ - window_s_); });
		while (!queue_.empty() && (closing_ || queue_.begin()->first < newest_t_ - window_s_))
		{
			auto obs = queue_.begin()->second;
			queue_.erase(queue_.begin());
			lk.unlock();
			try
			{
				writeOne(obs);
			}
			catch (const std::exception& e)
			{
				lk.lock();
				error_ = e.what();
				return;
			}
			lk.lock();
		}
		if (closing_) return;
	}
}

void LiveRecorder::close()
{
	{
		std::lock_guard<std::mutex> lk(mtx_);
		if (closed_) return;
		closing_ = closed_ = true;
		cv_.notify_one();
	}
	thread_.join();
	if (!error_.empty()) throw std::runtime_error("recording '" + writer_.path() + "': " + error_);
	writer_.close();
}

}  // namespace lsm::live
