// Drop-off instances of the ground truth: connected DROP_OFF_EDGE runs, their lip polyline and height.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <deque>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "lsm/core/FileUtils.h"
#include "lsm/sim/GroundTruth.h"

namespace lsm::sim
{
namespace
{
DropOffInstance describe(const std::vector<size_t>& cells, const SafetyMapData& m, const std::vector<float>& drop)
{
	const auto& g = m.geom;
	DropOffInstance d;
	d.cells = static_cast<int>(cells.size());
	std::vector<Eigen::Vector2d> pts;
	std::vector<float> heights;
	Eigen::Vector2d mean = Eigen::Vector2d::Zero();
	for (size_t c : cells)
	{
		const int ix = static_cast<int>(c % g.width), iy = static_cast<int>(c / g.width);
		pts.emplace_back(g.centreX(ix), g.centreY(iy));
		mean += pts.back();
		heights.push_back(drop[c]);
	}
	mean /= static_cast<double>(pts.size());
	Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
	for (const auto& p : pts) cov += (p - mean) * (p - mean).transpose();
	const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov);
	const Eigen::Vector2d axis = es.eigenvectors().col(1);
	std::vector<double> proj;
	for (const auto& p : pts) proj.push_back((p - mean).dot(axis));
	const double lo = *std::min_element(proj.begin(), proj.end()), hi = *std::max_element(proj.begin(), proj.end());
	d.length_m = hi - lo + g.resolution_m;
	// One polyline vertex per 0.25 m bin along the principal axis (bin mean of the lip cells).
	const int bins = std::max(1, static_cast<int>(std::ceil((hi - lo) / 0.25)));
	std::vector<Eigen::Vector2d> sum(bins + 1, Eigen::Vector2d::Zero());
	std::vector<int> cnt(bins + 1, 0);
	for (size_t i = 0; i < pts.size(); ++i)
	{
		const int b = std::clamp(static_cast<int>((proj[i] - lo) / 0.25), 0, bins);
		sum[b] += pts[i], ++cnt[b];
	}
	for (int b = 0; b <= bins; ++b)
		if (cnt[b]) d.polyline.push_back(sum[b] / cnt[b]);
	std::nth_element(heights.begin(), heights.begin() + heights.size() / 2, heights.end());
	d.height_m = heights[heights.size() / 2];
	return d;
}
}  // namespace

std::vector<DropOffInstance> GroundTruthBuilder::dropOffs() const
{
	const auto& g = map_.geom;
	std::vector<int> comp(g.cellCount(), -1);
	std::vector<DropOffInstance> out;
	for (size_t s = 0; s < g.cellCount(); ++s)
	{
		if (map_.labels[s] != code(Label::DropOffEdge) || comp[s] >= 0) continue;
		std::vector<size_t> cells;
		std::deque<size_t> q{s};
		comp[s] = static_cast<int>(out.size());
		while (!q.empty())
		{
			const size_t c = q.front();
			q.pop_front();
			cells.push_back(c);
			const int x = static_cast<int>(c % g.width), y = static_cast<int>(c / g.width);
			for (int dy = -1; dy <= 1; ++dy)
				for (int dx = -1; dx <= 1; ++dx)
				{
					if (!g.contains(x + dx, y + dy)) continue;
					const size_t nc = g.linear(x + dx, y + dy);
					if (map_.labels[nc] == code(Label::DropOffEdge) && comp[nc] < 0) comp[nc] = comp[s], q.push_back(nc);
				}
		}
		DropOffInstance d = describe(cells, map_, drop_height_);
		d.id = static_cast<int>(out.size()) + 1;
		out.push_back(d);
	}
	return out;
}

void writeDropOffs(const std::string& path, const std::vector<DropOffInstance>& ds)
{
	nlohmann::json j = nlohmann::json::array();
	for (const auto& d : ds)
	{
		nlohmann::json poly = nlohmann::json::array();
		for (const auto& p : d.polyline) poly.push_back({std::round(p.x() * 1000) / 1000, std::round(p.y() * 1000) / 1000});
		j.push_back({{"id", d.id}, {"height_m", d.height_m}, {"length_m", d.length_m}, {"cells", d.cells}, {"polyline", poly}});
	}
	writeTextFileAtomically(path, nlohmann::json({{"dropoffs", j}}).dump(2) + "\n");
}

std::vector<DropOffInstance> readDropOffs(const std::string& path)
{
	std::vector<DropOffInstance> out;
	try
	{
		const auto j = nlohmann::json::parse(readTextFile(path));
		for (const auto& e : j.at("dropoffs"))
		{
			DropOffInstance d;
			d.id = e.at("id").get<int>();
			d.height_m = e.at("height_m").get<double>();
			d.length_m = e.at("length_m").get<double>();
			d.cells = e.at("cells").get<int>();
			for (const auto& p : e.at("polyline")) d.polyline.emplace_back(p.at(0).get<double>(), p.at(1).get<double>());
			out.push_back(d);
		}
	}
	catch (const nlohmann::json::exception& e)
	{
		throw std::runtime_error("drop-off file '" + path + "': " + e.what());
	}
	return out;
}
}  // namespace lsm::sim
