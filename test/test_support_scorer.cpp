// This file is part of the beem module. See README.md at the top of the repository.
//
// The support count and the sequential test of SupportScorer on correspondences with a known F.
#include "test_precomp.hpp"

// The scorer is internal to the library (its symbols are hidden): its sources are compiled into
// the test.
#include "../src/sampson_margins.cpp"
#include "../src/support_scorer.cpp"

namespace opencv_test {
namespace {

using cv::beem::detail::SiftCorrespondence;
using cv::beem::detail::SupportScorer;

const double kLogA = std::log(1000.0);

// F of a rectified pair whose second view is shifted by @p d rows: x2^T F x1 = y1 - y2 - d.
Eigen::Matrix3d rowShift(double d) {
    Eigen::Matrix3d F;
    F << 0, 0, 0, 0, 0, -1, 0, 1, -d;
    return F;
}

// Point correspondences in a 640 x 480 image: the first @p inliers on the rows of rowShift(0),
// the others with an unrelated second point.
std::vector<SiftCorrespondence> rectifiedPairs(int n, int inliers, uint64 seed) {
    RNG rng(seed);
    std::vector<SiftCorrespondence> corr(n);
    for (int i = 0; i < n; i++) {
        SiftCorrespondence& c = corr[i];
        c.v1.x = rng.uniform(0.0, 640.0);
        c.v1.y = rng.uniform(0.0, 480.0);
        c.v2.x = rng.uniform(0.0, 640.0);
        c.v2.y = i < inliers ? c.v1.y + rng.uniform(-0.5, 0.5) : rng.uniform(0.0, 480.0);
        c.offThreshold2 = 1;  // l = 0: the extra points are the centre
    }
    return corr;
}

TEST(BEEM_SupportScorer, counts_the_centres_within_the_threshold) {
    const std::vector<SiftCorrespondence> corr = rectifiedPairs(1000, 200, 1);
    const SupportScorer scorer(corr, 1.5, true);
    std::vector<int> members;
    const int support = scorer.score(rowShift(0), &members);
    // Every inlier, and the outliers that fall within 1.5 px of their row by chance (|y1 - y2| is
    // the Sampson distance times sqrt(2) here).
    int expected = 0;
    for (const SiftCorrespondence& c : corr) expected += std::abs(c.v1.y - c.v2.y) / std::sqrt(2.0) <= 1.5;
    EXPECT_EQ(expected, support);
    EXPECT_EQ((size_t)support, members.size());
    for (int i = 0; i < 200; i++) EXPECT_TRUE(std::binary_search(members.begin(), members.end(), i)) << i;
}

TEST(BEEM_SupportScorer, sequential_test_rejects_a_wrong_model_where_it_can) {
    const std::vector<SiftCorrespondence> corr = rectifiedPairs(1000, 200, 2);
    const SupportScorer scorer(corr, 1.5, true);
    // Against a support rate of 20% (the true model's), the test passes the true model and
    // rejects one 200 rows off, whose support is chance (about 0.4% of the correspondences).
    EXPECT_TRUE(scorer.sequentialTest(rowShift(0), 0.2, 0.1, kLogA));
    EXPECT_FALSE(scorer.sequentialTest(rowShift(200), 0.2, 0.1, kLogA));
    EXPECT_FALSE(scorer.sequentialTest(rowShift(200), 0.05, 0.025, kLogA));
}

TEST(BEEM_SupportScorer, sequential_test_passes_where_no_count_could_reject) {
    // At a rate of 0.1%, even 1000 inconsistent correspondences in a row weigh 1000 * log(0.9995 /
    // 0.999) = 0.5 for "bad", short of log(1000): the test cannot reject and passes the model (as
    // after a pass over all of C), the wrong one too. The search then scores it.
    const std::vector<SiftCorrespondence> corr = rectifiedPairs(1000, 200, 3);
    const SupportScorer scorer(corr, 1.5, true);
    ASSERT_LT(1000 * std::log((1 - 0.0005) / (1 - 0.001)), kLogA);
    EXPECT_TRUE(scorer.sequentialTest(rowShift(200), 0.001, 0.0005, kLogA));
    // A non-finite model is rejected whatever the rate.
    Eigen::Matrix3d bad = rowShift(0);
    bad(0, 0) = std::numeric_limits<double>::quiet_NaN();
    EXPECT_FALSE(scorer.sequentialTest(bad, 0.001, 0.0005, kLogA));
}

TEST(BEEM_SupportScorer, centre_candidates_are_the_float_bounds_as_bits) {
    // The sparse blocks of a count read the float pass's verdicts as bits, eight at a time where
    // the CPU has AVX2 (CTest runs this test once more without it). They must be the verdicts of
    // centreBounds for every point of a block of any size up to 64, the last one of C included,
    // NaN as a candidate, and no bit at or past the block's size.
    using cv::beem::detail::FloatModel;
    RNG rng(11);
    int candidatesSeen = 0, acceptedSeen = 0, nanSeen = 0;
    for (int trial = 0; trial < 200; trial++) {
        const int n = trial < 64 ? trial + 1 : rng.uniform(1, 65);
        FloatModel model;
        for (int k = 0; k < 9; k++) model.f[k] = (float)rng.uniform(-1.0, 1.0);
        model.g0 = model.r0 = model.r1 = model.p = 1e-3f;
        float x1[64], y1[64], x2[64], y2[64], lo[64], hi[64];
        for (int i = 0; i < 64; i++) {
            x1[i] = (float)rng.uniform(-1.0, 1.0);
            y1[i] = (float)rng.uniform(-1.0, 1.0);
            x2[i] = (float)rng.uniform(-1.0, 1.0);
            y2[i] = (float)rng.uniform(-1.0, 1.0);
        }
        if (trial % 7 == 0) x2[rng.uniform(0, n)] = std::numeric_limits<float>::quiet_NaN();
        const float thr2 = (float)rng.uniform(0.001, 0.5);
        cv::beem::detail::centreBounds(model, x1, y1, x2, y2, n, thr2, lo, hi);
        uint64_t accepted = ~(uint64_t)0;
        const uint64_t candidates =
            cv::beem::detail::centreCandidates(model, x1, y1, x2, y2, n, thr2, accepted);
        for (int i = 0; i < 64; i++) {
            const bool candidate = (candidates >> i) & 1, accept = (accepted >> i) & 1;
            EXPECT_EQ(i < n && !(hi[i] < 0), candidate) << "n " << n << ", point " << i;
            EXPECT_EQ(i < n && lo[i] > 0, accept) << "n " << n << ", point " << i;
            if (i < n) {
                candidatesSeen += candidate;
                acceptedSeen += accept;
                nanSeen += std::isnan(hi[i]) && candidate;
            }
        }
    }
    // Both verdicts occur, and NaNs were candidates: the comparisons were tested both ways.
    EXPECT_GT(acceptedSeen, 100);
    EXPECT_GT(candidatesSeen, acceptedSeen);
    EXPECT_GT(nanSeen, 10);
}

// Keypoint correspondences (four points each: size 4, extra points 10.5 px out, any angle) of a
// rectified pair: the first @p inliers on the rows of rowShift(0), their second keypoint of the
// first's size, moved by up to @p noise px in y and turned by up to 0.3 rad (its extra points up to
// 3.1 px off the first's); the others unrelated.
std::vector<SiftCorrespondence> rectifiedKeypointPairs(int n, int inliers, double noise, uint64 seed) {
    RNG rng(seed);
    std::vector<SiftCorrespondence> corr(n);
    for (int i = 0; i < n; i++) {
        SiftCorrespondence& c = corr[i];
        const double a1 = rng.uniform(0.0, 2 * CV_PI);
        c.v1.x = rng.uniform(20.0, 620.0);
        c.v1.y = rng.uniform(20.0, 460.0);
        c.v1.l = 10.5;
        c.v1.c = std::cos(a1);
        c.v1.s = std::sin(a1);
        c.v2 = c.v1;
        c.v2.x = c.v1.x - rng.uniform(0.0, 50.0);
        const bool inlier = i < inliers;
        const double a2 = inlier ? a1 + rng.uniform(-0.3, 0.3) : rng.uniform(0.0, 2 * CV_PI);
        c.v2.y = inlier ? c.v1.y + rng.uniform(-noise, noise) : rng.uniform(20.0, 460.0);
        c.v2.c = std::cos(a2);
        c.v2.s = std::sin(a2);
        c.offThreshold2 = 1.5 * 1.5 * 2 * 2;  // threshold * sqrt(s1 s2), s = size / 2
    }
    return corr;
}

TEST(BEEM_SupportScorer, four_point_members_are_the_double_precision_verdicts) {
    // The scorer's single-precision copy of the four points is made four correspondences at a
    // time where SSE2 is available and one at a time for the last |C| mod 4, and must give the
    // verdicts of sampsonMargin in doubles on every point of each member, wherever it sits in C.
    // Noise of up to 2.5 px in y puts many centres and extra points near the 1.5 px thresholds.
    for (int n : {1003, 1001, 64, 3}) {
        const std::vector<SiftCorrespondence> corr = rectifiedKeypointPairs(n, n / 2, 2.5, 20 + n);
        const SupportScorer scorer(corr, 1.5);
        int centresOnlySeen = 0, membersSeen = 0;
        for (double d : {0.0, 0.4, -0.9}) {
            const Eigen::Matrix3d F = rowShift(d);
            double f[9];
            cv::beem::detail::rowMajorCoefficients(F, f);
            std::vector<int> expected;
            for (int i = 0; i < n; i++) {
                const bool centre = cv::beem::detail::siftCentreConsistent(f, corr[i], 1.5 * 1.5);
                const bool all = centre && cv::beem::detail::siftExtraPointsConsistent(f, corr[i]);
                if (all) expected.push_back(i);
                centresOnlySeen += centre && !all;
            }
            std::vector<int> members;
            EXPECT_EQ((int)expected.size(), scorer.score(F, &members)) << "n " << n << ", d " << d;
            EXPECT_EQ(expected, members) << "n " << n << ", d " << d;
            membersSeen += (int)members.size();
        }
        // Both verdicts on the extra points occurred: members, and centres whose other points fail.
        if (n > 64) {
            EXPECT_GT(membersSeen, n / 4) << n;
            EXPECT_GT(centresOnlySeen, n / 20) << n;
        }
    }
}

}  // namespace
}  // namespace opencv_test
