#include "lsm/importer/PoseFiles.h"

#include "FiniteNumber.h"

#include <mrpt/math/CMatrixFixed.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "lsm/core/FileUtils.h"

namespace lsm::importer
{
namespace
{
/** The numbers of every data line of `path`, with their line numbers. */
std::vector<std::pair<int, std::vector<double>>> dataLines(const std::string& path, const std::string& what)
{
	if (!std::filesystem::exists(path)) throw std::runtime_error(what + " '" + path + "' does not exist");
	std::istringstream in(readTextFile(path));
	std::vector<std::pair<int, std::vector<double>>> out;
	int n = 0;
	for (std::string line; std::getline(in, line);)
	{
		++n;
		const auto first = line.find_first_not_of(" \t\r");
		if (first == std::string::npos || line[first] == '#') continue;
		std::istringstream ls(line);
		std::vector<double> v;
		for (std::string w; ls >> w;)
		{
			const auto d = detail::finiteNumber(w);
			if (!d) throw std::runtime_error(what + " '" + path + "' line " + std::to_string(n) + ": '" + w + "' is not a finite number");
			v.push_back(*d);
		}
		out.emplace_back(n, std::move(v));
	}
	if (out.empty()) throw std::runtime_error(what + " '" + path + "' holds no data lines");
	return out;
}
}  // namespace

std::vector<double> readTimesFile(const std::string& path)
{
	std::vector<double> t;
	for (const auto& [line, v] : dataLines(path, "timestamps file"))
	{
		if (v.size() != 1) throw std::runtime_error("timestamps file '" + path + "' line " + std::to_string(line) + ": expected one number");
		if (!t.empty() && v[0] <= t.back())
			throw std::runtime_error("timestamps file '" + path + "' line " + std::to_string(line) + ": times must increase");
		t.push_back(v[0]);
	}
	return t;
}

std::vector<mrpt::poses::CPose3D> readKittiPoses(const std::string& path)
{
	std::vector<mrpt::poses::CPose3D> poses;
	for (const auto& [line, v] : dataLines(path, "pose file"))
	{
		if (v.size() != 12)
			throw std::runtime_error("pose file '" + path + "' line " + std::to_string(line) + ": expected 12 numbers (KITTI 3x4 pose), found " +
									 std::to_string(v.size()));
		mrpt::math::CMatrixDouble44 m;
		m.setIdentity();
		for (int r = 0; r < 3; ++r)
			for (int c = 0; c < 4; ++c) m(r, c) = v[r * 4 + c];
		poses.emplace_back(m);
	}
	return poses;
}

std::string detectPoseFormat(const std::string& path)
{
	const auto lines = dataLines(path, "pose file");
	const size_t n = lines.front().second.size();
	if (n == 8) return "tum";
	if (n == 12) return "kitti";
	throw std::runtime_error("pose file '" + path + "' line " + std::to_string(lines.front().first) + ": " + std::to_string(n) +
							 " numbers: neither TUM (t x y z qx qy qz qw) nor KITTI (12)");
}

}  // namespace lsm::importer
