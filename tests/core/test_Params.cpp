// Params.h: validated loading rejects what does not parse, naming section and key.
#include "../common/ConfigErrorOf.h"
#include <gtest/gtest.h>
#include <mrpt/config/CConfigFileMemory.h>

#include <filesystem>
#include <string>

#include "lsm/core/FileUtils.h"
#include "lsm/core/Params.h"

namespace lsm
{
namespace
{
using lsm::test::configErrorOf;
using lsm::test::contains;
}  // namespace

TEST(Params, LoadValueParsesValidValues)
{
	const mrpt::config::CConfigFileMemory cfg(std::string("[sec]\nd = -2.5e-3\ni = 42\nb1 = true\nb0 = no\ns =  hello world \n"));
	double d = 1;
	int i = 1;
	bool b1 = false, b0 = true;
	std::string s;
	loadValue(cfg, "sec", "d", d);
	loadValue(cfg, "sec", "i", i);
	loadValue(cfg, "sec", "b1", b1);
	loadValue(cfg, "sec", "b0", b0);
	loadValue(cfg, "sec", "s", s);
	EXPECT_DOUBLE_EQ(d, -2.5e-3);
	EXPECT_EQ(i, 42);
	EXPECT_TRUE(b1);
	EXPECT_FALSE(b0);
	EXPECT_EQ(s, "hello world");
	// An absent key keeps the current value.
	double keep = 7.25;
	loadValue(cfg, "sec", "absent", keep);
	EXPECT_DOUBLE_EQ(keep, 7.25);
}

TEST(Params, LoadValueRejectsTextForADoubleNamingSectionAndKey)
{
	const mrpt::config::CConfigFileMemory cfg(std::string("[stereo]\nbaseline_m = abc\nhfov_deg = 60deg\nempty =\n"));
	double v = 0;
	const std::string msg = configErrorOf([&] { loadValue(cfg, "stereo", "baseline_m", v); });
	EXPECT_TRUE(contains(msg, "[stereo]")) << msg;
	EXPECT_TRUE(contains(msg, "baseline_m")) << msg;
	EXPECT_TRUE(contains(msg, "abc")) << msg;
	// Trailing garbage and an empty value are errors too, not a partial parse.
	EXPECT_TRUE(contains(configErrorOf([&] { loadValue(cfg, "stereo", "hfov_deg", v); }), "hfov_deg"));
	EXPECT_TRUE(contains(configErrorOf([&] { loadValue(cfg, "stereo", "empty", v); }), "empty"));
}

TEST(Params, LoadValueRejectsBadIntsAndBools)
{
	const mrpt::config::CConfigFileMemory cfg(std::string("[s]\nn = 2.5\nflag = maybe\n"));
	int n = 0;
	bool flag = false;
	EXPECT_TRUE(contains(configErrorOf([&] { loadValue(cfg, "s", "n", n); }), "[s] n"));
	EXPECT_TRUE(contains(configErrorOf([&] { loadValue(cfg, "s", "flag", flag); }), "maybe"));
}

TEST(Params, RequireKnownKeysNamesTheUnknownKey)
{
	const mrpt::config::CConfigFileMemory cfg(std::string("[laser]\nrate_hz = 10\nmax_rnage_m = 30\n"));
	const std::string msg = configErrorOf([&] { requireKnownKeys(cfg, "laser", {"rate_hz", "max_range_m"}); });
	EXPECT_TRUE(contains(msg, "[laser]")) << msg;
	EXPECT_TRUE(contains(msg, "max_rnage_m")) << msg;
	EXPECT_EQ(configErrorOf([&] { requireKnownKeys(cfg, "laser", {"rate_hz", "max_rnage_m"}); }), "");
}

TEST(Params, DuplicateKeysInOneSectionAreNamedWithBothLines)
{
	// The same key in two sections, comments and spacing variants are fine.
	EXPECT_NO_THROW(requireNoDuplicateKeys("[a]\nx = 1\n# x = 2\n[b]\nx = 3\n; x = 4\n", "f.ini"));
	const std::string text = "[a]\nx = 1\ny=2\n[b]\nz = 0\n[a]\n  x   = 5 ; comment\n";
	try
	{
		requireNoDuplicateKeys(text, "f.ini");
		FAIL() << "duplicate accepted";
	}
	catch (const ConfigError& e)
	{
		EXPECT_NE(std::string(e.what()).find("config 'f.ini': [a] x is set twice (lines 2 and 7)"), std::string::npos) << e.what();
	}
	// MRPT's names are case-insensitive; a backslash joins the next line (into a comment here).
	EXPECT_THROW(requireNoDuplicateKeys("[A]\nMode = 1\n[a]\nmode = 2\n", "f.ini"), ConfigError);
	EXPECT_NO_THROW(requireNoDuplicateKeys("[a]\n# a comment \\\nx = 1\nx = 2\n", "f.ini"));
	// Every shipped configuration is free of them.
	for (const auto& e : std::filesystem::directory_iterator(std::string(LSM_SOURCE_DIR) + "/config"))
		if (e.path().extension() == ".ini")
		{
			EXPECT_NO_THROW(requireNoDuplicateKeys(readTextFile(e.path().string()), e.path().string())) << e.path();
		}
}

TEST(Params, RangeChecksNameTheKey)
{
	EXPECT_EQ(configErrorOf([] { requireInRange("a", "k", 5.0, 0.0, 5.0); }), "");
	EXPECT_TRUE(contains(configErrorOf([] { requireInRange("a", "k", 5.01, 0.0, 5.0); }), "[a] k"));
	EXPECT_TRUE(contains(configErrorOf([] { requireInRange("a", "k", std::nan(""), 0.0, 5.0); }), "[a] k"));
	EXPECT_TRUE(contains(configErrorOf([] { requirePositive("b", "size", 0.0); }), "[b] size"));
	EXPECT_EQ(configErrorOf([] { requirePositive("b", "size", 1e-9); }), "");
}
TEST(Params, ConfigOverridesParseAndApply)
{
	const auto a = parseConfigOverride("stereo_cs/min_texture=0.75");
	EXPECT_EQ(a.section, "stereo_cs");
	EXPECT_EQ(a.key, "min_texture");
	EXPECT_EQ(a.value, "0.75");
	const auto b = parseConfigOverride("live.save_every=1");  // lsm-live's older form
	EXPECT_EQ(b.section, "live");
	EXPECT_EQ(b.key, "save_every");
	EXPECT_EQ(b.value, "1");
	const auto c = parseConfigOverride("build/stereo_label=");	// empty value: a valid setting
	EXPECT_EQ(c.key, "stereo_label");
	EXPECT_EQ(c.value, "");
	EXPECT_EQ(parseConfigOverride("a/b.c=x=y").key, "b.c");  // the slash wins over a dot; '=' splits once
	EXPECT_EQ(parseConfigOverride("a/b.c=x=y").value, "x=y");
	for (const std::string bad : {"min_texture=1", "stereo_cs/min_texture", "/k=1", "s/=1", "=1", ""})
	{
		try
		{
			parseConfigOverride(bad, "--set");
			ADD_FAILURE() << "accepted '" << bad << "'";
		}
		catch (const std::invalid_argument& e)
		{
			EXPECT_TRUE(contains(e.what(), "--set '" + bad + "': expected SECTION/KEY=VALUE")) << e.what();
		}
	}
	mrpt::config::CConfigFileMemory cfg(std::string("[Safety]\nmax_step_m = 0.03\n[build]\nmethod = cs\n"));
	applyConfigOverrides(cfg, {{"safety", "max_step_m", "0.05"}, {"build", "method", "ss"}, {"build", "method", "cs+md"}}, "config 'f.ini'");
	EXPECT_DOUBLE_EQ(cfg.read_double("safety", "max_step_m", 0), 0.05);  // sections compared case-insensitively
	EXPECT_EQ(cfg.read_string("build", "method", ""), "cs+md");  // in order: the last one wins
	try
	{
		applyConfigOverrides(cfg, {{"safty", "max_step_m", "0.5"}}, "config 'f.ini'");
		FAIL() << "a section the config lacks was accepted";
	}
	catch (const std::runtime_error& e)
	{
		EXPECT_TRUE(contains(e.what(), "--set safty/max_step_m=0.5: no section [safty] in config 'f.ini'")) << e.what();
	}
}
}  // namespace lsm
