#pragma once
/** @file LiveRecorder.h
 * Records every observation lsm-live receives to a rawlog (lsm::RawlogWriter, images external)
 * from a background thread. Observations are written in timestamp order within a reorder window
 * of `window_s` (sensors deliver with different latencies); close() writes the rest.
 * Thread-safe: push() from any thread.
 */
#include <mrpt/obs/CObservation.h>

#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "lsm/core/RawlogWriter.h"

namespace lsm::live
{
class LiveRecorder
{
   public:
	LiveRecorder(const std::string& rawlog, double window_s = 1.0);
	~LiveRecorder();
	void push(const mrpt::obs::CObservation::Ptr& obs);
	/** Writes everything still queued and renames the rawlog to its final name. */
	void close();
	size_t written() const { return writer_.objectsWritten(); }
	const std::string& path() const { return writer_.path(); }

   private:
	void loop();
	void writeOne(const mrpt::obs::CObservation::Ptr& obs);
	RawlogWriter writer_;
	double window_s_;
	std::multimap<double, mrpt::obs::CObservation::Ptr> queue_;
	double newest_t_ = -1e300;
	std::mutex mtx_;
	std::condition_variable cv_;
	bool closing_ = false, closed_ = false;
	size_t stereo_ = 0;
	std::string error_;
	std::thread thread_;
};

}  // namespace lsm::live
