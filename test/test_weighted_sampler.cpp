// This file is part of the beem module. See README.md at the top of the repository.
//
// Frequency tests of the P_in-weighted sampler against its weights.
#include "test_precomp.hpp"

// The sampler is internal to the library (its symbols are hidden): its source is compiled into the
// test.
#include "../src/weighted_sampler.cpp"

namespace opencv_test {
namespace {

using cv::beem::detail::WeightedSampler;

// The chi-square quantile of probability 1 - 1e-3 for @p dof degrees of freedom (Wilson and
// Hilferty's cube-root normal approximation; z is the normal quantile of 1 - 1e-3).
double chiSquareBound(int dof) {
    const double z = 3.0902, a = 2.0 / (9.0 * dof);
    return dof * std::pow(1 - a + z * std::sqrt(a), 3);
}

// Pearson's statistic of @p counts against @p expected probabilities of the same cells (p > 0).
double chiSquare(const std::vector<double>& counts, const std::vector<double>& expected, double total) {
    double x2 = 0;
    for (size_t i = 0; i < counts.size(); i++) {
        const double e = expected[i] * total;
        x2 += (counts[i] - e) * (counts[i] - e) / e;
    }
    return x2;
}

// The set drawn from, as the search passes it: item numbers that index a weight vector over all
// correspondences (the others' weights must not matter).
const std::vector<int> kItems = {7, 2, 9, 4, 0, 5};
std::vector<double> allWeights() {
    std::vector<double> w(10, 100.0);  // items not in the set
    const double set[] = {1.0, 2.0, 3.0, 0.5, 4.0, 1.5};
    for (size_t i = 0; i < kItems.size(); i++) w[kItems[i]] = set[i];
    return w;
}
std::vector<double> itemProbabilities(const std::vector<double>& w) {
    std::vector<double> p;
    double sum = 0;
    for (int item : kItems) sum += w[item];
    for (int item : kItems) p.push_back(w[item] / sum);
    return p;
}
int position(int item) { return (int)(std::find(kItems.begin(), kItems.end(), item) - kItems.begin()); }

TEST(BEEM_WeightedSampler, single_draws_follow_the_weights) {
    // One item per call: draws with replacement across calls, each with probability w_i / sum w.
    const std::vector<double> w = allWeights(), p = itemProbabilities(w);
    WeightedSampler sampler;
    sampler.reset(kItems, w);
    RNG rng(12345);
    const int draws = 60000;
    std::vector<double> counts(kItems.size(), 0);
    std::vector<int> out;
    for (int k = 0; k < draws; k++) {
        out.clear();
        sampler.draw(rng, 1, out);
        ASSERT_EQ(1u, out.size());
        const int pos = position(out[0]);
        ASSERT_LT(pos, (int)kItems.size()) << "item " << out[0] << " is not in the set";
        counts[pos]++;
    }
    const double x2 = chiSquare(counts, p, draws);
    EXPECT_LT(x2, chiSquareBound((int)kItems.size() - 1)) << "counts " << Mat(counts).t();
}

TEST(BEEM_WeightedSampler, samples_without_replacement_follow_successive_weighted_draws) {
    // Two distinct items per call: the ordered pair (i, j) has probability p_i p_j / (1 - p_i),
    // the first a weighted draw from the set, the second one from the rest.
    const std::vector<double> w = allWeights(), p = itemProbabilities(w);
    const int n = (int)kItems.size();
    WeightedSampler sampler;
    sampler.reset(kItems, w);
    RNG rng(777);
    const int samples = 60000;
    std::vector<double> counts(n * n, 0), expected(n * n, 0);
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++)
            if (i != j) expected[i * n + j] = p[i] * p[j] / (1 - p[i]);
    std::vector<int> out;
    for (int k = 0; k < samples; k++) {
        out.clear();
        sampler.draw(rng, 2, out);
        ASSERT_EQ(2u, out.size());
        const int a = position(out[0]), b = position(out[1]);
        ASSERT_LT(a, n);
        ASSERT_LT(b, n);
        ASSERT_NE(a, b) << "an item twice in one sample";
        counts[a * n + b]++;
    }
    std::vector<double> c, e;  // the n (n - 1) cells of distinct pairs
    for (int i = 0; i < n * n; i++)
        if (expected[i] > 0) {
            c.push_back(counts[i]);
            e.push_back(expected[i]);
        }
    EXPECT_LT(chiSquare(c, e, samples), chiSquareBound(n * (n - 1) - 1));

    // A whole-set sample is a permutation: every item exactly once.
    out.clear();
    sampler.draw(rng, n, out);
    std::vector<int> sorted = out, items = kItems;
    std::sort(sorted.begin(), sorted.end());
    std::sort(items.begin(), items.end());
    EXPECT_EQ(items, sorted);
}

TEST(BEEM_WeightedSampler, zero_weights_are_never_drawn_and_all_zero_is_uniform) {
    std::vector<double> w = allWeights();
    w[kItems[1]] = 0;
    WeightedSampler sampler;
    sampler.reset(kItems, w);
    RNG rng(99);
    std::vector<int> out;
    for (int k = 0; k < 20000; k++) sampler.draw(rng, 2, out);
    EXPECT_EQ(0, (int)std::count(out.begin(), out.end(), kItems[1]));

    for (int item : kItems) w[item] = 0;
    sampler.reset(kItems, w);
    const int draws = 30000;
    std::vector<double> counts(kItems.size(), 0);
    for (int k = 0; k < draws; k++) {
        out.clear();
        sampler.draw(rng, 1, out);
        counts[position(out[0])]++;
    }
    const std::vector<double> uniform(kItems.size(), 1.0 / kItems.size());
    EXPECT_LT(chiSquare(counts, uniform, draws), chiSquareBound((int)kItems.size() - 1));
}

}  // namespace
}  // namespace opencv_test
