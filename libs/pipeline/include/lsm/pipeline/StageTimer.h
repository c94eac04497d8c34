#pragma once
/** @file StageTimer.h  Per-stage wall-clock timings of a pipeline run: median, p95, mean, count. */
#include <chrono>
#include <map>
#include <string>
#include <vector>

namespace lsm::pipeline
{
struct StageStats
{
	size_t count = 0;
	double median_ms = 0, p95_ms = 0, mean_ms = 0, max_ms = 0;
};

class StageTimer
{
   public:
	void add(const std::string& stage, double ms) { samples_[stage].push_back(ms); }
	/** Statistics of one stage (zeros if it never ran). p95 = the nearest-rank 95th percentile. */
	StageStats stats(const std::string& stage) const;
	std::vector<std::string> stages() const;

	/** Times the scope it lives in into `stage`. */
	class Scope
	{
	   public:
		Scope(StageTimer& t, std::string stage) : t_(t), stage_(std::move(stage)), t0_(std::chrono::steady_clock::now()) {}
		~Scope() { t_.add(stage_, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0_).count()); }

	   private:
		StageTimer& t_;
		std::string stage_;
		std::chrono::steady_clock::time_point t0_;
	};

   private:
	std::map<std::string, std::vector<double>> samples_;
};

}  // namespace lsm::pipeline
