#pragma once
/** @file SimTestScenes.h  Scene files as YAML strings, and the shipped parameters, for tests/sim. */
#include <string>

#include "TempDirTest.h"
#include "lsm/sim/Scene.h"
#include "lsm/sim/Simulator.h"

namespace lsm::sim::test
{
/** config/sim.ini, the parameters every shipped scene uses (habit 5: tests load the shipped file). */
inline SimParameters shippedParameters() { return loadSimParameters(std::string(LSM_SOURCE_DIR) + "/config/sim.ini"); }

/** A scene file: `extent`, a 1 m route east from (0, 0), then `objects` (YAML list items, each
 * line starting with "  - "); `extra` is inserted before `objects:` (top-level keys). */
inline std::string sceneText(const std::string& objects, const std::string& extra = "", const std::string& extent = "[-1, -2, 5, 2]")
{
	return "name: t\nseed: 3\nextent: " + extent + "\nroute:\n  waypoints: [[0, 0], [1, 0]]\n  speed_mps: 0.5\n" + extra +
		   "objects:\n" + objects;
}

/** A fixture that writes scene files into its temporary folder. */
class SceneFileTest : public lsm::test::TempDirTest
{
   protected:
	Scene load(const std::string& text, const std::string& file = "scene.yaml") { return loadScene(writeText(file, text)); }
};

}  // namespace lsm::sim::test
