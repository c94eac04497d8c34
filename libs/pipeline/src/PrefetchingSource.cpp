#include "lsm/pipeline/PrefetchingSource.h"

#include <mrpt/obs/CObservationStereoImages.h>

namespace lsm::pipeline
{
PrefetchingSource::PrefetchingSource(RawlogSource& src, int max_stereo_ahead, DecodePredicate decode)
	: src_(src), max_ahead_(std::max(1, max_stereo_ahead)), decode_(std::move(decode)), worker_([this] { produce(); })
{
}

PrefetchingSource::~PrefetchingSource()
{
	{
		std::lock_guard<std::mutex> lk(m_);
		stop_ = true;
	}
	cv_.notify_all();
	worker_.join();
}

void PrefetchingSource::produce()
{
	while (true)
	{
		auto o = src_.next();
		const auto st = std::dynamic_pointer_cast<mrpt::obs::CObservationStereoImages>(o);
		if (st && (!decode_ || decode_(*st)))
		{
			try
			{
				st->imageLeft.forceLoad();
				if (st->hasImageRight) st->imageRight.forceLoad();
			}
			catch (const std::exception&)
			{
				// left unloaded: the consumer reports it naming the frame
			}
		}
		std::unique_lock<std::mutex> lk(m_);
		cv_.wait(lk, [&] { return stop_ || stereo_queued_ < max_ahead_; });
		if (stop_) return;
		if (!o)
		{
			done_ = true;
			cv_.notify_all();
			return;
		}
		queue_.push_back(o);
		stereo_queued_ += st != nullptr;
		cv_.notify_all();
	}
}

mrpt::obs::CObservation::Ptr PrefetchingSource::next()
{
	std::unique_lock<std::mutex> lk(m_);
	cv_.wait(lk, [&] { return !queue_.empty() || done_; });
	if (queue_.empty()) return nullptr;
	auto o = queue_.front();
	queue_.pop_front();
	if (std::dynamic_pointer_cast<mrpt::obs::CObservationStereoImages>(o)) --stereo_queued_;
	cv_.notify_all();
	return o;
}
}  // namespace lsm::pipeline
