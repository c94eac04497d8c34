// LiveRunner::run(): the processing thread (merge in time order, newest stereo frame only,
// stall reports, periodic saving, recording).
#include <cmath>
#include <exception>
#include <iomanip>
#include <map>
#include <ostream>
#include <sstream>

#include "LiveRunnerImpl.h"
#include "lsm/core/FileUtils.h"

namespace lsm::live
{
namespace
{
std::string formatSeconds(double s)
{
	std::ostringstream o;
	o << s;	 // 10, not 10.000000
	return o.str();
}
}  // namespace

namespace
{
double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/** The processing thread's state during one run(). */
struct Merger
{
	pipeline::MapBuilder& mb;
	std::vector<std::unique_ptr<Sensor>>& sensors;
	LiveStats& st;
	std::multimap<double, mrpt::obs::CObservation::Ptr> ordered;  //!< non-stereo, waiting for release
	mrpt::obs::CObservationStereoImages::Ptr stereo;  //!< the newest stereo frame not yet handed over
	mrpt::obs::CObservationStereoImages::Ptr current;  //!< the one the pipeline works on
	size_t accepted = 0;  //!< stereo frames handed over that the pipeline takes ([build] label and range)

	bool pipelineIdle() const { return static_cast<int>(accepted) <= mb.framesProcessed() + mb.framesWithoutPose(); }

	void deliverStereo(double limit, bool force)
	{
		if (!stereo || mrpt::Clock::toDouble(stereo->timestamp) > limit || (!force && !pipelineIdle())) return;
		const auto& p = mb.parameters();
		const int idx = mb.stereoFramesSeen();
		const bool label_ok = p.stereo_label.empty() || p.stereo_label == stereo->sensorLabel;
		if (label_ok && idx >= p.first_frame && (p.last_frame < 0 || idx < p.last_frame)) ++accepted;
		current = stereo;
		stereo.reset();
		++st.stereo_delivered;
		mb.process(current);
	}
	/** Releases every non-stereo observation up to `t_safe`, the stereo frame at its place. */
	void release(double t_safe, bool force)
	{
		while (!ordered.empty() && ordered.begin()->first <= t_safe)
		{
			deliverStereo(ordered.begin()->first, force);
			auto o = ordered.begin()->second;
			ordered.erase(ordered.begin());
			++st.other_delivered;
			mb.process(o);
		}
		deliverStereo(t_safe, force);
	}
	/** The newest time every sensor that sends non-stereo data and is not silent has reached. */
	double safeTime() const
	{
		double t = std::numeric_limits<double>::infinity();
		for (const auto& s : sensors)
		{
			if (s->stats.stalled || s->ended || s->sends_stereo) continue;
			if (s->sends_other || s->stats.received == 0) t = std::min(t, s->last_t);
		}
		return t;
	}
};
}  // namespace

LiveStats LiveRunner::run(const std::atomic<bool>& stop, double duration_s)
{
	LiveStats st;
	const auto wall0 = Clock::now();
	for (auto& s : impl_->sensors)
	{
		try
		{
			s->drv->initialize();
		}
		catch (const std::exception& e)
		{
			throw std::runtime_error("sensor [" + s->stats.section + "] (" + s->stats.driver + "): initialize() failed: " + mrpt::exception_to_str(e));
		}
		s->last_wall = Clock::now();
	}
	if (!out_dir_.empty()) ensureWritableDirectory(out_dir_);
	std::unique_ptr<LiveRecorder> rec;
	if (!record_path_.empty()) rec = std::make_unique<LiveRecorder>(record_path_);
	Merger m{*mb_, impl_->sensors, st, {}, nullptr, nullptr};
	mb_->setFrameCallback([&](int frame, double t, const mrpt::poses::CPose3D& T_map_robot) {
		if (extra_cb_) extra_cb_(frame, t, T_map_robot);
		if (view_ && m.current) view_(*mb_, *m.current, T_map_robot);
	});
	impl_->stop_sensors = false;
	for (size_t i = 0; i < impl_->sensors.size(); ++i) impl_->sensors[i]->thread = std::thread([this, i] { impl_->grab(i); });
	if (out_) *out_ << "lsm-live: " << impl_->sensors.size() << " sensors started" << (out_dir_.empty() ? "" : "; outputs every " + formatSeconds(p_.save_every_s) + " s into " + out_dir_) << std::endl;

	auto last_save = Clock::now(), last_status = Clock::now();
	auto pull = [&] {
		std::vector<std::pair<size_t, mrpt::obs::CObservation::Ptr>> in;
		{
			std::lock_guard<std::mutex> lk(impl_->inbox_mtx);
			in.swap(impl_->inbox);
		}
		for (auto& [i, o] : in)
		{
			Sensor& s = *impl_->sensors[i];
			++s.stats.received;
			s.last_wall = Clock::now();
			if (s.stats.stalled && out_) *out_ << "lsm-live: sensor [" << s.stats.section << "] is sending again" << std::endl;
			s.stats.stalled = false;
			if (rec) rec->push(o);
			if (auto so = std::dynamic_pointer_cast<mrpt::obs::CObservationStereoImages>(o))
			{
				s.sends_stereo = true;
				++st.stereo_received;
				if (m.stereo) ++st.stereo_skipped;
				m.stereo = so;
				continue;
			}
			s.sends_other = true;
			const double t = mrpt::Clock::toDouble(o->timestamp);
			s.last_t = std::max(s.last_t, t);
			m.ordered.emplace(t, o);
		}
		return !in.empty();
	};
	auto allEnded = [&] {
		for (const auto& s : impl_->sensors)
			if (!s->ended) return false;
		return true;
	};
	while (!stop && !(duration_s > 0 && secondsSince(wall0) >= duration_s))
	{
		const bool ended = allEnded();
		const bool got = pull();
		for (auto& s : impl_->sensors)
			if (!s->stats.stalled && !s->ended && secondsSince(s->last_wall) > p_.sensor_timeout_s)
			{
				s->stats.stalled = true;
				++s->stats.stalls;
				if (err_) *err_ << "lsm-live: WARNING: sensor [" << s->stats.section << "] sent nothing for " << p_.sensor_timeout_s << " s; the map keeps its state" << std::endl;
			}
		m.release(m.safeTime(), false);
		if (p_.save_every_s > 0 && !out_dir_.empty() && secondsSince(last_save) >= p_.save_every_s)
		{
			mb_->writeOutputs(out_dir_);
			++st.saves;
			last_save = Clock::now();
		}
		if (p_.status_every_s > 0 && out_ && secondsSince(last_status) >= p_.status_every_s)
		{
			*out_ << "  " << std::fixed << std::setprecision(1) << secondsSince(wall0) << " s: " << mb_->framesProcessed() << " frames processed, "
				  << st.stereo_skipped << " skipped, " << mb_->framesProcessed() / std::max(secondsSince(wall0), 1e-9) << " frames/s" << std::defaultfloat << std::setprecision(6) << std::endl;
			last_status = Clock::now();
		}
		if (ended && !got) break;
		if (!got) std::this_thread::sleep_for(std::chrono::milliseconds(2));
	}
	impl_->stop_sensors = true;
	for (auto& s : impl_->sensors)
		if (s->thread.joinable()) s->thread.join();
	pull();
	m.release(std::numeric_limits<double>::infinity(), true);
	// finish() decides the pose-source fallbacks of a short run (an error without laser, odometry
	// and trajectory file): the outputs, the recording and the summary come first.
	std::exception_ptr finish_error;
	try
	{
		mb_->finish();
	}
	catch (...)
	{
		finish_error = std::current_exception();
	}
	st.frames_processed = mb_->framesProcessed();
	st.wall_s = secondsSince(wall0);
	for (const auto& s : impl_->sensors) st.sensors.push_back(s->stats);
	if (!out_dir_.empty())
	{
		mb_->writeOutputs(out_dir_);
		++st.saves;
	}
	if (rec) rec->close();
	if (out_)
	{
		*out_ << "lsm-live: " << std::fixed << std::setprecision(1) << st.wall_s << std::defaultfloat << std::setprecision(6) << " s, " << st.stereo_received << " stereo frames received, " << st.frames_processed << " processed, "
			  << st.stereo_skipped << " skipped (the pipeline was busy)\n";
		for (const auto& s : st.sensors)
			*out_ << "  sensor [" << s.section << "] " << s.driver << ": " << s.received << " observations" << (s.stalls ? ", went silent " + std::to_string(s.stalls) + "x" : "")
				  << (s.error.empty() ? "" : ", ended: " + s.error) << "\n";
		if (!out_dir_.empty()) *out_ << "lsm-live: outputs in " << out_dir_ << " (safety_map.png, labels.png, scene.3Dscene, trajectory.tum)\n";
		if (rec) *out_ << "lsm-live: recorded " << rec->written() << " observations to " << record_path_ << "\n";
	}
	if (finish_error) std::rethrow_exception(finish_error);
	return st;
}

}  // namespace lsm::live
