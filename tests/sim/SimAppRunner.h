#pragma once
/** @file SimAppRunner.h  Runs the built lsm-sim binary (path from the LSM_SIM_BIN compile definition). */
#include <sys/wait.h>

#include <cstdlib>
#include <string>

#include "SimTestScenes.h"
#include "lsm/core/FileUtils.h"

namespace lsm::sim::test
{
struct RunResult
{
	int exit_code = -1;
	std::string output;	 //!< stdout and stderr
};

class SimAppTest : public SceneFileTest
{
   protected:
	/** Runs a shell command line, capturing its output. */
	RunResult runCommand(const std::string& cmd_line) const
	{
		const std::string log = path("cmd.log");
		const int status = std::system((cmd_line + " > '" + log + "' 2>&1").c_str());
		RunResult r;
		r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
		r.output = readTextFile(log);
		return r;
	}
	/** Runs lsm-sim with `args` (shell words). */
	RunResult runSim(const std::string& args) const { return runCommand(std::string("'") + LSM_SIM_BIN + "' " + args); }
	/** Runs lsm-sim quietly on scene text `scene` (written to `file`) into `out`. */
	RunResult runScene(const std::string& scene, const std::string& out, const std::string& extra_args = "--frames 5",
					   const std::string& file = "scene.yaml") const
	{
		return runSim("--quiet --scene '" + writeText(file, scene) + "' --out '" + out + "' " + extra_args);
	}
};

}  // namespace lsm::sim::test
