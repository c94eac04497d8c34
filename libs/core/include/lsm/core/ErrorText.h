#pragma once
/** @file The text an app prints for an exception that stopped it. */
#include <mrpt/core/exceptions.h>

#include <exception>
#include <string>

namespace lsm
{
/** mrpt::exception_to_str(e) without the "==== non-MRPT exception ====" banner MRPT puts before
 * every plain std::exception: lsm's own errors are one sentence naming the file, key or frame.
 * MRPT's own exceptions keep their call stack. */
inline std::string errorText(const std::exception& e)
{
	std::string s = mrpt::exception_to_str(e);
	const std::string banner = "==== non-MRPT exception ====";
	if (const auto p = s.find(banner); p != std::string::npos)
	{
		auto end = p + banner.size();
		while (end < s.size() && (s[end] == '\n' || s[end] == ' ')) ++end;
		s.erase(p, end - p);
	}
	while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
	return s;
}
}  // namespace lsm
