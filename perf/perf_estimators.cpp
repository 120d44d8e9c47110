// This file is part of the beem module. See README.md at the top of the repository.
//
// The whole estimators on the synthetic grid of issue #5: N x inlier rate x degenerate share, BEEM
// and cv::findFundamentalMat with the USAC and RANSAC flags it is compared with, all with the same
// threshold, iteration cap and input (the correspondences with ratio <= 0.8).
#include <opencv2/calib3d.hpp>

#include "perf_cases.hpp"
#include "perf_precomp.hpp"

namespace opencv_test {

CV_ENUM(FundamentalMethod, USAC_DEFAULT, USAC_ACCURATE, USAC_MAGSAC, USAC_PROSAC, FM_RANSAC)

namespace {

const double kThreshold = 1.5;  // px, Sampson for BEEM and all USAC flags alike
const int kMaxIters = 10000;

#define BEEM_PERF_SIZES testing::Values(100, 300, 1000, 3000, 10000)
#define BEEM_PERF_RATES testing::Values(0.1, 0.2, 0.4, 0.7)
#define BEEM_PERF_SHARES testing::Values(0.0, 0.7)

/** An empty result is allowed (no model found); anything else must be one F: a single 3x3 CV_64F
    matrix (not the stacked solutions FM_7POINT can return), finite, not zero, rank 2. */
void checkFundamental(const Mat& F) {
    if (F.empty()) return;
    ASSERT_EQ(3, F.rows) << "one 3x3 matrix expected";
    ASSERT_EQ(3, F.cols);
    ASSERT_EQ(CV_64F, F.type());
    ASSERT_TRUE(checkRange(F)) << "finite entries";
    Mat w;
    SVD::compute(F, w, SVD::NO_UV);
    ASSERT_GT(w.at<double>(0), 0) << "non-zero";
    // The relative tolerance admits the rounding of an SVD-based rank-2 projection, not a rank-3 F.
    ASSERT_LE(w.at<double>(2), 1e-6 * w.at<double>(0)) << "rank 2, singular values " << w.t();
}

typedef tuple<int, double, double> N_InlierRate_DegenerateShare;
typedef perf::TestBaseWithParam<N_InlierRate_DegenerateShare> Synthetic;

PERF_TEST_P(Synthetic, findFundamentalMatBEEM,
            testing::Combine(BEEM_PERF_SIZES, BEEM_PERF_RATES, BEEM_PERF_SHARES)) {
    const int n = get<0>(GetParam());
    const double inlierRate = get<1>(GetParam());
    const TwoViewCase& c = perfCase(n, inlierRate, get<2>(GetParam()));
    BEEMParams params;
    params.threshold = kThreshold;
    params.maxIterations = kMaxIters;
    Mat F, mask;

    TEST_CYCLE() F = findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, mask, params);

    ASSERT_NO_FATAL_FAILURE(checkFundamental(F));
    // From 20% inliers up, the synthetic scenes are well inside what BEEM is meant to solve.
    if (inlierRate >= 0.2) {
        ASSERT_FALSE(F.empty()) << "BEEM found no model";
    }
    SANITY_CHECK_NOTHING();
}

typedef tuple<int, double, double, FundamentalMethod> N_InlierRate_DegenerateShare_Method;
typedef perf::TestBaseWithParam<N_InlierRate_DegenerateShare_Method> Synthetic_Method;

PERF_TEST_P(Synthetic_Method, findFundamentalMat,
            testing::Combine(BEEM_PERF_SIZES, BEEM_PERF_RATES, BEEM_PERF_SHARES, FundamentalMethod::all())) {
    const TwoViewCase& c = perfCase(get<0>(GetParam()), get<1>(GetParam()), get<2>(GetParam()));
    const int method = get<3>(GetParam());
    // The same input as the accuracy tests give each method (PROSAC's ranked by ratio, the side
    // information BEEM's prior uses); the case is already the usable subset.
    std::vector<int> index;
    std::vector<Point2f> points1, points2;
    methodInput(c, 1.0, method == USAC_PROSAC, index, points1, points2);
    Mat F, mask;

    // cv::theRNG() is reset before every sample by the harness, so FM_RANSAC repeats exactly.
    TEST_CYCLE() F = findFundamentalMat(points1, points2, method, kThreshold, 0.99, kMaxIters, mask);

    ASSERT_NO_FATAL_FAILURE(checkFundamental(F));
    SANITY_CHECK_NOTHING();
}

}  // namespace
}  // namespace opencv_test
