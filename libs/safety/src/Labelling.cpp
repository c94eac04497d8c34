// Steps 3-4 of the safety analysis: reachability over regions, reference heights, labels.
#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

#include "AnalysisImpl.h"
#include "GridScan.h"
#include "lsm/safety/ReachMemory.h"

namespace lsm::safety
{
SafetyAnalysis SafetyAnalyzer::analyze(const ColumnSurfaces& cols, double rx, double ry, double z_ground) const
{
	return analyze(cols, rx, ry, z_ground, nullptr);
}

SafetyAnalysis SafetyAnalyzer::analyze(const ColumnSurfaces& cols, double rx, double ry, double z_ground, const ReachMemory* memory) const
{
	detail::Analysis a(cols, params);
	return a.run(rx, ry, z_ground, memory);
}

}  // namespace lsm::safety

namespace lsm::safety::detail
{
namespace
{
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
}  // namespace

SafetyAnalysis Analysis::run(double rx, double ry, double z_ground, const ReachMemory* memory)
{
	chooseSurfaces();
	segment();
	buildAdjacency();
	reachability(rx, ry, z_ground, memory);
	referenceHeights(z_ground);
	label();
	removeSmallPatches(Label::BelowGround, p_.min_below_cells);
	removeSmallPatches(Label::AboveGround, p_.min_above_cells);
	if (p_.max_ground_speck_cells > 0) absorbGroundSpecks();
	if (p_.lower_blur_m > 0) lowerBlurNearBelow();
	dropEdges();
	out_.reachable.assign(g_.cellCount(), SafetyAnalysis::kUnobserved);
	for (size_t c = 0; c < g_.cellCount(); ++c)
	{
		if (cols_.columns[c].empty()) continue;
		const int r = region_[c];
		out_.reachable[c] = r < 0 || !regions_[r].reachable ? SafetyAnalysis::kNotReached : direct_[r] ? SafetyAnalysis::kReached : SafetyAnalysis::kReachedFromMemory;
	}
	out_.regions = regions_;
	return std::move(out_);
}

std::vector<int> Analysis::memorySeeds(const ReachMemory& memory) const
{
	// Per region: its cells the memory has a verdict for, and those of them reached more often
	// than not at the region's current height.
	std::vector<int> known(regions_.size(), 0), reached_cells(regions_.size(), 0), seeds;
	for (int y = 0; y < g_.height; ++y)
		for (int x = 0; x < g_.width; ++x)
		{
			const size_t c = g_.linear(x, y);
			const int r = region_[c];
			if (r < 0 || regions_[r].reachable) continue;
			const auto v = memory.at(g_.centreX(x), g_.centreY(y));
			if (v.count == 0) continue;
			++known[r];
			if (v.count > 0 && std::abs(v.height_m - h_[c]) <= p_.max_step_m) ++reached_cells[r];
		}
	for (size_t r = 0; r < regions_.size(); ++r)
		if (regions_[r].traversable && regions_[r].cells >= p_.min_propagate_cells && reached_cells[r] >= p_.min_propagate_cells && reached_cells[r] >= p_.prior_seed_fraction * known[r])
			seeds.push_back(static_cast<int>(r));
	return seeds;
}

void Analysis::reachability(double rx, double ry, double z_ground, const ReachMemory* memory)
{
	// Seeds: traversable regions with enough cells within start_radius_m of the robot whose mean
	// height there is the robot's ground (not the plane extrapolated to the robot: a small, slightly
	// tilted patch of a lower level would pass that test).
	const double r2 = p_.start_radius_m * p_.start_radius_m;
	std::vector<double> sum(regions_.size(), 0.0);
	std::vector<int> cnt(regions_.size(), 0);
	for (int y = 0; y < g_.height; ++y)
		for (int x = 0; x < g_.width; ++x)
		{
			const size_t c = g_.linear(x, y);
			const int r = region_[c];
			const double dx = g_.centreX(x) - rx, dy = g_.centreY(y) - ry;
			if (r < 0 || dx * dx + dy * dy > r2) continue;
			sum[r] += h_[c], ++cnt[r];
		}
	std::deque<int> q;
	// The robot stands on one region (the 2009 paper: "the robot's current located segment"): the
	// one with the most cells near it among those at its height. Further seeds would let a region
	// of a lower level whose blurred lip pulls its mean near the robot's height (auditorium: a
	// seating floor 0.12 m down, mean -0.047 m within 3 m) start reachability on its own.
	int seed = -1;
	for (size_t r = 0; r < regions_.size(); ++r)
	{
		// (a region the excess tests call a blurred step may still be the one the robot is on)
		if (!(regions_[r].traversable || regions_[r].blurred_step) || cnt[r] < p_.min_region_cells) continue;
		if (std::abs(sum[r] / cnt[r] - z_ground) > p_.max_step_m + 0.02) continue;
		if (seed < 0 || cnt[r] > cnt[seed]) seed = static_cast<int>(r);
	}
	if (seed >= 0) regions_[seed].reachable = true, q.push_back(seed), ++out_.start_regions;
	// A boundary's step: the median cell-to-cell step along it, or, between two regions large
	// enough for a reliable plane, the larger of that and the median difference of their planes at
	// the boundary (a blurred lip has small cell steps, but the planes on both sides stay apart).
	auto median = [](std::vector<float>& v) {
		std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
		return v[v.size() / 2];
	};
	std::vector<std::vector<std::pair<int, float>>> adj(regions_.size());
	for (auto& [key, b] : boundaries_)
	{
		float med = median(b.cell_steps);
		if (regions_[key.first].cells >= p_.min_propagate_cells && regions_[key.second].cells >= p_.min_propagate_cells)
			med = std::max(med, median(b.plane_steps) - static_cast<float>(p_.plane_step_tolerance_m));
		adj[key.first].emplace_back(key.second, med);
		adj[key.second].emplace_back(key.first, med);
	}
	auto propagate = [&] {
		while (!q.empty())
		{
			const int r = q.front();
			q.pop_front();
			for (const auto& [n, step] : adj[r])
				if (!regions_[n].reachable && regions_[n].traversable && regions_[n].cells >= p_.min_region_cells && step <= p_.max_step_m)
				{
					// Small fragments are reached but do not pass reachability on: a chain of them
					// (stereo's blurred lip of a drop) would otherwise lead down to the lower level.
					regions_[n].reachable = true;
					if (regions_[n].cells >= p_.min_propagate_cells) q.push_back(n);
				}
		}
	};
	propagate();
	direct_.assign(regions_.size(), 0);
	for (size_t r = 0; r < regions_.size(); ++r) direct_[r] = regions_[r].reachable;
	// Then from the regions the run's memory says were reached (their connection may have left
	// the window); what these reach is not recorded as reached (ReachMemory).
	if (memory && p_.prior_seed_fraction > 0 && !memory->empty())
	{
		for (int r : memorySeeds(*memory)) regions_[r].reachable = true, q.push_back(r);
		propagate();
	}
}

void Analysis::referenceHeights(double z_ground)
{
	// 1. Near reachable ground (regions of at least min_propagate_cells) the reference is the
	//    highest reachable surface within ref_radius_m:
	//    stereo blurs the lip of a drop into a strip of intermediate heights that can be reachable,
	//    and the lower side must be compared with the ground, not with that strip.
	// 2. Farther away, the reference of the nearest cell of step 1 (breadth-first propagation).
	const float ninf = -std::numeric_limits<float>::infinity();
	std::vector<float> reach_h(g_.cellCount(), ninf), tmp(g_.cellCount(), ninf);
	bool any = false;
	for (size_t c = 0; c < g_.cellCount(); ++c)
		if (reached(c) && regions_[region_[c]].cells >= p_.min_propagate_cells) reach_h[c] = h_[c], any = true;
	ref_.assign(g_.cellCount(), kNaN);
	if (!any)
	{
		std::fill(ref_.begin(), ref_.end(), static_cast<float>(z_ground));
		return;
	}
	const int k = std::max(0, static_cast<int>(std::lround(p_.ref_radius_m / g_.resolution_m)));
	auto slidingMax = [&](const std::vector<float>& in, std::vector<float>& out, bool along_x) {
		const int n = along_x ? g_.width : g_.height, lines = along_x ? g_.height : g_.width;
		for (int l = 0; l < lines; ++l)
			for (int i = 0; i < n; ++i)
			{
				float m = ninf;
				for (int j = std::max(0, i - k); j <= std::min(n - 1, i + k); ++j) m = std::max(m, in[along_x ? g_.linear(j, l) : g_.linear(l, j)]);
				out[along_x ? g_.linear(i, l) : g_.linear(l, i)] = m;
			}
	};
	slidingMax(reach_h, tmp, true);
	slidingMax(tmp, reach_h, false);
	std::vector<size_t> q;  // breadth-first, FIFO
	q.reserve(g_.cellCount());
	for (size_t c = 0; c < g_.cellCount(); ++c)
		if (reach_h[c] > ninf) ref_[c] = reach_h[c], q.push_back(c);
	for (size_t head = 0; head < q.size(); ++head)
	{
		const size_t c = q[head];
		const int x = static_cast<int>(c % g_.width), y = static_cast<int>(c / g_.width);
		for (int d = 0; d < 4; ++d)
		{
			const int nx = x + kDx[d], ny = y + kDy[d];
			if (!g_.contains(nx, ny) || !std::isnan(ref_[g_.linear(nx, ny)])) continue;
			ref_[g_.linear(nx, ny)] = ref_[c];
			q.push_back(g_.linear(nx, ny));
		}
	}
}

void Analysis::label()
{
	auto& m = out_.map;
	m.geom = g_;
	m.labels.assign(g_.cellCount(), code(Label::Unknown));
	m.height_m.assign(g_.cellCount(), kNaN);
	m.slope_deg.assign(g_.cellCount(), kNaN);
	const double clearance = p_.robot_height_m + p_.clearance_margin_m;
	const double level_tol = std::max(p_.max_step_m, 0.5 * p_.obstacle_min_height_m);
	// A too-steep region that only falls away from the ground (no cell more than level_tol above
	// its reference, some more than drop_min_m below it) is a drop's lip that stereo blurred into a
	// steep strip, not an obstacle: its cells down to drop_min_m are the drop's edge, the rest
	// lower ground. Other too-steep regions are obstacles where they are not below the ground.
	std::vector<char> rises(regions_.size(), 0), falls(regions_.size(), 0);
	for (size_t c = 0; c < g_.cellCount(); ++c)
	{
		const int r = region_[c];
		if (r < 0 || cols_.columns[c].empty()) continue;
		if (h_[c] - ref_[c] > level_tol) rises[r] = 1;
		if (h_[c] - ref_[c] < -p_.drop_min_m) falls[r] = 1;
	}
	for (size_t c = 0; c < g_.cellCount(); ++c)
	{
		const auto& col = cols_.columns[c];
		if (col.empty()) continue;
		const int r = region_[c];
		if (r >= 0 && regions_[r].reachable)
		{
			m.labels[c] = code(Label::Ground), m.height_m[c] = h_[c], m.slope_deg[c] = static_cast<float>(regions_[r].slope_deg);
			continue;
		}
		const double ref = ref_[c], lo = ref + p_.obstacle_min_height_m, hi = ref + clearance;
		const Surface* top = nullptr;
		bool above = false;
		for (const auto& s : col)
		{
			if (s.z_top >= lo && s.z_lo <= hi) above = true;
			if (s.z_top < hi) top = &s;
		}
		Label l = Label::Unknown;
		if (above)
			l = Label::AboveGround;
		else if (top)
		{
			const double dh = top->z_top - ref;
			const bool steep = r >= 0 && !regions_[r].traversable && !regions_[r].blurred_step;
			const bool lip = steep && falls[r] && !rises[r];
			// Raised beyond the level tolerance: ABOVE; lower than drop_min (the 2008 ground band):
			// BELOW; in between: level ground cut off from the robot (or stereo noise at range),
			// or on a blurred lip the drop's edge.
			l = dh > level_tol || (steep && !lip && dh >= -level_tol) ? Label::AboveGround
				: dh < -p_.drop_min_m								 ? Label::BelowGround
				: lip												 ? Label::DropOffEdge
																	 : Label::Ground;
		}
		m.labels[c] = code(l);
		if (top) m.height_m[c] = top->z_top;
		if (r >= 0) m.slope_deg[c] = static_cast<float>(regions_[r].slope_deg);
	}
}

template <typename F>
void Analysis::forEachPatch(Label l, F&& f)
{
	// 8-connected components of label l, each passed to f once (f may relabel its cells)
	auto& m = out_.map;
	std::vector<char> seen(g_.cellCount(), 0);
	std::vector<size_t> comp;
	for (size_t s = 0; s < g_.cellCount(); ++s)
	{
		if (seen[s] || m.labels[s] != code(l)) continue;
		comp.assign(1, s);
		seen[s] = 1;
		for (size_t k = 0; k < comp.size(); ++k)
			forEachNeighbour8(g_, comp[k], [&](size_t nc) {
				if (!seen[nc] && m.labels[nc] == code(l)) seen[nc] = 1, comp.push_back(nc);
			});
		f(comp);
	}
}

void Analysis::removeSmallPatches(Label l, int min_cells)
{
	forEachPatch(l, [&](const std::vector<size_t>& comp) {
		if (static_cast<int>(comp.size()) >= min_cells) return;
		for (size_t c : comp) out_.map.labels[c] = code(Label::Unknown);
	});
}

void Analysis::absorbGroundSpecks()
{
	// A GROUND patch of at most max_ground_speck_cells (8-connected) whose labelled surroundings are
	// mostly one hazard takes that hazard: a stray voxel at floor level over a lower landing (or in
	// a wall) is chosen as the column's surface and would otherwise be level ground there.
	auto& m = out_.map;
	forEachPatch(Label::Ground, [&](const std::vector<size_t>& comp) {
		if (static_cast<int>(comp.size()) > p_.max_ground_speck_cells) return;
		int votes[5] = {0, 0, 0, 0, 0};
		for (size_t c : comp)
			forEachNeighbour8(g_, c, [&](size_t n) {
				const uint8_t l = m.labels[n];
				if (l != code(Label::Ground) && l < 5) ++votes[l];
			});
		const int labelled = votes[code(Label::AboveGround)] + votes[code(Label::BelowGround)] + votes[code(Label::DropOffEdge)];
		for (Label h : {Label::BelowGround, Label::AboveGround})
			if (2 * votes[code(h)] > labelled + votes[code(Label::Unknown)])
				for (size_t c : comp) m.labels[c] = code(h);
	});
}

void Analysis::lowerBlurNearBelow()
{
	// Breadth-first from every BELOW_GROUND cell over cut-off lower GROUND cells and unobserved
	// cells (8-connected), at most k steps; the cut-off cells reached become BELOW_GROUND.
	auto& m = out_.map;
	const int k = std::max(1, static_cast<int>(std::lround(p_.lower_blur_m / g_.resolution_m)));
	std::vector<int> dist(g_.cellCount(), -1);
	std::vector<size_t> q, convert;
	for (size_t c = 0; c < g_.cellCount(); ++c)
		if (m.labels[c] == code(Label::BelowGround)) dist[c] = 0, q.push_back(c);
	for (size_t head = 0; head < q.size(); ++head)
	{
		const size_t c = q[head];
		if (dist[c] >= k) continue;
		forEachNeighbour8(g_, c, [&](size_t n) {
			if (dist[n] >= 0) return;
			const bool cut = cutOffLower(n);
			if (!cut && !cols_.columns[n].empty()) return;
			dist[n] = dist[c] + 1;
			q.push_back(n);
			if (cut) convert.push_back(n);
		});
	}
	for (size_t c : convert) m.labels[c] = code(Label::BelowGround);
}

void Analysis::dropEdges()
{
	// A reachable cell is a drop-off edge when, looking outwards (4 directions) across at most
	// drop_search_m of unobserved cells, the first observed surface is more than drop_min_m lower:
	// a drop's lower side is often seen only beyond the strip its lip occludes.
	auto& m = out_.map;
	const int reach = std::max(1, static_cast<int>(std::lround(p_.drop_search_m / g_.resolution_m)));
	std::vector<size_t> edges;
	for (int y = 0; y < g_.height; ++y)
		for (int x = 0; x < g_.width; ++x)
		{
			const size_t c = g_.linear(x, y);
			if (m.labels[c] != code(Label::Ground) || !reached(c)) continue;
			for (int d = 0; d < 4; ++d)
			{
				// Skipped on the way: unobserved cells, and the cells of a drop's lip that stereo
				// blurred, which only descend: a riser labelled ABOVE_GROUND no higher than this cell
				// and unreachable ground lower than it by more than a step.
				const auto nc = firstOutwards(g_, x, y, d, reach, [&](size_t n) {
					if (cols_.columns[n].empty()) return true;
					const float hn = m.height_m[n];
					if (std::isnan(hn)) return false;
					if (m.labels[n] == code(Label::AboveGround)) return hn <= h_[c];
					return m.labels[n] == code(Label::Ground) && !reached(n) && hn < h_[c] - p_.max_step_m;
				});
				if (nc && (m.labels[*nc] == code(Label::BelowGround) || (!std::isnan(m.height_m[*nc]) && m.height_m[*nc] < h_[c] - p_.drop_min_m)))
				{
					edges.push_back(c);
					break;
				}
			}
		}
	for (size_t c : edges) m.labels[c] = code(Label::DropOffEdge);
}
}  // namespace lsm::safety::detail
