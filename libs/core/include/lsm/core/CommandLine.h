#pragma once
/** @file Command-line helpers shared by the apps (no MRPT headers: the TCLAP type is a template
 * parameter). */
#include <cstring>
#include <ostream>
#include <string>

namespace lsm
{
/** Exit status after MRPT's TCLAP `CmdLine::parse` returned false. MRPT's TCLAP returns false both
 * when it handled --help / --version (usage printed: success, 0) and when the arguments were wrong
 * (its error printed: failure, 1); either way the app must stop there instead of running with
 * empty values. On failure the required arguments that were not given are named on `err` (TCLAP
 * only says "One or more required arguments missing!"). */
template <class CmdLine>
int exitStatusAfterParse(CmdLine& cmd, int argc, char** argv, std::ostream& err)
{
	for (int i = 1; i < argc; ++i)
	{
		const char* a = argv[i];
		if (!std::strcmp(a, "--")) break;
		if (!std::strcmp(a, "-h") || !std::strcmp(a, "--help") || !std::strcmp(a, "--version")) return 0;
	}
	// TCLAP stops at the first bad argument, so arguments after it are not "set" either: only those
	// absent from the command line are missing.
	auto given = [&](const std::string& flag, const std::string& name) {
		for (int i = 1; i < argc; ++i)
		{
			const std::string a = argv[i];
			if ((!flag.empty() && a == "-" + flag) || a == "--" + name || a.rfind("--" + name + "=", 0) == 0) return true;
		}
		return false;
	};
	std::string missing;
	for (const auto* arg : cmd.getArgList())
		if (arg->isRequired() && !arg->isSet() && !given(arg->getFlag(), arg->getName())) missing += (missing.empty() ? "--" : ", --") + arg->getName();
	if (!missing.empty()) err << "missing required argument(s): " << missing << "\n";
	return 1;
}
}  // namespace lsm
