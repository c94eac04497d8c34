#include "lsm/eval/EvalApp.h"

#include <functional>
#include <iostream>
#include <stdexcept>

#include "CellsCommand.h"
#include "DisparityCommand.h"
#include "FigureCommand.h"

namespace lsm::eval
{
namespace
{
/** The subcommand table: adding one (e.g. `disparity`) is one class and one line here. */
struct SubcommandEntry
{
	const char* name;
	const char* summary;
	std::function<std::unique_ptr<ISubcommand>()> make;
};

const std::vector<SubcommandEntry>& subcommands()
{
	static const std::vector<SubcommandEntry> table = {
		{"cells", "safety map(s) vs ground-truth map(s), per cell: the 2008 paper's Table II, confusion matrices, JSON",
		 [] { return std::make_unique<CellsCommand>(); }},
		{"disparity", "disparity images vs Middlebury / KITTI ground truth (bad pixels, D1), from files or a matcher run here",
		 [] { return std::make_unique<DisparityCommand>(); }},
		{"figure", "ground truth beside safety maps in one PNG, the 2008 paper's Fig. 5 style (path, numbered drop-offs)",
		 [] { return std::make_unique<FigureCommand>(); }},
	};
	return table;
}

std::string overview()
{
	std::string s =
		"lsm-eval " LSM_VERSION ": evaluates lsm outputs against ground truth.\n"
		"Usage: lsm-eval <subcommand> [flags]     (lsm-eval <subcommand> --help: that subcommand's flags)\n"
		"Subcommands:\n";
	for (const auto& e : subcommands()) s += std::string("  ") + e.name + "    " + e.summary + "\n";
	return s;
}

std::string namesList()
{
	std::string s;
	for (const auto& e : subcommands()) s += (s.empty() ? "" : ", ") + std::string(e.name);
	return s;
}
}  // namespace

EvalApp::EvalApp(std::ostream& out) : out_(out) {}
EvalApp::EvalApp() : out_(std::cout) {}
EvalApp::~EvalApp() = default;

std::vector<std::string> EvalApp::subcommandNames()
{
	std::vector<std::string> names;
	for (const auto& e : subcommands()) names.emplace_back(e.name);
	return names;
}

bool EvalApp::initialize(int argc, const char* const* argv)
{
	cmd_.reset();
	if (argc < 2) throw std::runtime_error("no subcommand given (one of: " + namesList() + ")\n" + overview());
	const std::string sub = argv[1];
	if (sub == "--help" || sub == "-h")
	{
		out_ << overview() << std::flush;
		for (const auto& e : subcommands())
		{
			std::cout << "\n=== lsm-eval " << e.name << " ===\n";
			auto c = e.make();
			c->parse({std::string("lsm-eval ") + e.name, "--help"});
		}
		return false;
	}
	if (sub == "--version")
	{
		out_ << "lsm-eval " LSM_VERSION "\n";
		return false;
	}
	for (const auto& e : subcommands())
		if (sub == e.name)
		{
			std::vector<std::string> args{std::string("lsm-eval ") + e.name};
			for (int i = 2; i < argc; ++i) args.emplace_back(argv[i]);
			cmd_ = e.make();
			return cmd_->parse(args);
		}
	throw std::runtime_error("unknown subcommand '" + sub + "' (expected one of: " + namesList() +
							 "; see 'lsm-eval --help')");
}

void EvalApp::run()
{
	if (!cmd_) throw std::logic_error("EvalApp::run() called without a successful initialize()");
	cmd_->run(out_);
}

}  // namespace lsm::eval
