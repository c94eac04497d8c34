#include "lsm/live/LiveRunner.h"

#include <mrpt/hwdrivers/CGenericSensor.h>
#include <mrpt/system/os.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <map>
#include <mutex>
#include <ostream>
#include <thread>

#include "LiveRunnerImpl.h"
#include "lsm/core/FileUtils.h"
#include "lsm/core/RawlogWriter.h"
#include "lsm/core/Params.h"
#include "lsm/live/CRawlogReplaySensor.h"

namespace fs = std::filesystem;

namespace lsm::live
{
void LiveRunner::Parameters::loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section)
{
	requireKnownKeys(cfg, section, {"pipeline_config", "save_every_s", "sensor_timeout_s", "status_every_s"});
	LSM_LOAD_PARAM(pipeline_config);
	LSM_LOAD_PARAM(save_every_s);
	LSM_LOAD_PARAM(sensor_timeout_s);
	LSM_LOAD_PARAM(status_every_s);
	requireInRange(section, "save_every_s", save_every_s, 0, 1e6);
	requirePositive(section, "sensor_timeout_s", sensor_timeout_s);
	requireInRange(section, "status_every_s", status_every_s, 0, 1e6);
}

void LiveRunner::Parameters::saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const
{
	MRPT_SAVE_CONFIG_VAR_COMMENT(pipeline_config, "lsm-build .ini with the pipeline sections");
	MRPT_SAVE_CONFIG_VAR_COMMENT(save_every_s, "outputs written this often [s]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(sensor_timeout_s, "a silent sensor is reported after this [s]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(status_every_s, "status line period [s]");
}

namespace
{
mrpt::config::CConfigFileMemory mergeConfig(const std::string& ini_path, const std::vector<ConfigOverride>& overrides, std::string& pipeline_path)
{
	if (!fs::exists(ini_path)) throw std::runtime_error("config file '" + ini_path + "' does not exist");
	const mrpt::config::CConfigFileMemory live(readIniText(ini_path));
	std::string pipe = live.read_string("live", "pipeline_config", "");
	for (const auto& o : overrides)
		if (lowerAscii(o.section) == "live" && lowerAscii(o.key) == "pipeline_config") pipe = o.value;
	mrpt::config::CConfigFileMemory cfg;
	if (!pipe.empty())
	{
		pipeline_path = fs::path(pipe).is_absolute() ? pipe : (fs::path(ini_path).parent_path() / pipe).string();
		if (!fs::exists(pipeline_path)) throwConfigError("live", "pipeline_config", "file '" + pipeline_path + "' does not exist");
		cfg.setContent(readIniText(pipeline_path));
	}
	std::vector<std::string> sections, keys;
	live.getAllSections(sections);
	for (const auto& sec : sections)
	{
		live.getAllKeys(sec, keys);
		for (const auto& k : keys) cfg.write(sec, k, live.read_string(sec, k, ""));
	}
	applyConfigOverrides(cfg, overrides, "'" + ini_path + "'" + (pipeline_path.empty() ? std::string() : " or its pipeline_config '" + pipeline_path + "'"));
	return mrpt::config::CConfigFileMemory(cfg.getContent());  // re-parse: trims MRPT's padded keys
}
}  // namespace

LiveRunner::LiveRunner(const std::string& ini_path, const std::vector<ConfigOverride>& overrides) : impl_(std::make_unique<Impl>())
{
	std::string pipeline_path;
	cfg_ = mergeConfig(ini_path, overrides, pipeline_path);
	p_.loadFromConfigFile(cfg_, "live");
	// The runner paces frames itself (always the newest): no look-ahead queue in the map builder.
	cfg_.write("build", "lookahead_frames", 0);
	cfg_ = mrpt::config::CConfigFileMemory(cfg_.getContent());	// re-parse: trims MRPT's padded keys
	mb_ = std::make_unique<pipeline::MapBuilder>(cfg_);
	for (const auto& sec : sensorSections())
	{
		auto s = std::make_unique<Sensor>();
		s->stats.section = sec;
		s->stats.driver = cfg_.read_string(sec, "driver", "");
		s->drv = mrpt::hwdrivers::CGenericSensor::createSensorPtr(s->stats.driver);
		if (!s->drv) throwConfigError(sec, "driver", "unknown sensor driver '" + s->stats.driver + "' (a CGenericSensor class of mrpt::hwdrivers or lsm)");
		try
		{
			s->drv->loadConfig(cfg_, sec);
		}
		catch (const ConfigError&)
		{
			throw;
		}
		catch (const std::exception& e)
		{
			throwConfigError(sec, "driver", "driver " + s->stats.driver + " rejected its section: " + mrpt::exception_to_str(e));
		}
		s->rate_hz = cfg_.read_double(sec, "process_rate", 0);
		if (cfg_.read_string(sec, "grabber_type", "") == "rawlog") s->images_dir = RawlogWriter::imagesDirFor(cfg_.read_string(sec, "rawlog_file", ""));
		if (!(s->rate_hz > 0)) throwConfigError(sec, "process_rate", "must be > 0 [Hz] (how often the driver is polled)");
		impl_->sensors.push_back(std::move(s));
	}
	if (impl_->sensors.empty()) throw std::runtime_error("config '" + ini_path + "' defines no sensor (a section with a 'driver' key)");
}

LiveRunner::~LiveRunner()
{
	impl_->stop_sensors = true;
	for (auto& s : impl_->sensors)
		if (s->thread.joinable()) s->thread.join();
}

std::vector<std::string> LiveRunner::sensorSections() const
{
	std::vector<std::string> sections, out;
	cfg_.getAllSections(sections);
	for (const auto& s : sections)
		if (!cfg_.read_string(s, "driver", "").empty()) out.push_back(s);
	return out;
}
}  // namespace lsm::live
