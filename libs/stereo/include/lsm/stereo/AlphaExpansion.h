#pragma once
/** @file AlphaExpansion.h
 * Multi-label energy minimisation with Potts smoothness by alpha-expansion (Boykov, Veksler, Zabih
 * 2001), each expansion move solved exactly by the Boykov-Kolmogorov max-flow of libmaxflow:
 *   E(f) = sum_i unary(i, f_i) + sum_{(i,j)} w_ij [f_i != f_j],  w_ij >= 0.
 * Used by SegmentationStereo over the segment adjacency graph (nodes = segments, labels = planes).
 * The result is a local minimum w.r.t. expansion moves, within a factor 2 of the global minimum.
 *
 * Thread safety: functions are re-entrant (no shared state).
 */
#include <cstddef>
#include <vector>

namespace lsm::stereo
{
/** A labelling problem: unary costs row-major (node * num_labels + label), undirected edges. */
struct LabelGraph
{
	struct Edge
	{
		int a = 0, b = 0;  //!< node indices
		double weight = 0;	//!< Potts penalty when a and b differ, >= 0
	};
	int num_nodes = 0;
	int num_labels = 0;
	std::vector<double> unary;
	std::vector<Edge> edges;

	double cost(int node, int label) const { return unary[static_cast<std::size_t>(node) * num_labels + label]; }
};

/** Energy E(f) of `labels` (one per node, in [0, num_labels)). */
double labellingEnergy(const LabelGraph& g, const std::vector<int>& labels);

/** Per-node argmin of the unary costs (ties: lowest label). */
std::vector<int> unaryArgmin(const LabelGraph& g);

struct ExpansionStats
{
	int cycles = 0;	 //!< passes over all labels
	int moves = 0;	//!< expansions that lowered the energy
	double initial_energy = 0;
	double final_energy = 0;
};

/** Alpha-expansion from `labels` (in/out; must be valid labels): cycles over all labels until no
 * expansion lowers the energy or `max_cycles` passes are done. Each accepted move lowers E by more
 * than a relative 1e-12, so the result never has a higher energy than the start.
 * `label_nodes` (optional, one list per label): only these nodes may switch to that label (the
 * others stay fixed in its move), for label sets pruned per node; empty = every node.
 * Throws std::invalid_argument for inconsistent sizes, labels out of range or a negative edge weight. */
ExpansionStats alphaExpansion(const LabelGraph& g, std::vector<int>& labels, int max_cycles = 5,
							  const std::vector<std::vector<int>>& label_nodes = {});

}  // namespace lsm::stereo
