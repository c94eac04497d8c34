#include "lsm/motion/HistogramMode.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace lsm::motion
{
std::optional<double> histogramMode(const std::vector<double>& values, double bin_width)
{
	if (!(bin_width > 0)) throw std::invalid_argument("histogramMode: bin_width must be > 0");
	std::vector<double> v;
	v.reserve(values.size());
	for (double x : values)
		if (std::isfinite(x)) v.push_back(x);
	if (v.empty()) return std::nullopt;
	std::map<long, std::pair<int, double>> bins;  // bin -> (count, sum)
	for (double x : v)
	{
		auto& b = bins[static_cast<long>(std::floor(x / bin_width))];
		++b.first, b.second += x;
	}
	std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
	const double median = v[v.size() / 2];
	long best = 0;
	int best_count = -1;
	double best_gap = 0;
	for (const auto& [k, b] : bins)
	{
		const double gap = std::abs((k + 0.5) * bin_width - median);
		if (b.first > best_count || (b.first == best_count && gap < best_gap)) best = k, best_count = b.first, best_gap = gap;
	}
	const auto& b = bins.at(best);
	return b.second / b.first;
}
}  // namespace lsm::motion
