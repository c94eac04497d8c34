// lsm-eval cells: maps on disk, EvalApp in process, and the built binary end to end.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <nlohmann/json.hpp>
#include <sstream>

#include "EvalTestMaps.h"
#include "lsm/core/FileUtils.h"
#include "lsm/eval/CellEvaluation.h"
#include "lsm/eval/CellMetrics.h"
#include "lsm/eval/EvalApp.h"

namespace lsm::eval
{
namespace
{
using test::handPrediction;
using test::handTruth;
using test::makeMap;
constexpr double kTol = 1e-9;

struct RunResult
{
	int exit_code = -1;
	std::string output;	 // stdout and stderr
};
}  // namespace

class EvalAppFiles : public test::TempDirTest
{
   protected:
	/** Runs the built lsm-eval binary with `args` (shell words), capturing its output. */
	RunResult runBinary(const std::string& args) const
	{
		const std::string log = path("lsm-eval.log");
		const std::string cmd = std::string("'") + LSM_EVAL_BIN + "' " + args + " > '" + log + "' 2>&1";
		const int status = std::system(cmd.c_str());
		RunResult r;
		r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
		r.output = readTextFile(log);
		return r;
	}
	void writeHandMaps()
	{
		writeSafetyMap(path("gt"), handTruth());
		writeSafetyMap(path("cs"), handPrediction());
		// Second sequence: truth all GROUND, prediction shifted west by one cell (so the truth's
		// east column is outside it) and all GROUND.
		writeSafetyMap(path("gt2"), makeMap({"11", "11"}, 0.05, 0.0, 0.0));
		writeSafetyMap(path("flat"), makeMap({"11", "11"}, 0.05, -0.05, 0.0));
	}
};

TEST_F(EvalAppFiles, WrittenMapsReadBackGiveTheSameNumbers)
{
	writeHandMaps();
	const SafetyMapData gt = readSafetyMap(path("gt"));
	ASSERT_FALSE(gt.visible.empty());
	const CellEvaluation fromFiles = evaluateCells(readSafetyMap(path("cs")), gt);
	const CellEvaluation inMemory = evaluateCells(handPrediction(), handTruth());
	EXPECT_EQ(fromFiles.confusion.matrix(), inMemory.confusion.matrix());
	EXPECT_EQ(fromFiles.skipped_not_visible, 2u);
	EXPECT_NEAR(CellMetrics::fromConfusion(fromFiles.confusion).pr_pct, 300.0 / 7.0, kTol);
}

TEST_F(EvalAppFiles, InProcessRunPrintsTableAndWritesJson)
{
	writeHandMaps();
	std::ostringstream out;
	EvalApp app(out);
	const std::string gt = path("gt"), cs = path("cs"), json = path("out/m.json");
	const char* argv[] = {"lsm-eval", "cells", "--gt", gt.c_str(), "--map", cs.c_str(), "--json", json.c_str()};
	ASSERT_TRUE(app.initialize(8, argv));
	app.run();
	const std::string o = out.str();
	EXPECT_NE(o.find("run 'cs'"), std::string::npos) << o;
	EXPECT_NE(o.find("scored 12 cells"), std::string::npos) << o;
	EXPECT_NE(o.find("wrote JSON: " + json), std::string::npos) << o;
	const nlohmann::json j = nlohmann::json::parse(readTextFile(json));
	EXPECT_EQ(j["runs"][0].at("name"), "cs");
}

TEST(EvalApp, CommandLineErrors)
{
	std::ostringstream out;
	EvalApp app(out);
	const char* none[] = {"lsm-eval"};
	EXPECT_THROW(app.initialize(1, none), std::runtime_error);
	const char* unknown[] = {"lsm-eval", "frobnicate"};
	try
	{
		app.initialize(2, unknown);
		FAIL() << "expected an exception";
	}
	catch (const std::runtime_error& e)
	{
		EXPECT_NE(std::string(e.what()).find("unknown subcommand 'frobnicate'"), std::string::npos) << e.what();
		EXPECT_NE(std::string(e.what()).find("cells"), std::string::npos) << e.what();
	}
	const char* mismatch[] = {"lsm-eval", "cells", "--gt", "a", "--gt", "b", "--map", "m"};
	EXPECT_THROW(app.initialize(8, mismatch), std::runtime_error);
	const char* names[] = {"lsm-eval", "cells", "--gt", "a", "--map", "m", "--name", "x", "--name", "y"};
	EXPECT_THROW(app.initialize(10, names), std::runtime_error);
	const char* badFlag[] = {"lsm-eval", "cells", "--gt", "a", "--map", "m", "--bogus"};
	EXPECT_THROW(app.initialize(7, badFlag), std::runtime_error);
	const char* missing[] = {"lsm-eval", "cells", "--gt", "a"};
	EXPECT_THROW(app.initialize(4, missing), std::runtime_error);
	EXPECT_EQ(EvalApp::subcommandNames(), (std::vector<std::string>{"cells", "disparity", "figure"}));
}

TEST_F(EvalAppFiles, BinaryEndToEndTwoSequences)
{
	writeHandMaps();
	const RunResult r = runBinary("cells --gt " + path("gt") + " --map " + path("cs") + " --gt " + path("gt2") + " --map " +
								  path("flat") + " --name CS --name FLAT --json " + path("metrics.json"));
	ASSERT_EQ(r.exit_code, 0) << r.output;
	EXPECT_NE(r.output.find("wrote JSON: " + path("metrics.json")), std::string::npos) << r.output;
	EXPECT_NE(r.output.find("Coverage"), std::string::npos) << r.output;

	const nlohmann::json j = nlohmann::json::parse(readTextFile(path("metrics.json")));
	ASSERT_EQ(j.at("runs").size(), 2u);
	const auto& cs = j["runs"][0];
	EXPECT_EQ(cs.at("name"), "CS");
	EXPECT_NEAR(cs["metrics"].at("tp_pct").get<double>(), 75.0, kTol);
	EXPECT_NEAR(cs["metrics"].at("fp_pct").get<double>(), 50.0, kTol);
	EXPECT_NEAR(cs["paper_style"].at("tp_pct").get<double>(), 50.0, kTol);
	// FLAT: 4 GROUND truth cells; the east column (2 cells) is outside the prediction ->
	// UNKNOWN -> FP. TN 50, FP 50, PR 0/2 = 0, TP undefined, coverage 50.
	const auto& flat = j["runs"][1];
	EXPECT_EQ(flat["counts"].at("outside_map"), 2);
	EXPECT_NEAR(flat["metrics"].at("tn_pct").get<double>(), 50.0, kTol);
	EXPECT_NEAR(flat["metrics"].at("pr_pct").get<double>(), 0.0, kTol);
	EXPECT_TRUE(flat["metrics"].at("tp_pct").is_null());
	EXPECT_NEAR(flat["metrics"].at("coverage_pct").get<double>(), 50.0, kTol);
	// Pooled: safe 12 = tn 4 + 2, fp 4 + 2 -> TN 50; PR 3 / (3 + 6) = 33.333.
	EXPECT_NEAR(j["pooled"]["metrics"].at("tn_pct").get<double>(), 50.0, kTol);
	EXPECT_NEAR(j["pooled"]["metrics"].at("pr_pct").get<double>(), 100.0 / 3.0, kTol);
	// Average: PR (42.857 + 0) / 2; TP only defined in CS -> 75.
	EXPECT_NEAR(j["average"]["metrics"].at("pr_pct").get<double>(), 150.0 / 7.0, kTol);
	EXPECT_NEAR(j["average"]["metrics"].at("tp_pct").get<double>(), 75.0, kTol);
}

TEST_F(EvalAppFiles, BinaryHelpListsEveryFlag)
{
	const RunResult r = runBinary("--help");
	ASSERT_EQ(r.exit_code, 0) << r.output;
	for (const char* flag : {"cells", "--gt", "--map", "--name", "--json", "--help"})
		EXPECT_NE(r.output.find(flag), std::string::npos) << flag << "\n" << r.output;
	EXPECT_EQ(runBinary("cells --help").exit_code, 0);
}

TEST_F(EvalAppFiles, BinaryMissingMapFolderNamesIt)
{
	writeHandMaps();
	const std::string missing = path("no_such_map");
	const RunResult r = runBinary("cells --gt " + path("gt") + " --map " + missing);
	EXPECT_NE(r.exit_code, 0) << r.output;
	EXPECT_NE(r.output.find(missing), std::string::npos) << r.output;
}

TEST_F(EvalAppFiles, BinaryBadLabelValueNamesTheFile)
{
	writeHandMaps();
	SafetyMapData bad = handPrediction();
	bad.labels[bad.geom.linear(2, 1)] = 7;	// not a label code
	writeSafetyMap(path("bad"), bad);
	const RunResult r = runBinary("cells --gt " + path("gt") + " --map " + path("bad") + " --json " + path("m.json"));
	EXPECT_NE(r.exit_code, 0) << r.output;
	EXPECT_NE(r.output.find(path("bad") + "/labels.png"), std::string::npos) << r.output;
	EXPECT_NE(r.output.find("7"), std::string::npos) << r.output;
	EXPECT_FALSE(std::filesystem::exists(path("m.json")));	// nothing half-written
}

TEST_F(EvalAppFiles, BinaryArgumentErrorsExitNonZero)
{
	EXPECT_NE(runBinary("").exit_code, 0);
	EXPECT_NE(runBinary("frobnicate").exit_code, 0);
	const RunResult r = runBinary("cells --gt a --gt b --map m");
	EXPECT_NE(r.exit_code, 0);
	EXPECT_NE(r.output.find("2 --gt"), std::string::npos) << r.output;
}

}  // namespace lsm::eval
