#pragma once
/** @file LiveRunnerImpl.h  LiveRunner's sensors and their grabbing threads (private). */
#include <mrpt/hwdrivers/CGenericSensor.h>
#include <mrpt/obs/CObservationStereoImages.h>

#include <atomic>
#include <chrono>
#include <limits>
#include <mutex>
#include <thread>
#include <vector>

#include "LiveRecorder.h"
#include "lsm/live/CRawlogReplaySensor.h"
#include "lsm/live/LiveRunner.h"

namespace lsm::live
{
using Clock = std::chrono::steady_clock;

/** One sensor and its grabbing thread. */
struct Sensor
{
	SensorStats stats;
	mrpt::hwdrivers::CGenericSensor::Ptr drv;
	double rate_hz = 0;
	std::string images_dir;	 //!< replayed rawlog's <name>_Images (external images are resolved against it)
	std::thread thread;
	std::atomic<bool> ended{false};
	// processing-thread state
	bool sends_stereo = false, sends_other = false;
	double last_t = -std::numeric_limits<double>::infinity();  //!< newest non-stereo timestamp
	Clock::time_point last_wall;
};

/** The "Message:" line of an MRPT exception (its first line otherwise), without the backtrace. */
inline std::string shortMessage(const std::exception& e)
{
	std::string m = mrpt::exception_to_str(e);
	const auto p = m.find("Message:");
	if (p != std::string::npos) m = m.substr(p + 8);
	m.erase(0, m.find_first_not_of(" \t"));
	return m.substr(0, m.find('\n'));
}

/** Makes the relative external image paths of a replayed stereo observation absolute (MRPT
 * 2.5.8's CCameraSensor keeps them relative to a mis-detected folder, DESIGN §6). */
inline void resolveImages(mrpt::obs::CObservation& o, const std::string& images_dir)
{
	auto* st = dynamic_cast<mrpt::obs::CObservationStereoImages*>(&o);
	if (!st || images_dir.empty()) return;
	for (auto* img : {&st->imageLeft, &st->imageRight, &st->imageDisparity})
		if (img->isExternallyStored() && !img->getExternalStorageFile().empty() && img->getExternalStorageFile()[0] != '/')
			img->setExternalStorage(images_dir + "/" + img->getExternalStorageFile());
}

struct LiveRunner::Impl
{
	std::vector<std::unique_ptr<Sensor>> sensors;
	std::mutex inbox_mtx;
	std::vector<std::pair<size_t, mrpt::obs::CObservation::Ptr>> inbox;
	std::atomic<bool> stop_sensors{false};

	void grab(size_t i)
	{
		Sensor& s = *sensors[i];
		const auto period = std::chrono::duration<double>(s.rate_hz > 0 ? 1.0 / s.rate_hz : 0.01);
		while (!stop_sensors)
		{
			const auto t0 = Clock::now();
			try
			{
				s.drv->doProcess();
			}
			catch (const std::exception& e)
			{
				s.stats.error = shortMessage(e);
				break;
			}
			const auto objs = s.drv->getObservations();
			{
				std::lock_guard<std::mutex> lk(inbox_mtx);
				for (const auto& [t, o] : objs)
					if (auto ob = std::dynamic_pointer_cast<mrpt::obs::CObservation>(o))
					{
						resolveImages(*ob, s.images_dir);
						inbox.emplace_back(i, ob);
					}
			}
			if (auto r = std::dynamic_pointer_cast<CRawlogReplaySensor>(s.drv); r && r->finished())
			{
				s.stats.error = "end of its rawlog";
				break;
			}
			std::this_thread::sleep_until(t0 + period);
		}
		s.ended = true;
	}
};

}  // namespace lsm::live
