// Step 2 (cont.): small-region merging, plane fits, region adjacency.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "AnalysisImpl.h"
#include "GridScan.h"

namespace lsm::safety::detail
{
void Analysis::mergeSmallRegions()
{
	int ids = 0;  // region ids are 0 .. ids-1
	for (int r : region_) ids = std::max(ids, r + 1);
	std::vector<int> size(static_cast<size_t>(ids)), target(static_cast<size_t>(ids));
	for (int pass = 0; pass < 2; ++pass)
	{
		std::fill(size.begin(), size.end(), 0);
		for (int r : region_)
			if (r >= 0) ++size[r];
		std::unordered_map<int, std::unordered_map<int, int>> votes;  // small region -> neighbour -> count
		for (int y = 0; y < g_.height; ++y)
			for (int x = 0; x < g_.width; ++x)
			{
				const size_t c = g_.linear(x, y);
				const int r = region_[c];
				if (r < 0 || size[r] >= p_.min_region_cells) continue;
				for (int d = 0; d < 4; ++d)
				{
					if (!g_.contains(x + kDx[d], y + kDy[d])) continue;
					const size_t nc = g_.linear(x + kDx[d], y + kDy[d]);
					const int nr = region_[nc];
					if (nr >= 0 && nr != r && size[nr] > size[r] && std::abs(h_[nc] - h_[c]) <= p_.max_step_m) ++votes[r][nr];
				}
			}
		if (votes.empty()) break;
		std::fill(target.begin(), target.end(), -1);
		for (const auto& [r, v] : votes)
			target[r] = std::max_element(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.second < b.second; })->first;
		for (int& r : region_)
			if (r >= 0 && target[r] >= 0) r = target[r];
	}
	// Compact ids (in order of first appearance).
	std::vector<int> remap(static_cast<size_t>(ids), -1);
	int next = 0;
	for (int& r : region_)
		if (r >= 0) r = remap[r] >= 0 ? remap[r] : (remap[r] = next++);
	regions_.assign(static_cast<size_t>(next), Region{});
	for (size_t i = 0; i < regions_.size(); ++i) regions_[i].id = static_cast<int>(i);
}

void Analysis::fitPlanes()
{
	std::vector<Eigen::Matrix3d> A(regions_.size(), Eigen::Matrix3d::Zero());
	std::vector<Eigen::Vector3d> b(regions_.size(), Eigen::Vector3d::Zero());
	std::vector<Eigen::Vector3d> ref(regions_.size(), Eigen::Vector3d::Zero());
	std::vector<bool> has_ref(regions_.size(), false);
	for (int y = 0; y < g_.height; ++y)
		for (int x = 0; x < g_.width; ++x)
		{
			const size_t c = g_.linear(x, y);
			const int r = region_[c];
			if (r < 0) continue;
			const Eigen::Vector3d p(g_.centreX(x), g_.centreY(y), h_[c]);
			if (!has_ref[r]) ref[r] = p, has_ref[r] = true;	 // centre the fit for conditioning
			const Eigen::Vector3d row(p.x() - ref[r].x(), p.y() - ref[r].y(), 1.0);
			A[r] += row * row.transpose();
			b[r] += row * p.z();
			++regions_[r].cells;
		}
	for (size_t r = 0; r < regions_.size(); ++r)
	{
		auto& R = regions_[r];
		Eigen::Vector3d s(0, 0, b[r].z() / std::max(1, R.cells));
		if (R.cells >= 6 && std::abs(A[r].determinant()) > 1e-12) s = A[r].ldlt().solve(b[r]);
		R.a = s.x(), R.b = s.y(), R.c = s.z() - s.x() * ref[r].x() - s.y() * ref[r].y();
		R.slope_deg = std::atan(std::hypot(R.a, R.b)) * 180 / M_PI;
		R.traversable = R.slope_deg <= p_.max_slope_deg + p_.slope_tolerance_deg;
	}
	std::vector<double> sse(regions_.size(), 0.0);
	for (int y = 0; y < g_.height; ++y)
		for (int x = 0; x < g_.width; ++x)
		{
			const size_t c = g_.linear(x, y);
			const int r = region_[c];
			if (r < 0) continue;
			const auto& R = regions_[r];
			const double e = h_[c] - (R.a * g_.centreX(x) + R.b * g_.centreY(y) + R.c);
			sse[r] += e * e;
		}
	for (size_t r = 0; r < regions_.size(); ++r) regions_[r].rms_m = std::sqrt(sse[r] / std::max(1, regions_[r].cells));
	markBlurredSteps();
	if (p_.incline_excess_m > 0 || p_.level_excess_m > 0) markNonPlanarRegions();
}

void Analysis::markBlurredSteps()
{
	// An incline's length: the extent, along its own gradient (5th to 95th percentile, robust to a
	// few stray cells), of the connected run of incline cells it belongs to (a ramp's ends form
	// separate, gentler regions where the slope window straddles the knee, so one region alone is
	// too short). A real ramp is long, while stereo turns the lip of a drop seen from afar into a
	// strip a few cells wide with a slope of 5-12 deg that would otherwise carry reachability down
	// to the lower level. A short run that rises more than a step is a step.
	if (p_.min_incline_length_m <= 0) return;
	auto incline = [&](int r) { return r >= 0 && regions_[r].traversable && regions_[r].slope_deg >= p_.level_slope_deg && regions_[r].cells >= 6; };
	std::vector<int> run(g_.cellCount(), -1);
	std::vector<std::vector<size_t>> runs;
	for (size_t s = 0; s < g_.cellCount(); ++s)
	{
		if (run[s] >= 0 || !incline(region_[s])) continue;
		const int id = static_cast<int>(runs.size());
		runs.emplace_back(1, s);
		run[s] = id;
		for (size_t k = 0; k < runs[id].size(); ++k)
		{
			const size_t c = runs[id][k];
			const int x = static_cast<int>(c % g_.width), y = static_cast<int>(c / g_.width);
			for (int d = 0; d < 4; ++d)
			{
				if (!g_.contains(x + kDx[d], y + kDy[d])) continue;
				const size_t nc = g_.linear(x + kDx[d], y + kDy[d]);
				if (run[nc] < 0 && incline(region_[nc]) && std::abs(h_[nc] - h_[c]) <= p_.segment_step_m) run[nc] = id, runs[id].push_back(nc);
			}
		}
	}
	std::vector<int> run_of(regions_.size(), -1);
	for (size_t c = 0; c < g_.cellCount(); ++c)
		if (run[c] >= 0 && run_of[region_[c]] < 0) run_of[region_[c]] = run[c];
	std::vector<float> along;
	for (size_t r = 0; r < regions_.size(); ++r)
	{
		if (run_of[r] < 0) continue;
		auto& R = regions_[r];
		const double n = std::hypot(R.a, R.b);
		along.clear();
		for (size_t c : runs[run_of[r]])
			along.push_back(static_cast<float>((R.a * g_.centreX(static_cast<int>(c % g_.width)) + R.b * g_.centreY(static_cast<int>(c / g_.width))) / n));
		std::sort(along.begin(), along.end());
		const double len = along[(along.size() * 95) / 100] - along[(along.size() * 5) / 100] + g_.resolution_m;
		const double rise = std::tan(R.slope_deg * M_PI / 180) * len;
		if (len < p_.min_incline_length_m && rise > p_.max_step_m) R.traversable = false, R.blurred_step = true;
	}
}

}  // namespace lsm::safety::detail

namespace lsm::safety
{
double SafetyAnalyzer::inclineSpanExcess(std::vector<float>& heights, std::vector<float>& along, double slope_deg, double cell_m)
{
	if (heights.empty() || along.empty()) return 0.0;
	auto range = [](std::vector<float>& v) {
		std::sort(v.begin(), v.end());
		return static_cast<double>(v[(v.size() * 95) / 100] - v[(v.size() * 5) / 100]);
	};
	const double span = range(heights);
	return span - std::tan(slope_deg * M_PI / 180) * (range(along) + cell_m);
}
}  // namespace lsm::safety

namespace lsm::safety::detail
{
void Analysis::markNonPlanarRegions()
{
	// A plane's cells span, in height, its slope times their extent along its gradient (plus noise).
	// A drop's lip that stereo blurred, fitted by one plane, spans much more: its cells keep the two
	// levels while the fit over the band is shallow or level (auditorium: 3-4 deg fits spanning 9 cm,
	// where the ramps' spans match their planes to 2 cm). Such a region does not carry reachability
	// and its cells are labelled by their own heights.
	std::vector<std::vector<size_t>> cells(regions_.size());
	for (size_t c = 0; c < g_.cellCount(); ++c)
		if (region_[c] >= 0) cells[region_[c]].push_back(c);
	std::vector<float> h, along;
	for (size_t r = 0; r < regions_.size(); ++r)
	{
		auto& R = regions_[r];
		const double limit = R.slope_deg < p_.level_slope_deg ? p_.level_excess_m : p_.incline_excess_m;
		if (!R.traversable || limit <= 0 || R.cells < p_.min_propagate_cells) continue;
		const double n = std::hypot(R.a, R.b);
		h.clear(), along.clear();
		for (size_t c : cells[r])
		{
			const int x = static_cast<int>(c % g_.width), y = static_cast<int>(c / g_.width);
			h.push_back(h_[c]);
			along.push_back(n > 0 ? static_cast<float>((R.a * g_.centreX(x) + R.b * g_.centreY(y)) / n) : 0.0f);
		}
		if (SafetyAnalyzer::inclineSpanExcess(h, along, R.slope_deg, g_.resolution_m) > limit) R.traversable = false, R.blurred_step = true;
	}
}

void Analysis::buildAdjacency()
{
	// Steps between 4-neighbour cells of different regions, also across up to gap_bridge_m of
	// unobserved cells (texture-less patches leave holes in stereo ground).
	const int gap = static_cast<int>(std::lround(p_.gap_bridge_m / g_.resolution_m));
	boundaries_.clear();
	Boundary* last = nullptr;
	std::pair<int, int> last_key{-1, -1};
	auto plane = [&](int r, double x, double y) { return regions_[r].a * x + regions_[r].b * y + regions_[r].c; };
	for (int y = 0; y < g_.height; ++y)
		for (int x = 0; x < g_.width; ++x)
		{
			const size_t c = g_.linear(x, y);
			if (region_[c] < 0) continue;
			for (int d = 0; d < 4; ++d)
			{
				// the first observed cell, across unobserved ones
				const auto n = firstOutwards(g_, x, y, d, gap + 1, [&](size_t i) { return region_[i] < 0; });
				if (!n || region_[*n] == region_[c]) continue;
				const size_t nc = *n;
				const int nx = static_cast<int>(nc % g_.width), ny = static_cast<int>(nc / g_.width);
				const auto mm = std::minmax(region_[c], region_[nc]);
				const std::pair<int, int> key(mm.first, mm.second);
				if (!last || key != last_key) last = &boundaries_[key], last_key = key;	 // runs of one pair are common
				auto& b = *last;
				b.cell_steps.push_back(std::abs(h_[nc] - h_[c]));
				const double mx = 0.5 * (g_.centreX(x) + g_.centreX(nx)), my = 0.5 * (g_.centreY(y) + g_.centreY(ny));
				b.plane_steps.push_back(static_cast<float>(std::abs(plane(region_[c], mx, my) - plane(region_[nc], mx, my))));
			}
		}
}
}  // namespace lsm::safety::detail
