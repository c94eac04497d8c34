#pragma once
/** @file TempDirTest.h  Test fixture with a fresh folder under the system temp dir (tests/core, tests/sim). */
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace lsm::test
{
/** A fresh folder per test, removed at the end of the test. */
class TempDirTest : public ::testing::Test
{
   protected:
	void SetUp() override
	{
		const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
		dir_ = std::filesystem::temp_directory_path() /
			   ("lsm_test_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" + info->name());
		std::filesystem::remove_all(dir_);
		std::filesystem::create_directories(dir_);
	}
	void TearDown() override
	{
		std::error_code ec;
		std::filesystem::remove_all(dir_, ec);
	}
	/** Absolute path of `rel` inside the folder. */
	std::string path(const std::string& rel) const { return (dir_ / rel).string(); }
	/** Writes `text` to `rel` (parents created) and returns its absolute path. */
	std::string writeText(const std::string& rel, const std::string& text) const
	{
		const std::filesystem::path p = dir_ / rel;
		std::filesystem::create_directories(p.parent_path());
		std::ofstream f(p);
		f << text;
		return p.string();
	}
	std::filesystem::path dir_;
};

}  // namespace lsm::test
