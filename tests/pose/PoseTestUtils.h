#pragma once
/** @file PoseTestUtils.h  Helpers of tests/pose: configs, rawlog replay, simulated scenes. */
#include <mrpt/config/CConfigFile.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/obs/CRawlog.h>
#include <mrpt/serialization/CArchive.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "lsm/pose/PoseEstimator.h"

namespace lsm::test
{
/** The shipped config/pose.ini, in memory (tests override keys in it). */
inline mrpt::config::CConfigFileMemory shippedPoseIni()
{
	mrpt::config::CConfigFile f(std::string(LSM_SOURCE_DIR) + "/config/pose.ini");
	mrpt::config::CConfigFileMemory m;
	std::vector<std::string> sections, keys;
	f.getAllSections(sections);
	for (const auto& s : sections)
	{
		f.getAllKeys(s, keys);
		for (const auto& k : keys) m.write(s, k, f.read_string(s, k, "", false));
	}
	return m;
}

inline pose::PoseEstimator::Parameters loadParams(const mrpt::config::CConfigFileBase& cfg)
{
	pose::PoseEstimator::Parameters p;
	p.loadFromConfigFile(cfg, "pose");
	return p;
}

/** Copies the ICP-SLAM sections of an MRPT icp-slam app .ini ([MappingApplication] builder and
 * map keys, its map blocks, [ICP]) over the [pose_icp_*] sections of `into`, which are cleared
 * first. App-only keys (rawlog_file, logOutput_dir, ...) and keys MRPT 2.5 no longer reads
 * (onlyClosestCorrespondences) are dropped. */
inline void importIcpSlamIni(const std::string& mrpt_ini, mrpt::config::CConfigFileMemory& into)
{
	const mrpt::config::CConfigFile src(mrpt_ini);
	std::vector<std::string> sections, keys;
	into.getAllSections(sections);
	mrpt::config::CConfigFileMemory out;
	for (const auto& s : sections)
	{
		if (s.rfind("pose_icp_", 0) == 0) continue;
		into.getAllKeys(s, keys);
		for (const auto& k : keys) out.write(s, k, into.read_string(s, k, "", false));
	}
	const std::vector<std::string> builderKeys = {"insertionLinDistance",	 "insertionAngDistance",   "localizationLinDistance",
												  "localizationAngDistance", "minICPgoodnessToAccept", "matchAgainstTheGrid",
												  "likelihoodMapSelection"};
	src.getAllSections(sections);
	for (const auto& s : sections)
	{
		src.getAllKeys(s, keys);
		for (const auto& k : keys)
		{
			const std::string v = src.read_string(s, k, "", false);
			const bool isCount = k.size() > 6 && k.compare(k.size() - 6, 6, "_count") == 0;
			if (s == "MappingApplication" && (isCount || std::find(builderKeys.begin(), builderKeys.end(), k) != builderKeys.end()))
				out.write("pose_icp_MappingApplication", k, v);
			else if (s.rfind("MappingApplication_", 0) == 0)
				out.write("pose_icp_" + s, k, v);
			else if (s == "ICP" && k != "onlyClosestCorrespondences")
				out.write("pose_icp_ICP", k, v);
		}
	}
	into.setContent(out.getContent());
}

/** Feeds every laser scan, odometry reading (and action, in action/sensory-frame rawlogs) of a
 * rawlog to `est`, in file order. Returns the number of objects read. */
inline size_t replayRawlog(pose::PoseEstimator& est, const std::string& rawlog)
{
	mrpt::io::CFileGZInputStream f;
	if (!f.open(rawlog)) throw std::runtime_error("cannot open rawlog '" + rawlog + "'");
	auto ar = mrpt::serialization::archiveFrom(f);
	mrpt::obs::CActionCollection::Ptr acts;
	mrpt::obs::CSensoryFrame::Ptr sf;
	mrpt::obs::CObservation::Ptr obs;
	size_t index = 0, n = 0;
	while (mrpt::obs::CRawlog::getActionObservationPairOrObservation(ar, acts, sf, obs, index))
	{
		++n;
		if (obs) est.process(obs);
		if (acts) est.processAction(*acts);
		if (sf)
			for (const auto& o : *sf) est.process(o);
	}
	return n;
}

/** config/sim.ini with small images (the pose tests only use laser and odometry). */
inline std::string writeFastSimIni(const std::string& path)
{
	mrpt::config::CConfigFile f(std::string(LSM_SOURCE_DIR) + "/config/sim.ini");
	mrpt::config::CConfigFileMemory m;
	std::vector<std::string> sections, keys;
	f.getAllSections(sections);
	for (const auto& s : sections)
	{
		f.getAllKeys(s, keys);
		for (const auto& k : keys) m.write(s, k, f.read_string(s, k, "", false));
	}
	m.write("stereo", "width", 32);
	m.write("stereo", "height", 24);
	m.write("stereo", "antialias", "false");
	std::ofstream(path) << m.getContent();
	return path;
}

/** Runs lsm-sim on `scene` into `out_dir` (quiet); throws if it fails. Returns the rawlog path. */
inline std::string simulate(const std::string& scene, const std::string& sim_ini, const std::string& out_dir, const std::string& name)
{
	// One OpenMP thread: on a loaded machine spinning OpenMP workers make lsm-sim 10-50x slower.
	const std::string cmd = std::string("OMP_NUM_THREADS=1 \"") + LSM_SIM_BIN + "\" -q -s \"" + scene + "\" -c \"" + sim_ini + "\" -o \"" + out_dir + "\"";
	if (std::system(cmd.c_str()) != 0) throw std::runtime_error("lsm-sim failed: " + cmd);
	std::filesystem::remove_all(out_dir + "/" + name + "_Images");
	return out_dir + "/" + name + ".rawlog";
}

}  // namespace lsm::test
