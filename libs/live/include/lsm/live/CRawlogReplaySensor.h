#pragma once
/** @file CRawlogReplaySensor.h
 * A CGenericSensor (driver name `CRawlogReplaySensor`) that replays the observations of chosen
 * classes from a rawlog at real-time rate (times a speed factor), keeping their timestamps — the
 * laser and odometry counterpart of CCameraSensor's `grabber_type = rawlog`, for testing the live
 * path without hardware. The replay clock starts at the first doProcess() and at the rawlog's
 * first timestamp (any class), so several replay sensors (and a camera replaying at its frame
 * rate) stay in step.
 *
 * [SENSOR] keys (besides CGenericSensor's `process_rate`, `sensorLabel`, ...):
 *   rawlog_file        = file.rawlog   ; required
 *   observation_class  = CObservation2DRangeScan   ; comma-separated MRPT class names
 *   label_filter       =               ; only these sensorLabels (empty = any)
 *   speed              = 1.0           ; replay speed factor (> 0)
 *   stop_after_s       = -1            ; go silent (still connected, never finished) after this
 *                                        ; much rawlog time: a sensor that stops sending; -1 = never [s]
 * Observations keep their own sensorLabel. Thread-safety: as any CGenericSensor (one thread calls
 * doProcess(), getObservations() is thread-safe).
 */
#include <mrpt/hwdrivers/CGenericSensor.h>
#include <mrpt/obs/CObservation.h>

#include <chrono>
#include <deque>
#include <memory>
#include <set>
#include <string>

namespace lsm::live
{
class CRawlogReplaySensor : public mrpt::hwdrivers::CGenericSensor
{
	DEFINE_GENERIC_SENSOR(CRawlogReplaySensor)

   public:
	CRawlogReplaySensor();
	~CRawlogReplaySensor() override;

	/** Opens the rawlog; throws naming it. */
	void initialize() override;
	/** Delivers every observation whose (rawlog time - start) / speed has elapsed. */
	void doProcess() override;
	/** True once the rawlog is exhausted (not when silenced by stop_after_s). */
	bool finished() const { return finished_; }
	size_t delivered() const { return delivered_; }

   protected:
	void loadConfig_sensorSpecific(const mrpt::config::CConfigFileBase& cfg, const std::string& section) override;

   private:
	bool readNext();  //!< appends the next wanted observation to queue_; false at the end
	struct Impl;
	std::unique_ptr<Impl> impl_;
	std::string rawlog_file_, section_;
	std::set<std::string> classes_, labels_;
	double speed_ = 1.0, stop_after_s_ = -1, t0_ = 0;
	std::deque<mrpt::obs::CObservation::Ptr> queue_;
	std::chrono::steady_clock::time_point wall0_;
	bool started_ = false, finished_ = false, silent_ = false;
	size_t delivered_ = 0;
};

}  // namespace lsm::live
