// Alpha-expansion against the brute-force minimum energy on small random graphs.
#include <gtest/gtest.h>

#include <random>

#include "lsm/stereo/AlphaExpansion.h"

namespace lsm::stereo
{
namespace
{
LabelGraph randomGraph(int nodes, int labels, double unary_scale, double pair_scale, uint32_t seed)
{
	std::mt19937 rng(seed);
	std::uniform_real_distribution<double> u(0, 1);
	LabelGraph g;
	g.num_nodes = nodes;
	g.num_labels = labels;
	for (int i = 0; i < nodes * labels; ++i) g.unary.push_back(unary_scale * u(rng));
	for (int a = 0; a < nodes; ++a)
		for (int b = a + 1; b < nodes; ++b)
			if (u(rng) < 0.5) g.edges.push_back({a, b, pair_scale * u(rng)});
	return g;
}

/** Exhaustive minimum over all num_labels^num_nodes labellings. */
double bruteForceMinimum(const LabelGraph& g)
{
	std::vector<int> l(g.num_nodes, 0);
	double best = labellingEnergy(g, l);
	while (true)
	{
		int i = 0;
		while (i < g.num_nodes && ++l[i] == g.num_labels) l[i++] = 0;
		if (i == g.num_nodes) break;
		best = std::min(best, labellingEnergy(g, l));
	}
	return best;
}
}  // namespace

TEST(AlphaExpansion, WithinFactorTwoOfBruteForceAndLocalMinimum)
{
	int equal = 0;
	for (uint32_t seed = 0; seed < 40; ++seed)
	{
		const auto g = randomGraph(7, 3, 10, 6, seed);
		const double opt = bruteForceMinimum(g);
		auto labels = unaryArgmin(g);
		const auto st = alphaExpansion(g, labels, 20);
		EXPECT_NEAR(st.final_energy, labellingEnergy(g, labels), 1e-9);
		EXPECT_LE(st.final_energy, st.initial_energy + 1e-12);
		EXPECT_GE(st.final_energy, opt - 1e-9) << "seed " << seed;
		EXPECT_LE(st.final_energy, 2 * opt + 1e-9) << "seed " << seed;
		equal += std::abs(st.final_energy - opt) < 1e-9;
		auto again = labels;  // a local minimum: no further expansion helps
		EXPECT_EQ(alphaExpansion(g, again, 5).moves, 0) << "seed " << seed;
		EXPECT_EQ(again, labels);
	}
	EXPECT_GE(equal, 30);  // expansion is near-optimal on such small graphs
}

TEST(AlphaExpansion, ExactOnEasyCases)
{
	for (uint32_t seed = 0; seed < 10; ++seed)
	{
		// two labels: one expansion move is an exact binary graph cut
		auto g2 = randomGraph(9, 2, 10, 8, 100 + seed);
		auto l2 = unaryArgmin(g2);
		EXPECT_NEAR(alphaExpansion(g2, l2, 10).final_energy, bruteForceMinimum(g2), 1e-9) << "seed " << seed;
		// no smoothness: the unary argmin is optimal and expansion keeps it
		auto g0 = randomGraph(6, 4, 10, 0, 200 + seed);
		auto l0 = unaryArgmin(g0);
		EXPECT_NEAR(alphaExpansion(g0, l0, 10).final_energy, bruteForceMinimum(g0), 1e-9);
	}
	// strong smoothness on a chain: all nodes take the label with the smallest unary sum (brute force: 0 + 3 + 1 = 4 for label 1)
	LabelGraph g;
	g.num_nodes = 3;
	g.num_labels = 3;
	g.unary = {0, 1, 5, 5, 2, 0, 5, 1, 9};
	g.edges = {{0, 1, 100}, {1, 2, 100}};
	std::vector<int> l = unaryArgmin(g);  // {0, 2, 1}: E = 0 + 0 + 1 + 200
	EXPECT_EQ(l, (std::vector<int>{0, 2, 1}));
	const auto st = alphaExpansion(g, l, 10);
	EXPECT_EQ(l, (std::vector<int>{1, 1, 1}));
	EXPECT_DOUBLE_EQ(st.final_energy, 4.0);
	EXPECT_DOUBLE_EQ(bruteForceMinimum(g), 4.0);
}

TEST(AlphaExpansion, RejectsBadInput)
{
	LabelGraph g;
	g.num_nodes = 2;
	g.num_labels = 2;
	g.unary = {0, 1, 1, 0};
	std::vector<int> l = {0, 5};
	EXPECT_THROW(alphaExpansion(g, l), std::invalid_argument);
	l = {0, 1};
	g.edges = {{0, 1, -1}};
	EXPECT_THROW(alphaExpansion(g, l), std::invalid_argument);
	g.edges = {{0, 1, 1}};
	g.unary.pop_back();
	EXPECT_THROW(alphaExpansion(g, l), std::invalid_argument);
	LabelGraph empty;
	empty.num_labels = 1;
	std::vector<int> none;
	EXPECT_EQ(alphaExpansion(empty, none).final_energy, 0.0);
}

}  // namespace lsm::stereo
