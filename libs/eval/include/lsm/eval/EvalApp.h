#pragma once
/** @file EvalApp.h
 * The `lsm-eval` application as a library class (the thin main only calls it):
 *
 *     lsm-eval <subcommand> [flags]        lsm-eval --help    lsm-eval <subcommand> --help
 *
 * Subcommands:
 * - `cells`: safety map(s) vs ground-truth map(s), per cell: the 2008 paper's Table II metrics
 *   (CellMetrics.h, PaperStyleMetrics.h), confusion matrices, pooled and per-sequence averages,
 *   optional JSON (CellReport.h).
 *   `lsm-eval cells --gt GTDIR --map MAPDIR [--gt GTDIR2 --map MAPDIR2 ...] [--name NAME ...]
 *   [--json out.json]`; the i-th --gt pairs with the i-th --map; --name (once per run, else the
 *   map folder's name) heads the run's column.
 * - `disparity`: disparity images vs Middlebury v2 / KITTI ground truth (DisparityEvaluation.h),
 *   from estimate files or from a registered matcher run on every scene:
 *   `lsm-eval disparity --middlebury DIR (--method NAME --config FILE | --estimate PATH) [--json F]`,
 *   `lsm-eval disparity --kitti-gt OCC [--kitti-gt-noc NOC] --estimate PATH`,
 *   `lsm-eval disparity --list-methods`.
 *
 * A subcommand is a private class (src/ISubcommand.h) listed in one table in EvalApp.cpp.
 * Not thread-safe; one instance per process.
 */
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace lsm::eval
{
class ISubcommand;

class EvalApp
{
   public:
	/** `out` receives the report (what was read, tables, where files were written). TCLAP's own
	 * --help text goes to std::cout. */
	explicit EvalApp(std::ostream& out);
	EvalApp();
	~EvalApp();

	/** Parses the command line (argv[1] = subcommand). Returns false when only help or the version
	 * was asked for and printed (exit 0). Throws std::runtime_error on a missing or unknown
	 * subcommand or a bad flag. */
	bool initialize(int argc, const char* const* argv);
	/** Runs the subcommand chosen in initialize(); throws on any error, naming the file. */
	void run();

	/** Names of the subcommands, in --help order. */
	static std::vector<std::string> subcommandNames();

   private:
	std::ostream& out_;
	std::unique_ptr<ISubcommand> cmd_;
};

}  // namespace lsm::eval
