#pragma once
/** @file PipelineTestUtils.h
 * Helpers of tests/pipeline: running the built lsm-build and lsm-sim binaries (paths from the
 * LSM_BUILD_BIN / LSM_SIM_BIN compile definitions), reading and rewriting rawlogs with MRPT's own
 * reader (not lsm::pipeline::RawlogSource, the code under test), .ini copies with keys overridden,
 * and label counts over map regions.
 */
#include <gtest/gtest.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/obs/CObservation.h>
#include <mrpt/obs/CObservationStereoImages.h>
#include <mrpt/serialization/CArchive.h>
#include <sys/wait.h>

#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lsm/core/FileUtils.h"
#include "lsm/core/RawlogWriter.h"
#include "lsm/core/SafetyMapFiles.h"

namespace lsm::pipeline::test
{
namespace fs = std::filesystem;

inline bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

/** The shipped configuration (habit 5: tests load the shipped file, overriding keys). */
inline std::string shippedConfig() { return std::string(LSM_SOURCE_DIR) + "/config/build-cs.ini"; }

struct RunResult
{
	int exit_code = -1;
	std::string out, err;  //!< stdout and stderr, captured separately
	std::string all() const { return "--- stdout:\n" + out + "--- stderr:\n" + err; }
};

/** Runs a shell command line; stdout and stderr go to `<log_stem>.out` / `.err`. */
inline RunResult runCommand(const std::string& cmd_line, const std::string& log_stem)
{
	const int status = std::system((cmd_line + " > '" + log_stem + ".out' 2> '" + log_stem + ".err'").c_str());
	RunResult r;
	r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
	r.out = readTextFile(log_stem + ".out");
	r.err = readTextFile(log_stem + ".err");
	return r;
}

/** Runs lsm-build with `args` (shell words), logs beside `log_stem`. */
inline RunResult runBuild(const std::string& args, const std::string& log_stem)
{
	return runCommand(std::string("'") + LSM_BUILD_BIN + "' " + args, log_stem);
}

/** Every object of an observations-only rawlog, read with MRPT's archive directly. */
inline std::vector<mrpt::obs::CObservation::Ptr> readObservations(const std::string& rawlog)
{
	mrpt::io::CFileGZInputStream in;
	if (!in.open(rawlog)) throw std::runtime_error("cannot open '" + rawlog + "'");
	auto arch = mrpt::serialization::archiveFrom(in);
	std::vector<mrpt::obs::CObservation::Ptr> out;
	while (true)
	{
		try
		{
			auto o = std::dynamic_pointer_cast<mrpt::obs::CObservation>(arch.ReadObject());
			if (!o) throw std::runtime_error("'" + rawlog + "' holds a non-observation object");
			out.push_back(o);
		}
		catch (const mrpt::serialization::CExceptionEOF&)
		{
			break;
		}
		catch (const std::exception&)
		{
			break;	// a truncated file: what was read so far
		}
	}
	return out;
}

/** Timestamps [s] of the stereo observations of a rawlog, in file order. */
inline std::vector<double> stereoTimes(const std::string& rawlog)
{
	std::vector<double> t;
	for (const auto& o : readObservations(rawlog))
		if (IS_CLASS(*o, mrpt::obs::CObservationStereoImages)) t.push_back(mrpt::Clock::toDouble(o->timestamp));
	return t;
}

/** Edits one observation: returns it (possibly changed) or nullptr to drop it. `stereo_index`
 * is the index of a stereo observation among the stereo ones (-1 for others). */
using ObservationEdit = std::function<mrpt::obs::CObservation::Ptr(const mrpt::obs::CObservation::Ptr&, int stereo_index)>;

/** Writes `dst` from `src` through `edit`; `<dst stem>_Images` links to the source's images. */
inline void rewriteRawlog(const std::string& src, const std::string& dst, const ObservationEdit& edit)
{
	fs::create_directories(fs::path(dst).parent_path());
	const auto images = RawlogWriter::imagesDirFor(dst);
	fs::remove_all(images);
	fs::create_directory_symlink(fs::absolute(RawlogWriter::imagesDirFor(src)), images);
	mrpt::io::CFileGZOutputStream out(dst);
	auto arch = mrpt::serialization::archiveFrom(out);
	int stereo = 0;
	for (const auto& o : readObservations(src))
	{
		const bool isStereo = IS_CLASS(*o, mrpt::obs::CObservationStereoImages);
		if (auto kept = edit(o, isStereo ? stereo : -1)) arch << *kept;
		stereo += isStereo;
	}
}

/** Keeps only the observations whose sensorLabel is in `labels`. */
inline void filterRawlog(const std::string& src, const std::string& dst, const std::vector<std::string>& labels)
{
	rewriteRawlog(src, dst, [&](const mrpt::obs::CObservation::Ptr& o, int) -> mrpt::obs::CObservation::Ptr {
		return std::find(labels.begin(), labels.end(), o->sensorLabel) != labels.end() ? o : nullptr;
	});
}

/** Copies the first `bytes` bytes of `src` to `dst`. */
inline void copyPrefix(const std::string& src, const std::string& dst, size_t bytes)
{
	std::ifstream in(src, std::ios::binary);
	std::vector<char> buf(bytes);
	in.read(buf.data(), static_cast<std::streamsize>(bytes));
	std::ofstream(dst, std::ios::binary).write(buf.data(), in.gcount());
}

/** Writes `base` (an .ini file) with `overrides` {section, key, value} applied to `dst`. */
inline std::string writeConfig(const std::string& dst, const std::vector<std::array<std::string, 3>>& overrides, const std::string& base = shippedConfig())
{
	mrpt::config::CConfigFileMemory cfg(readTextFile(base));
	for (const auto& o : overrides) cfg.write(o[0], o[1], o[2]);
	std::ofstream(dst) << cfg.getContent();
	return dst;
}

inline nlohmann::json readJson(const std::string& path) { return nlohmann::json::parse(readTextFile(path)); }

/** Label counts of the cells whose centres lie in [x0, x1] x [y0, y1] (map frame). */
struct RegionCount
{
	std::array<int, 5> n{};
	int cells = 0;
	int known() const { return cells - n[0]; }
	double share(Label l) const { return cells ? static_cast<double>(n[code(l)]) / cells : 0.0; }
	/** Share among the labelled (not UNKNOWN) cells. */
	double shareOfKnown(Label l) const { return known() ? static_cast<double>(n[code(l)]) / known() : 0.0; }
	std::string text() const
	{
		return std::to_string(cells) + " cells: unknown " + std::to_string(n[0]) + ", ground " + std::to_string(n[1]) + ", above " +
			   std::to_string(n[2]) + ", below " + std::to_string(n[3]) + ", drop-off edge " + std::to_string(n[4]);
	}
};

/** Counts over the cells of `m` whose centres lie in the rectangle and, when `seen_in` is given,
 * that its `visible` layer marks as seen (ground truth: cells seen by a camera). */
inline RegionCount countRegion(const SafetyMapData& m, double x0, double y0, double x1, double y1, const SafetyMapData* seen_in = nullptr)
{
	RegionCount c;
	for (int iy = 0; iy < m.geom.height; ++iy)
		for (int ix = 0; ix < m.geom.width; ++ix)
		{
			const double x = m.geom.centreX(ix), y = m.geom.centreY(iy);
			if (x < x0 || x > x1 || y < y0 || y > y1) continue;
			if (seen_in)
			{
				const auto v = seen_in->geom.cellOf(x, y);
				if (!v || seen_in->visible.empty() || !seen_in->visible[seen_in->geom.linear(v->ix, v->iy)]) continue;
			}
			++c.cells;
			++c.n[m.labels[m.geom.linear(ix, iy)]];
		}
	return c;
}

/** True if a cell with one of `labels` lies within `radius_cells` (Chebyshev) of the point. */
inline bool labelNear(const SafetyMapData& m, double x, double y, int radius_cells, const std::vector<Label>& labels)
{
	const double r = m.geom.resolution_m;
	for (int dy = -radius_cells; dy <= radius_cells; ++dy)
		for (int dx = -radius_cells; dx <= radius_cells; ++dx)
		{
			const Label l = m.labelAtPoint(x + dx * r, y + dy * r);
			if (std::find(labels.begin(), labels.end(), l) != labels.end()) return true;
		}
	return false;
}

}  // namespace lsm::pipeline::test
