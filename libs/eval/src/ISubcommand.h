#pragma once
/** @file ISubcommand.h  (private) One `lsm-eval` subcommand: its flags and its job. */
#include <mrpt/3rdparty/tclap/CmdLine.h>

#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace lsm::eval
{
class ISubcommand
{
   public:
	virtual ~ISubcommand() = default;
	/** Parses `args` (argv[0] = "lsm-eval <name>"); false after --help/--version (TCLAP prints the
	 * full usage, every flag, on std::cout).
	 * Throws std::runtime_error on a bad flag. */
	virtual bool parse(const std::vector<std::string>& args) = 0;
	/** Does the work; throws on error, naming the file. */
	virtual void run(std::ostream& out) = 0;
};

/** TCLAP output that throws instead of printing a parse failure, so main decides the exit code. */
class ThrowingTclapOutput : public TCLAP::StdOutput
{
   public:
	void failure(TCLAP::CmdLineInterface& c, TCLAP::ArgException& e) override
	{
		const std::string id = e.argId() == " " ? std::string() : " (" + e.argId() + ")";
		throw std::runtime_error(c.getProgramName() + ": " + e.error() + id + "; see '" + c.getProgramName() + " --help'");
	}
};

/** Runs TCLAP on `args`; false after --help/--version. */
inline bool parseTclap(TCLAP::CmdLine& cmd, const std::vector<std::string>& args)
{
	std::vector<const char*> argv;
	for (const std::string& a : args) argv.push_back(a.c_str());
	return cmd.parse(static_cast<int>(argv.size()), argv.data());
}

}  // namespace lsm::eval
