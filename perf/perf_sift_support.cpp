// This file is part of the beem module. See README.md at the top of the repository.
//
// Scoring one hypothesis: SiftSupport::count over N correspondences, the inner loop of every sample.
#include "perf_cases.hpp"
#include "perf_precomp.hpp"

namespace opencv_test {

namespace {
enum { HYPOTHESIS_TRUE_F = 0, HYPOTHESIS_RANDOM_PAIR = 1 };
}  // namespace

CV_ENUM(Hypothesis, HYPOTHESIS_TRUE_F, HYPOTHESIS_RANDOM_PAIR)

namespace {

typedef tuple<int, Hypothesis> N_Hypothesis;
typedef perf::TestBaseWithParam<N_Hypothesis> SiftSupportScoring;

// Two models, because the cost depends on the model: a correspondence whose centre fails is rejected
// before its three other points are tested. The true F keeps most inliers to the end; a model from
// a random pair is what the search scores most of the time.
PERF_TEST_P(SiftSupportScoring, count,
            testing::Combine(testing::Values(300, 3000, 10000), Hypothesis::all())) {
    const int n = get<0>(GetParam());
    const TwoViewCase& c = perfScene(n, 0.4, 0.0);
    const BEEMParams defaults;
    Matx33d F(c.F);
    if (get<1>(GetParam()) == HYPOTHESIS_RANDOM_PAIR) {
        RNG rng(3);
        int a = 0, b = 0;
        do {
            a = rng.uniform(0, n);
            b = rng.uniform(0, n);
        } while (a == b || !fundamentalFromTwoSift(c.keypoints1[a], c.keypoints2[a], c.keypoints1[b],
                                                   c.keypoints2[b], defaults.pointOffset, F));
    }
    const SiftSupport support(c.keypoints1, c.keypoints2, defaults.threshold, defaults.pointOffset);
    int supporters = 0;

    TEST_CYCLE() supporters = support.count(F);

    ASSERT_GE(supporters, 0);
    ASSERT_LE(supporters, n);
    if (get<1>(GetParam()) == HYPOTHESIS_TRUE_F) {
        ASSERT_GT(supporters, n / 10) << "most inliers support the true F";
    }
    SANITY_CHECK_NOTHING();
}

}  // namespace
}  // namespace opencv_test
