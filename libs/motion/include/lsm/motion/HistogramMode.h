#pragma once
/** @file HistogramMode.h
 * Step 7 of Algorithm 1: "histogram the vectors and pick the bin with maximum count".
 */
#include <optional>
#include <vector>

namespace lsm::motion
{
/** Mode of `values` by histogram: bins of `bin_width` aligned to multiples of bin_width (bin k
 * holds [k w, (k + 1) w)); the bin with the largest count wins (ties: the bin nearest the median
 * of the values, then the lower one), and the result is the mean of the values in that bin, so a
 * sub-bin estimate survives. nullopt for no values; throws std::invalid_argument for
 * bin_width <= 0. Non-finite values are ignored. */
std::optional<double> histogramMode(const std::vector<double>& values, double bin_width);

}  // namespace lsm::motion
