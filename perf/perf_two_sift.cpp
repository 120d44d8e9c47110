// This file is part of the beem module. See README.md at the top of the repository.
//
// The 2-SIFT hypothesis: one unconstrained eight-point fit to the four points of each of two SIFT
// correspondences, the model BEEM draws at every sample.
#include "perf_cases.hpp"
#include "perf_precomp.hpp"

namespace opencv_test {
namespace {

typedef perf::TestBaseWithParam<double> InlierRate;

// The inlier rate matters only through how often a pair is degenerate (the solver can return early);
// the pairs are drawn uniformly, as global exploration does.
PERF_TEST_P(InlierRate, fundamentalFromTwoSift, testing::Values(0.1, 0.4)) {
    const TwoViewCase& c = perfScene(300, GetParam(), 0.0);
    const int numPairs = 1000;  // timed as one hypothesis each: per-call time is in microseconds
    const int n = (int)c.keypoints1.size();
    std::vector<std::pair<int, int>> pairs;
    RNG rng(7);
    while ((int)pairs.size() < numPairs) {
        const int a = rng.uniform(0, n), b = rng.uniform(0, n);
        if (a != b) pairs.emplace_back(a, b);
    }
    const double pointOffset = BEEMParams().pointOffset;
    Matx33d F;
    int solved = 0;

    TEST_CYCLE_MULTIRUN(numPairs) {
        const int a = pairs[r].first, b = pairs[r].second;
        solved += fundamentalFromTwoSift(c.keypoints1[a], c.keypoints2[a], c.keypoints1[b], c.keypoints2[b],
                                         pointOffset, F);
    }

    ASSERT_GT(solved, 0) << "random pairs of a synthetic scene are rarely degenerate";
    SANITY_CHECK_NOTHING();
}

}  // namespace
}  // namespace opencv_test
