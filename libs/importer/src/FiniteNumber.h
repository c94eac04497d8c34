#pragma once
// Private to libs/importer: one word of a calibration or pose file as a number.
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

namespace lsm::importer::detail
{
/** The whole word `w` as a finite double; nullopt for anything else ("1.5x", "nan", "inf", ""). */
inline std::optional<double> finiteNumber(const std::string& w)
{
	size_t used = 0;
	double d = NAN;
	try
	{
		d = std::stod(w, &used);
	}
	catch (const std::exception&)
	{
		return std::nullopt;
	}
	if (used != w.size() || !std::isfinite(d)) return std::nullopt;
	return d;
}
}  // namespace lsm::importer::detail
