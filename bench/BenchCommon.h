#pragma once
/** @file BenchCommon.h  Shared by bench_voxels and bench_pipeline: a temporary folder, a short
 * simulated rawlog made by lsm-sim at benchmark start, per-sample timing statistics, the machine
 * load and the `--report=FILE` JSON summary. Paths come from compile definitions (LSM_SOURCE_DIR,
 * LSM_SIM_BIN), never from the working directory. */
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace lsm::bench
{
/** A fresh folder under the system temp dir, removed at destruction. */
class TempDir
{
   public:
	explicit TempDir(const std::string& tag)
		: dir_(std::filesystem::temp_directory_path() / ("lsm_bench_" + tag + "_" + std::to_string(::getpid())))
	{
		std::filesystem::remove_all(dir_);
		std::filesystem::create_directories(dir_);
	}
	~TempDir()
	{
		std::error_code ec;
		std::filesystem::remove_all(dir_, ec);
	}
	TempDir(const TempDir&) = delete;
	TempDir& operator=(const TempDir&) = delete;
	std::string path(const std::string& rel = "") const { return (dir_ / rel).string(); }

   private:
	std::filesystem::path dir_;
};

/** Runs lsm-sim on config/scenes/<scene>.yaml for `frames` stereo frames into `out_dir` and
 * returns the rawlog's path (ground truth in out_dir/gt). Throws if lsm-sim fails. */
inline std::string simulateRawlog(const std::string& scene, int frames, const std::string& out_dir)
{
	const std::string cmd = std::string("\"") + LSM_SIM_BIN + "\" -q -n " + std::to_string(frames) + " -s \"" + LSM_SOURCE_DIR +
							"/config/scenes/" + scene + ".yaml\" -o \"" + out_dir + "\" > \"" + out_dir + "/lsm-sim.log\" 2>&1";
	if (std::system(cmd.c_str()) != 0) throw std::runtime_error("lsm-sim failed: " + cmd + " (see " + out_dir + "/lsm-sim.log)");
	const std::string rawlog = out_dir + "/" + scene + ".rawlog";
	if (!std::filesystem::exists(rawlog)) throw std::runtime_error("lsm-sim wrote no rawlog '" + rawlog + "'");
	return rawlog;
}

/** Median and nearest-rank p95 of samples (0 for none). */
inline double percentile(const std::vector<double>& samples, double q)
{
	if (samples.empty()) return 0;
	std::vector<double> v(samples);
	const size_t rank = std::clamp<size_t>(static_cast<size_t>(std::ceil(q * v.size())), 1, v.size()) - 1;
	std::nth_element(v.begin(), v.begin() + rank, v.end());
	return v[rank];
}
inline double median(const std::vector<double>& v) { return percentile(v, 0.5); }

/** The 1-minute load average (from /proc/loadavg; -1 if unreadable). */
inline double loadAverage1()
{
	std::ifstream f("/proc/loadavg");
	double l = -1;
	f >> l;
	return l;
}

/** CPU model (from /proc/cpuinfo) and count, for the report. */
inline nlohmann::json machine()
{
	std::ifstream f("/proc/cpuinfo");
	std::string line, model;
	while (model.empty() && std::getline(f, line))
		if (line.rfind("model name", 0) == 0) model = line.substr(line.find(':') + 2);
	return {{"cpu", model}, {"cpus", std::thread::hardware_concurrency()}};
}

/** The summary written by `--report=FILE` (and printed): benchmarks add their entries here. */
inline nlohmann::json& report()
{
	static nlohmann::json j = nlohmann::json::object();
	return j;
}

/** Google Benchmark main with the lsm class registry, `--report=FILE` and a summary callback run
 * after all benchmarks (it prints and may add to report()). */
template <typename Register, typename Summary>
int benchMain(int argc, char** argv, Register registerClasses, Summary summary)
{
	std::string report_file;
	std::vector<char*> args;
	for (int i = 0; i < argc; ++i)
	{
		const std::string a = argv[i];
		if (a.rfind("--report=", 0) == 0)
			report_file = a.substr(9);
		else
			args.push_back(argv[i]);
	}
	int n = static_cast<int>(args.size());
	try
	{
		registerClasses();
		benchmark::Initialize(&n, args.data());
		if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;
		report()["machine"] = machine();
		report()["load_average_1min_before"] = loadAverage1();
		benchmark::RunSpecifiedBenchmarks();
		benchmark::Shutdown();
		report()["load_average_1min_after"] = loadAverage1();
		summary();
		if (!report_file.empty())
		{
			std::ofstream f(report_file);
			f << report().dump(2) << "\n";
			if (!f) throw std::runtime_error("cannot write report '" + report_file + "'");
			std::printf("report written to %s\n", report_file.c_str());
		}
	}
	catch (const std::exception& e)
	{
		std::fprintf(stderr, "error: %s\n", e.what());
		return 1;
	}
	return 0;
}

}  // namespace lsm::bench
