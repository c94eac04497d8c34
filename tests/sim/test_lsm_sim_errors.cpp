// lsm-sim on bad input: each a non-zero exit and one clear message naming file, line, key or folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "SimAppRunner.h"

namespace lsm::sim
{
namespace
{
bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

/** A valid scene whose 10th line (the last) is `object`: test::sceneText's 6 header lines, the
 * sensors line, "objects:", the floor, then `object`. */
std::string sceneWithObject(const std::string& object)
{
	return test::sceneText("  - {type: ground, rect: [-1, -2, 5, 2]}\n  - " + object + "\n", "sensors: {stereo: {width: 160, height: 120}}\n");
}
}  // namespace

class LsmSimErrors : public test::SimAppTest
{
   protected:
	/** Runs the scene `text` and expects failure with every part of `parts` in the output. */
	void expectFailure(const std::string& text, const std::vector<std::string>& parts, const std::string& extra = "--frames 1")
	{
		const std::string scene = writeText("scene.yaml", text);
		const test::RunResult r = runSim("--quiet --scene '" + scene + "' --out '" + path("out") + "' " + extra);
		EXPECT_NE(r.exit_code, 0) << r.output;
		EXPECT_TRUE(contains(r.output, "lsm-sim: error:")) << r.output;
		for (const auto& p : parts) EXPECT_TRUE(contains(r.output, p)) << "missing '" << p << "' in:\n" << r.output;
	}
	std::string scenePath() const { return path("scene.yaml"); }
};

TEST_F(LsmSimErrors, ValidSceneRuns)
{
	// The reference for the cases below: the same scene without the mistake runs.
	const test::RunResult r = runScene(sceneWithObject("{type: box, center: [2, 1], size: [0.5, 0.5, 0.5]}"), path("out"), "--frames 1");
	EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST_F(LsmSimErrors, MalformedYamlNamesTheFile)
{
	// The last object lacks its closing brace: the whole file must be rejected, not parsed in part.
	const std::string text = sceneWithObject("{type: box, center: [2, 1], size: [0.5, 0.5, 0.5]");
	expectFailure(text, {"cannot parse YAML file", scenePath() + ":"});
	EXPECT_FALSE(std::filesystem::exists(path("out/t.rawlog")));
	expectFailure("name: t\nobjects: [\n  - {type: box\n", {"cannot parse YAML file", scenePath() + ":"});
}

TEST_F(LsmSimErrors, UnknownKeyNamesKeyAndLine)
{
	expectFailure(sceneWithObject("{type: box, center: [2, 1], size: [0.5, 0.5, 0.5], heigth: 2}"),
				  {scenePath() + ":10:", "objects[1].heigth", "unknown key"});
	// Top level, line 3 of a block-style file.
	expectFailure("name: t\nseed: 3\nextnet: [0, 0, 1, 1]\n", {scenePath() + ":3:", "extnet", "unknown key"});
}

TEST_F(LsmSimErrors, UnknownTextureNamesIt)
{
	expectFailure(sceneWithObject("{type: box, center: [2, 1], size: [0.5, 0.5, 0.5], texture: marble}"),
				  {scenePath() + ":10:", "unknown texture 'marble'"});
	expectFailure(sceneWithObject("{type: box, center: [2, 1], size: [0.5, 0.5, 0.5], texture: {type: marble}}"), {"unknown texture 'marble'"});
}

TEST_F(LsmSimErrors, NegativeSizeNamesTheKey)
{
	expectFailure(sceneWithObject("{type: box, center: [2, 1], size: [0.5, -0.5, 0.5]}"), {scenePath() + ":10:", "objects[1].size", "> 0"});
	expectFailure(sceneWithObject("{type: wall, from: [0, 1], to: [2, 1], thickness: -0.1}"), {"objects[1].thickness", "> 0"});
}

TEST_F(LsmSimErrors, UnknownObjectTypeNamesIt)
{
	expectFailure(sceneWithObject("{type: sofa, center: [2, 1]}"), {scenePath() + ":10:", "unknown object type 'sofa'", "door_frame"});
}

TEST_F(LsmSimErrors, UnwritableOutputFolderNamesIt)
{
	const std::string file = writeText("afile", "not a folder");
	const std::string scene = writeText("scene.yaml", sceneWithObject("{type: box, center: [2, 1], size: [0.5, 0.5, 0.5]}"));
	for (const std::string& out : {file + "/sub", std::string("/proc/xyz")})
	{
		const test::RunResult r = runSim("--quiet --frames 1 --scene '" + scene + "' --out '" + out + "'");
		EXPECT_NE(r.exit_code, 0) << r.output;
		EXPECT_TRUE(contains(r.output, "cannot create output folder '" + out + "'")) << r.output;
	}
}

TEST_F(LsmSimErrors, BadIniValueNamesFileSectionAndKey)
{
	const std::string shipped = readTextFile(std::string(LSM_SOURCE_DIR) + "/config/sim.ini");
	ASSERT_TRUE(std::regex_search(shipped, std::regex("\nhfov_deg\\s*=")));
	const std::string ini = writeText("bad.ini", std::regex_replace(shipped, std::regex("\nhfov_deg\\s*=[^\n]*"), "\nhfov_deg = abc"));
	const std::string scene = sceneWithObject("{type: box, center: [2, 1], size: [0.5, 0.5, 0.5]}");
	expectFailure(scene, {ini, "[stereo] hfov_deg", "'abc'"}, "--frames 1 --config '" + ini + "'");
	// Out of range, and an unknown key.
	const std::string range = writeText("range.ini", std::regex_replace(shipped, std::regex("\nhfov_deg\\s*=[^\n]*"), "\nhfov_deg = 170"));
	expectFailure(scene, {range, "[stereo] hfov_deg", "170"}, "--frames 1 --config '" + range + "'");
	const std::string typo = writeText("typo.ini", shipped + "\n[laser]\nmax_rnage_m = 5\n");
	expectFailure(scene, {typo, "max_rnage_m", "unknown key"}, "--frames 1 --config '" + typo + "'");
	// The same checks apply to a scene's sensor overrides.
	expectFailure(test::sceneText("  - {type: ground, rect: [-1, -2, 5, 2]}\n", "sensors: {stereo: {widht: 160}}\n"),
				  {scenePath(), "sensors", "[stereo] widht", "unknown key"});
	expectFailure(test::sceneText("  - {type: ground, rect: [-1, -2, 5, 2]}\n", "sensors: {laser: {rate_hz: fast}}\n"),
				  {scenePath(), "[laser] rate_hz", "'fast'"});
}

TEST_F(LsmSimErrors, BadSetNamesTheOverride)
{
	const std::string scene = sceneWithObject("{type: box, center: [2, 1], size: [0.5, 0.5, 0.5]}");
	expectFailure(scene, {"--set sterio/width=96: no section [sterio]", "sim.ini"}, "--frames 1 --set sterio/width=96");
	expectFailure(scene, {"[stereo] widht", "unknown key"}, "--frames 1 --set stereo/widht=96");
	expectFailure(scene, {"[stereo] hfov_deg", "170"}, "--frames 1 --set stereo/hfov_deg=170");
	expectFailure(scene, {"[ground_truth] disparity_every_n", "-2"}, "--frames 1 --set ground_truth/disparity_every_n=-2");
	expectFailure(scene, {"--set 'width=96': expected SECTION/KEY=VALUE"}, "--frames 1 --set width=96");
	EXPECT_FALSE(std::filesystem::exists(path("out/t.rawlog")));
}

TEST_F(LsmSimErrors, MissingFilesAreNamed)
{
	const test::RunResult r = runSim("--quiet --scene '" + path("nope.yaml") + "' --out '" + path("out") + "'");
	EXPECT_NE(r.exit_code, 0);
	EXPECT_TRUE(contains(r.output, path("nope.yaml"))) << r.output;
	const std::string scene = writeText("scene.yaml", sceneWithObject("{type: box, center: [2, 1], size: [0.5, 0.5, 0.5]}"));
	const test::RunResult c = runSim("--quiet --scene '" + scene + "' --config '" + path("nope.ini") + "' --out '" + path("out") + "'");
	EXPECT_NE(c.exit_code, 0);
	EXPECT_TRUE(contains(c.output, path("nope.ini"))) << c.output;
}

class SceneLoaderErrors : public test::SceneFileTest
{
};

TEST_F(SceneLoaderErrors, BlockStyleKeyErrorsNameTheKeysOwnLine)
{
	const std::string text = test::sceneText(R"(  - {type: ground, rect: [-1, -2, 5, 2]}
  - type: box
    center: [2, 1]
    size: [1, 1, 1]
    colour: red
)");
	try
	{
		load(text);
		FAIL() << "expected an exception";
	}
	catch (const std::runtime_error& e)
	{
		EXPECT_TRUE(contains(e.what(), path("scene.yaml") + ":12:")) << e.what();
		EXPECT_TRUE(contains(e.what(), "objects[1].colour")) << e.what();
	}
}
TEST_F(SceneLoaderErrors, NumberOutOfRangeNamesFileAndKey)
{
	try
	{
		load(test::sceneText("  - {type: box, center: [2, 1], size: [1e999, 1, 1]}\n"));
		FAIL() << "expected an exception";
	}
	catch (const std::runtime_error& e)
	{
		EXPECT_TRUE(contains(e.what(), path("scene.yaml") + ":8:")) << e.what();
		EXPECT_TRUE(contains(e.what(), "objects[0].size")) << e.what();
		EXPECT_TRUE(contains(e.what(), "1e999")) << e.what();
	}
}
}  // namespace lsm::sim
