// Alpha-expansion with Potts pairwise terms; each move is one Boykov-Kolmogorov max-flow.
#include "lsm/stereo/AlphaExpansion.h"

#include <maxflow/graph.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace lsm::stereo
{
namespace
{
using FlowGraph = maxflow::Graph<double, double, double>;

[[noreturn]] void maxflowError(const char* msg) { throw std::runtime_error(std::string("maxflow: ") + msg); }

void checkProblem(const LabelGraph& g, const std::vector<int>& labels)
{
	if (g.num_nodes < 0 || g.num_labels <= 0 || g.unary.size() != static_cast<size_t>(g.num_nodes) * g.num_labels)
		throw std::invalid_argument("alphaExpansion: unary table size " + std::to_string(g.unary.size()) + " != nodes " +
									std::to_string(g.num_nodes) + " x labels " + std::to_string(g.num_labels));
	if (labels.size() != static_cast<size_t>(g.num_nodes))
		throw std::invalid_argument("alphaExpansion: " + std::to_string(labels.size()) + " labels for " + std::to_string(g.num_nodes) + " nodes");
	for (int l : labels)
		if (l < 0 || l >= g.num_labels) throw std::invalid_argument("alphaExpansion: label " + std::to_string(l) + " out of range");
	for (const auto& e : g.edges)
		if (e.a < 0 || e.a >= g.num_nodes || e.b < 0 || e.b >= g.num_nodes || !(e.weight >= 0))
			throw std::invalid_argument("alphaExpansion: bad edge (" + std::to_string(e.a) + ", " + std::to_string(e.b) + ", w=" + std::to_string(e.weight) + ")");
}

/** One expansion move of label `alpha`: the optimal subset of nodes switching to alpha. */
class ExpansionMove
{
   public:
	explicit ExpansionMove(const LabelGraph& g)
		: g_(g), graph_(std::max(1, g.num_nodes), std::max(1, static_cast<int>(g.edges.size())), maxflowError), var_(g.num_nodes), u_(g.num_nodes)
	{
	}

	/** Proposed labelling after expanding `alpha` from `labels`; only `movable` nodes (null: all) may switch. */
	std::vector<int> propose(const std::vector<int>& labels, int alpha, const std::vector<int>* movable)
	{
		graph_.reset();
		std::fill(var_.begin(), var_.end(), -1);
		int nvar = 0;
		auto addVar = [&](int i) {
			if (labels[i] == alpha || var_[i] >= 0) return;
			u_[nvar] = g_.cost(i, alpha) - g_.cost(i, labels[i]);
			var_[i] = nvar++;
		};
		if (movable)
			for (int i : *movable) addVar(i);
		else
			for (int i = 0; i < g_.num_nodes; ++i) addVar(i);
		std::vector<int> out(labels);
		if (nvar == 0) return out;
		graph_.add_node(nvar);
		for (const auto& e : g_.edges)
		{
			const int va = var_[e.a], vb = var_[e.b];
			if (va < 0 && vb < 0) continue;
			if (va < 0 || vb < 0)  // one end fixed at label f: switching costs w [alpha != f] - w [old != f]
			{
				const int var = va < 0 ? vb : va, node = va < 0 ? e.b : e.a, fixed = labels[va < 0 ? e.a : e.b];
				u_[var] += (alpha != fixed ? e.weight : 0.0) - (labels[node] != fixed ? e.weight : 0.0);
				continue;
			}
			// E(0,0) = A, E(0,1) = E(1,0) = w, E(1,1) = 0  ->  unaries + edge a->b of B + C - A - D
			const double A = labels[e.a] != labels[e.b] ? e.weight : 0.0;
			u_[va] += e.weight - A;
			u_[vb] -= e.weight;
			graph_.add_edge(va, vb, 2 * e.weight - A, 0.0);
		}
		for (int v = 0; v < nvar; ++v) graph_.add_tweights(v, std::max(u_[v], 0.0), std::max(-u_[v], 0.0));
		graph_.maxflow();
		for (int i = 0; i < g_.num_nodes; ++i)
			if (var_[i] >= 0 && graph_.what_segment(var_[i]) == FlowGraph::SINK) out[i] = alpha;
		return out;
	}

   private:
	const LabelGraph& g_;
	FlowGraph graph_;
	std::vector<int> var_;
	std::vector<double> u_;
};
}  // namespace

double labellingEnergy(const LabelGraph& g, const std::vector<int>& labels)
{
	double e = 0;
	for (int i = 0; i < g.num_nodes; ++i) e += g.cost(i, labels[i]);
	for (const auto& ed : g.edges)
		if (labels[ed.a] != labels[ed.b]) e += ed.weight;
	return e;
}

std::vector<int> unaryArgmin(const LabelGraph& g)
{
	std::vector<int> labels(g.num_nodes, 0);
	for (int i = 0; i < g.num_nodes; ++i)
		for (int l = 1; l < g.num_labels; ++l)
			if (g.cost(i, l) < g.cost(i, labels[i])) labels[i] = l;
	return labels;
}

ExpansionStats alphaExpansion(const LabelGraph& g, std::vector<int>& labels, int max_cycles, const std::vector<std::vector<int>>& label_nodes)
{
	checkProblem(g, labels);
	if (!label_nodes.empty() && label_nodes.size() != static_cast<size_t>(g.num_labels))
		throw std::invalid_argument("alphaExpansion: label_nodes needs one list per label");
	for (const auto& ln : label_nodes)
		for (int i : ln)
			if (i < 0 || i >= g.num_nodes) throw std::invalid_argument("alphaExpansion: label_nodes entry " + std::to_string(i) + " out of range");
	ExpansionStats st;
	st.initial_energy = st.final_energy = labellingEnergy(g, labels);
	if (g.num_nodes == 0 || g.num_labels == 1) return st;
	ExpansionMove move(g);
	for (; st.cycles < max_cycles;)
	{
		++st.cycles;
		bool improved = false;
		for (int alpha = 0; alpha < g.num_labels; ++alpha)
		{
			if (!label_nodes.empty() && label_nodes[alpha].empty()) continue;
			auto proposal = move.propose(labels, alpha, label_nodes.empty() ? nullptr : &label_nodes[alpha]);
			const double e = labellingEnergy(g, proposal);
			if (e < st.final_energy - 1e-12 * std::max(1.0, std::abs(st.final_energy)))
			{
				labels.swap(proposal);
				st.final_energy = e;
				++st.moves;
				improved = true;
			}
		}
		if (!improved) break;
	}
	return st;
}

}  // namespace lsm::stereo
