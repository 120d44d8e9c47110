// This file is part of the beem module. See README.md at the top of the repository.
//
// The prior fit: RatioPrior::fitInlierRate (least squares) and fitInlierRateEM (likelihood, the
// default) on the N ratios of a scene, run once per estimate.
#include "perf_cases.hpp"
#include "perf_precomp.hpp"

namespace opencv_test {
namespace {

typedef tuple<int, bool> N_AdaptScale;
typedef perf::TestBaseWithParam<N_AdaptScale> RatioPriorFit;

// With adaptScale (BEEM's default) the fit is repeated over a grid of scales of the inlier density,
// so both settings are timed.
PERF_TEST_P(RatioPriorFit, fitInlierRate,
            testing::Combine(testing::Values(300, 3000, 10000), testing::Bool())) {
    const TwoViewCase& c = perfScene(get<0>(GetParam()), 0.2, 0.7);
    const BEEMParams defaults;
    const Ptr<RatioPrior> prior = RatioPrior::createDefault();  // built once, outside the timing
    const bool adaptScale = get<1>(GetParam());
    const double threshold = defaults.ratioThreshold;
    InlierRateFit fit;

    TEST_CYCLE() fit = prior->fitInlierRate(c.ratios, threshold, defaults.cdfPoints, adaptScale);

    ASSERT_GE(fit.alpha, 0);
    ASSERT_LE(fit.alpha, 1);
    ASSERT_TRUE(std::isfinite(fit.residual));
    SANITY_CHECK_NOTHING();
}

// The likelihood fit BEEM uses by default (BEEMParams::inlierRateByLikelihood).
PERF_TEST_P(RatioPriorFit, fitInlierRateEM,
            testing::Combine(testing::Values(300, 3000, 10000), testing::Bool())) {
    const TwoViewCase& c = perfScene(get<0>(GetParam()), 0.2, 0.7);
    const BEEMParams defaults;
    const Ptr<RatioPrior> prior = RatioPrior::createDefault();
    const bool adaptScale = get<1>(GetParam());
    InlierRateFit fit;

    TEST_CYCLE()
    fit = prior->fitInlierRateEM(c.ratios, defaults.ratioThreshold, defaults.cdfPoints, adaptScale);

    ASSERT_GE(fit.alpha, 0);
    ASSERT_LE(fit.alpha, 1);
    ASSERT_TRUE(std::isfinite(fit.residual));
    SANITY_CHECK_NOTHING();
}

}  // namespace
}  // namespace opencv_test
