#include "lsm/live/CRawlogReplaySensor.h"

#include <mrpt/config/CConfigFileBase.h>
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/serialization/CArchive.h>

#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "lsm/core/Params.h"

IMPLEMENTS_GENERIC_SENSOR(CRawlogReplaySensor, lsm::live)

namespace lsm::live
{
struct CRawlogReplaySensor::Impl
{
	mrpt::io::CFileGZInputStream in;
	std::deque<mrpt::obs::CObservation::Ptr> frame;	 //!< observations of a sensory frame not yet handed out
};

CRawlogReplaySensor::CRawlogReplaySensor() : impl_(std::make_unique<Impl>()) { m_sensorLabel = "REPLAY"; }
CRawlogReplaySensor::~CRawlogReplaySensor() = default;

namespace
{
std::set<std::string> splitList(const std::string& s)
{
	std::set<std::string> out;
	std::stringstream in(s);
	for (std::string w; std::getline(in, w, ',');)
	{
		w.erase(0, w.find_first_not_of(" \t"));
		w.erase(w.find_last_not_of(" \t") + 1);
		if (w.rfind("mrpt::obs::", 0) == 0) w = w.substr(11);
		if (!w.empty()) out.insert(w);
	}
	return out;
}
}  // namespace

void CRawlogReplaySensor::loadConfig_sensorSpecific(const mrpt::config::CConfigFileBase& cfg, const std::string& section)
{
	section_ = section;
	std::string observation_class = "CObservation2DRangeScan", label_filter;
	loadValue(cfg, section, "rawlog_file", rawlog_file_);
	loadValue(cfg, section, "observation_class", observation_class);
	loadValue(cfg, section, "label_filter", label_filter);
	loadValue(cfg, section, "speed", speed_);
	loadValue(cfg, section, "stop_after_s", stop_after_s_);
	if (rawlog_file_.empty()) throwConfigError(section, "rawlog_file", "is required");
	requirePositive(section, "speed", speed_);
	classes_ = splitList(observation_class);
	labels_ = splitList(label_filter);
	if (classes_.empty()) throwConfigError(section, "observation_class", "must name at least one class");
}

void CRawlogReplaySensor::initialize()
{
	if (!std::filesystem::exists(rawlog_file_) || !impl_->in.open(rawlog_file_))
	{
		m_state = ssError;
		throw std::runtime_error("sensor [" + section_ + "]: cannot open rawlog_file '" + rawlog_file_ + "'");
	}
	// The replay clock's origin: the first timestamp of the file, whatever its class.
	auto arch = mrpt::serialization::archiveFrom(impl_->in);
	bool have_t0 = false;
	while (!have_t0)
	{
		mrpt::serialization::CSerializable::Ptr o;
		try
		{
			o = arch.ReadObject();
		}
		catch (const std::exception&)
		{
			break;
		}
		if (auto ob = std::dynamic_pointer_cast<mrpt::obs::CObservation>(o))
			t0_ = mrpt::Clock::toDouble(ob->timestamp), have_t0 = true;
		else if (auto sf = std::dynamic_pointer_cast<mrpt::obs::CSensoryFrame>(o); sf && sf->size())
			t0_ = mrpt::Clock::toDouble((*sf->begin())->timestamp), have_t0 = true;
	}
	impl_->in.close();
	impl_->in.open(rawlog_file_);
	if (!have_t0) throw std::runtime_error("sensor [" + section_ + "]: rawlog_file '" + rawlog_file_ + "' holds no observations");
	m_state = ssWorking;
}

bool CRawlogReplaySensor::readNext()
{
	auto arch = mrpt::serialization::archiveFrom(impl_->in);
	while (true)
	{
		mrpt::obs::CObservation::Ptr ob;
		if (!impl_->frame.empty())
		{
			ob = impl_->frame.front();
			impl_->frame.pop_front();
		}
		else
		{
			mrpt::serialization::CSerializable::Ptr o;
			try
			{
				o = arch.ReadObject();
			}
			catch (const std::exception&)
			{
				return false;  // end of file (or a truncated one: what was there was replayed)
			}
			if (auto sf = std::dynamic_pointer_cast<mrpt::obs::CSensoryFrame>(o))
				for (const auto& x : *sf) impl_->frame.push_back(x);
			ob = std::dynamic_pointer_cast<mrpt::obs::CObservation>(o);
			if (!ob) continue;
		}
		const std::string cls = ob->GetRuntimeClass()->className;
		if (!classes_.count(cls.substr(cls.rfind(':') == std::string::npos ? 0 : cls.rfind(':') + 1))) continue;
		if (!labels_.empty() && !labels_.count(ob->sensorLabel)) continue;
		if (stop_after_s_ >= 0 && mrpt::Clock::toDouble(ob->timestamp) - t0_ > stop_after_s_)
		{
			silent_ = true;	 // stays "connected", sends nothing more
			return false;
		}
		queue_.push_back(ob);
		return true;
	}
}

void CRawlogReplaySensor::doProcess()
{
	if (finished_ || silent_) return;
	const auto now = std::chrono::steady_clock::now();
	if (!started_) wall0_ = now, started_ = true;
	const double replay_t = t0_ + std::chrono::duration<double>(now - wall0_).count() * speed_;
	while (true)
	{
		if (queue_.empty() && !readNext())
		{
			finished_ = !silent_;
			return;
		}
		if (mrpt::Clock::toDouble(queue_.front()->timestamp) > replay_t) return;
		appendObservation(queue_.front());
		queue_.pop_front();
		++delivered_;
	}
}

}  // namespace lsm::live
