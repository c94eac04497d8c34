#include "lsm/pipeline/StageTimer.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace lsm::pipeline
{
StageStats StageTimer::stats(const std::string& stage) const
{
	StageStats s;
	const auto it = samples_.find(stage);
	if (it == samples_.end() || it->second.empty()) return s;
	std::vector<double> v = it->second;
	std::sort(v.begin(), v.end());
	s.count = v.size();
	s.median_ms = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
	s.p95_ms = v[std::min(v.size() - 1, static_cast<size_t>(std::ceil(0.95 * v.size())) - 1)];
	s.mean_ms = std::accumulate(v.begin(), v.end(), 0.0) / v.size();
	s.max_ms = v.back();
	return s;
}

std::vector<std::string> StageTimer::stages() const
{
	std::vector<std::string> out;
	for (const auto& kv : samples_) out.push_back(kv.first);
	return out;
}
}  // namespace lsm::pipeline
