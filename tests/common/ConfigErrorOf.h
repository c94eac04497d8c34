#pragma once
/** @file ConfigErrorOf.h  Test helpers for configuration errors (tests/core, tests/stereo). */
#include <string>

#include "lsm/core/Params.h"

namespace lsm::test
{
/** The message of the lsm::ConfigError `fn` throws ("" if it throws none). */
template <typename F>
std::string configErrorOf(F&& fn)
{
	try
	{
		fn();
	}
	catch (const ConfigError& e)
	{
		return e.what();
	}
	return "";
}

inline bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
}  // namespace lsm::test
