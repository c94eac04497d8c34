#pragma once
/** @file PrefetchingSource.h
 * Reads a RawlogSource on a background thread, decoding the external images of stereo
 * observations ahead of use, so image decoding overlaps the processing of earlier frames.
 * next() returns the observations in file order; the read-ahead is bounded to `max_stereo_ahead`
 * stereo frames. A decoding error is not raised here: the image stays unloaded and the consumer
 * meets the error where it names the frame. One consumer thread.
 * `decode` (optional) says which stereo observations are worth decoding: the others (frames outside
 * lsm-build's --frames range, other cameras' labels) are passed on with their images unloaded, so a
 * short range of a long rawlog does not decode the whole file.
 */
#include <functional>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

#include "lsm/pipeline/RawlogSource.h"

namespace mrpt::obs
{
class CObservationStereoImages;
}

namespace lsm::pipeline
{
class PrefetchingSource
{
   public:
	using DecodePredicate = std::function<bool(const mrpt::obs::CObservationStereoImages&)>;
	PrefetchingSource(RawlogSource& src, int max_stereo_ahead = 4, DecodePredicate decode = {});
	~PrefetchingSource();
	PrefetchingSource(const PrefetchingSource&) = delete;
	PrefetchingSource& operator=(const PrefetchingSource&) = delete;

	/** The next observation, or nullptr at the end of the source. */
	mrpt::obs::CObservation::Ptr next();

   private:
	void produce();
	RawlogSource& src_;
	const int max_ahead_;
	const DecodePredicate decode_;
	std::mutex m_;
	std::condition_variable cv_;
	std::deque<mrpt::obs::CObservation::Ptr> queue_;
	int stereo_queued_ = 0;
	bool done_ = false, stop_ = false;
	std::thread worker_;
};

}  // namespace lsm::pipeline
