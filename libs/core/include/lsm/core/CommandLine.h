#pragma once
/** @file Command-line parsing shared by the apps (MRPT's bundled TCLAP). */
#include <mrpt/3rdparty/tclap/CmdLine.h>

#include <ostream>
#include <string>

namespace lsm
{
namespace detail
{
/** TCLAP's standard output that remembers whether parsing failed. */
class RecordingOutput : public TCLAP::StdOutput
{
   public:
	void failure(TCLAP::CmdLineInterface& c, TCLAP::ArgException& e) override
	{
		failed = true;
		TCLAP::StdOutput::failure(c, e);
	}
	bool failed = false;
};
}  // namespace detail

/** Parses the command line. Returns -1 when the app should run, else its exit status: MRPT's TCLAP
 * returns false from parse() both after --help / --version (usage printed: 0) and after a usage
 * error (message printed: 1), and an app that ignored it ran on with empty values. After a usage
 * error the required arguments that are absent from the command line are named on `err` (TCLAP
 * only says "One or more required arguments missing!"; it stops at the first bad argument, so
 * arguments after it are not "set" either). */
inline int parseCommandLine(TCLAP::CmdLine& cmd, int argc, char** argv, std::ostream& err)
{
	static detail::RecordingOutput output;	// TCLAP keeps a pointer; the parse is over on return
	output.failed = false;
	cmd.setOutput(&output);
	if (cmd.parse(argc, argv)) return -1;
	if (!output.failed) return 0;  // --help or --version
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
