#pragma once
/** @file LiveRunner.h
 * lsm-live's engine: the MapBuilder pipeline (the same as lsm-build's) fed by MRPT hardware
 * drivers. Every .ini section with a `driver` key is one sensor in rawlog-grabber's format
 * (CGenericSensor::createSensorPtr(driver), loadConfig, initialize, then doProcess +
 * getObservations at its `process_rate`), each in its own thread. One processing thread merges
 * them: laser, odometry and other non-stereo observations go to MapBuilder::process in time
 * order (an observation is released once every live sensor has sent something at least as new;
 * a sensor silent for `sensor_timeout_s` is reported and no longer waited for); of the stereo
 * frames only the newest is kept, and it is handed over only when the pipeline has finished the
 * previous one, so a slow pipeline skips frames (counted) instead of queueing them.
 * The DESIGN §2 files are written every `save_every_s` and at the end; with a record path every
 * received observation is written to a rawlog (images external) in time order.
 *
 * [live] keys: pipeline_config (the lsm-build .ini with the pipeline sections, relative to the
 * live .ini's folder; its keys can be overridden in the live .ini), save_every_s,
 * sensor_timeout_s, status_every_s. Thread-safety: construct, configure and run() from one thread;
 * stats() may be read from callbacks.
 */
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/config/CLoadableOptions.h>
#include <mrpt/obs/CObservationStereoImages.h>

#include <array>
#include <atomic>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "lsm/core/Params.h"
#include "lsm/pipeline/MapBuilder.h"

namespace lsm::live
{
/** Per-sensor counters. */
struct SensorStats
{
	std::string section, driver;
	size_t received = 0;
	bool stalled = false;  //!< silent for more than sensor_timeout_s (now)
	int stalls = 0;	 //!< times it went silent
	std::string error;	//!< why its thread ended early (driver exception), if it did
};

struct LiveStats
{
	size_t stereo_received = 0, stereo_delivered = 0, stereo_skipped = 0;
	size_t other_delivered = 0, saves = 0;
	int frames_processed = 0;
	double wall_s = 0;
	std::vector<SensorStats> sensors;
};

class LiveRunner
{
   public:
	struct Parameters : mrpt::config::CLoadableOptions
	{
		std::string pipeline_config;  //!< lsm-build .ini, relative to the live .ini's folder (empty: all in the live .ini)
		double save_every_s = 10;  //!< DESIGN §2 files written this often (0 = only at the end) [s]
		double sensor_timeout_s = 1.0;	//!< a sensor silent this long is reported and not waited for [s]
		double status_every_s = 2;	//!< status line period (0 = none) [s]

		void loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section) override;
		void saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const override;
	};

	/** Called in the processing thread after each processed stereo frame (the live view). */
	using FrameView = std::function<void(const pipeline::MapBuilder& mb, const mrpt::obs::CObservationStereoImages& obs, const mrpt::poses::CPose3D& T_map_robot)>;

	/** Loads the live .ini (and its pipeline_config) with `overrides` {section, key, value}
	 * applied; creates the pipeline and every sensor (not started). Throws naming file, section or
	 * key. */
	LiveRunner(const std::string& ini_path, const std::vector<ConfigOverride>& overrides = {});
	~LiveRunner();

	void setOutputDir(const std::string& dir) { out_dir_ = dir; }
	void setRecordPath(const std::string& rawlog) { record_path_ = rawlog; }
	void setFrameView(FrameView v) { view_ = std::move(v); }
	/** Extra per-frame callback (progress; tests inject a slow stage here). */
	void setFrameCallback(pipeline::MapBuilder::FrameCallback cb) { extra_cb_ = std::move(cb); }
	void setLog(std::ostream* out, std::ostream* err) { out_ = out, err_ = err; }

	/** Runs until `stop` becomes true, `duration_s` (> 0) elapses, or every sensor has ended;
	 * then drains, finishes and writes the outputs. Returns the final stats. */
	LiveStats run(const std::atomic<bool>& stop, double duration_s);

	const pipeline::MapBuilder& mapBuilder() const { return *mb_; }
	const Parameters& parameters() const { return p_; }
	/** The merged configuration (pipeline + live .ini + overrides). */
	const mrpt::config::CConfigFileMemory& config() const { return cfg_; }
	/** Section names of the sensors, in file order. */
	std::vector<std::string> sensorSections() const;

   private:
	struct Impl;
	std::unique_ptr<Impl> impl_;
	mrpt::config::CConfigFileMemory cfg_;
	Parameters p_;
	std::unique_ptr<pipeline::MapBuilder> mb_;
	std::string out_dir_, record_path_;
	FrameView view_;
	pipeline::MapBuilder::FrameCallback extra_cb_;
	std::ostream *out_ = nullptr, *err_ = nullptr;
};

}  // namespace lsm::live
