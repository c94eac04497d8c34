#pragma once
/** @file MetricAverage.h  (private) Per-sequence average over the Field tables of the metric structs. */
#include <cmath>
#include <vector>

namespace lsm::eval::detail
{
/** Each field = mean over the runs where it is finite; NaN (the struct's default) if none. */
template <typename M>
M averageDefined(const std::vector<M>& runs)
{
	M avg;
	for (const auto& f : M::fields())
	{
		double sum = 0;
		int n = 0;
		for (const M& r : runs)
			if (std::isfinite(r.*(f.value)))
			{
				sum += r.*(f.value);
				++n;
			}
		if (n > 0) avg.*(f.value) = sum / n;
	}
	return avg;
}
}  // namespace lsm::eval::detail
