// This file is part of the beem module. See README.md at the top of the repository.
//
// The points-only overload of findFundamentalMatBEEM (seven-point samples instead of 2-SIFT ones),
// and the keypoint overload's fall-back to it for keypoints without orientation or size.
#include <iostream>

#include "test_accuracy_common.hpp"
#include "test_precomp.hpp"

namespace opencv_test {
namespace {

TwoViewCase generalScene(double inlierRate, int n, uint64 seed) {
    SyntheticSceneParams p;
    p.kind = SCENE_GENERAL;
    p.inlierRate = inlierRate;
    p.degenerateShare = 0;
    p.numCorrespondences = n;
    p.seed = seed;
    return usableSubset(makeSyntheticScene(p));
}

void centres(const TwoViewCase& c, std::vector<Point2f>& p1, std::vector<Point2f>& p2) {
    p1.clear();
    p2.clear();
    for (size_t i = 0; i < c.keypoints1.size(); i++) {
        p1.push_back(c.keypoints1[i].pt);
        p2.push_back(c.keypoints2[i].pt);
    }
}

// Points-only BEEM on the centres of @p c (a usableSubset), as a MethodRun for scoreRun.
MethodRun runPoints(const TwoViewCase& c, bool withRatios, int seed, BEEMReport& report) {
    std::vector<Point2f> p1, p2;
    centres(c, p1, p2);
    BEEMParams params;
    params.threshold = kAccuracyThreshold;
    params.maxIterations = kAccuracyMaxIters;
    params.randomSeed = seed;
    MethodRun run;
    const int64 t0 = getTickCount();
    if (withRatios)
        run.F = findFundamentalMatBEEM(p1, p2, c.ratios, run.mask, params, report);
    else
        run.F = findFundamentalMatBEEM(p1, p2, noArray(), run.mask, params, report);
    run.milliseconds = 1000.0 * (double)(getTickCount() - t0) / getTickFrequency();
    run.iterations = report.iterations;
    return run;
}

TEST(BEEM_PointsOnly, general_scenes_with_and_without_ratios) {
    for (int withRatios = 0; withRatios < 2; withRatios++) {
        int successes = 0, runs = 0;
        for (double rate : {0.4, 0.55, 0.7}) {
            for (int s = 0; s < 4; s++) {
                const TwoViewCase c = generalScene(rate, 300, 1300 + 10 * (int)(rate * 100) + s);
                BEEMReport report;
                const MethodRun run = runPoints(c, withRatios != 0, s, report);
                const std::string where = format("rate %g seed %d ratios %d", rate, s, withRatios);
                ASSERT_FALSE(run.F.empty()) << where;
                expectValidBeemModel(c, run.F, run.mask, kAccuracyThreshold);
                EXPECT_EQ(BEEMReport::SAMPLE_POINTS, report.sampleKind) << where;
                EXPECT_EQ(report.inliers, countNonZero(run.mask)) << where;
                EXPECT_EQ((int)c.ratios.size(), report.usedCorrespondences) << where;
                if (!withRatios) {
                    EXPECT_EQ(-1, report.estimatedInlierRate) << where;
                }
                EXPECT_LE(report.iterations, kAccuracyMaxIters) << where;
                successes += isSuccess(c, run.mask);
                runs++;
            }
        }
        EXPECT_GE(successes, runs - 1) << "with ratios: " << withRatios;
    }
}

TEST(BEEM_PointsOnly, accepts_the_layouts_of_findFundamentalMat) {
    const TwoViewCase c = generalScene(0.5, 200, 1400);
    std::vector<Point2f> p1, p2;
    centres(c, p1, p2);
    BEEMParams params;
    params.randomSeed = 3;
    Mat m0;
    const Mat F0 = findFundamentalMatBEEM(p1, p2, c.ratios, m0, params);
    ASSERT_FALSE(F0.empty());
    // N x 2 CV_32F, N x 1 2-channel CV_64F, 1 x N 2-channel, std::vector<Point2d>: the same points.
    Mat n2 = Mat(p1).reshape(1), n2b = Mat(p2).reshape(1);
    Mat d1, d2;
    Mat(p1).convertTo(d1, CV_64FC2);
    Mat(p2).convertTo(d2, CV_64FC2);
    std::vector<Point2d> v1(p1.begin(), p1.end()), v2(p2.begin(), p2.end());
    Mat m;
    EXPECT_EQ(0, cvtest::norm(F0, findFundamentalMatBEEM(n2, n2b, c.ratios, m, params), NORM_INF));
    EXPECT_EQ(0, cvtest::norm(m0, m, NORM_INF));
    EXPECT_EQ(0, cvtest::norm(F0, findFundamentalMatBEEM(d1, d2, c.ratios, m, params), NORM_INF));
    EXPECT_EQ(0, cvtest::norm(F0, findFundamentalMatBEEM(d1.t(), d2.t(), c.ratios, m, params), NORM_INF));
    EXPECT_EQ(0, cvtest::norm(F0, findFundamentalMatBEEM(v1, v2, c.ratios, m, params), NORM_INF));
    // A std::vector<KeyPoint> still picks the keypoint overload (2-SIFT samples).
    BEEMReport report;
    findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, noArray(), params, report);
    EXPECT_EQ(BEEMReport::SAMPLE_2SIFT, report.sampleKind);
}

TEST(BEEM_PointsOnly, deterministic_for_a_fixed_seed) {
    const TwoViewCase c = generalScene(0.45, 300, 1500);
    std::vector<Point2f> p1, p2;
    centres(c, p1, p2);
    BEEMParams params;
    params.randomSeed = 17;
    for (int withRatios = 0; withRatios < 2; withRatios++) {
        BEEMReport r1, r2;
        Mat m1, m2;
        const uint64 before = theRNG().state;
        Mat F1 = findFundamentalMatBEEM(p1, p2, withRatios ? Mat(c.ratios) : Mat(), m1, params, r1);
        Mat F2 = findFundamentalMatBEEM(p1, p2, withRatios ? Mat(c.ratios) : Mat(), m2, params, r2);
        EXPECT_EQ(before, theRNG().state);
        ASSERT_FALSE(F1.empty());
        EXPECT_EQ(0, cvtest::norm(F1, F2, NORM_INF));
        EXPECT_EQ(0, cvtest::norm(m1, m2, NORM_INF));
        EXPECT_EQ(r1.iterations, r2.iterations);
    }
}

TEST(BEEM_PointsOnly, keypoints_without_orientation_or_size_fall_back_to_point_samples) {
    const TwoViewCase c = generalScene(0.5, 300, 1600);
    BEEMParams params;
    BEEMReport sift;
    findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, noArray(), params, sift);
    EXPECT_EQ(BEEMReport::SAMPLE_2SIFT, sift.sampleKind);
    std::vector<Point2f> p1, p2;
    centres(c, p1, p2);
    Mat pointsMask;
    BEEMReport points;
    const Mat pointsF = findFundamentalMatBEEM(p1, p2, c.ratios, pointsMask, params, points);
    for (int variant = 0; variant < 3; variant++) {
        TwoViewCase k = c;
        for (size_t i = 0; i < k.keypoints1.size(); i++) {
            if (variant == 0) k.keypoints1[i].angle = -1;            // detectors without orientation
            if (variant == 1) k.keypoints2[i].size = 0;              // no size
            if (variant == 2 && i == 5) k.keypoints2[i].angle = -1;  // one is enough
        }
        BEEMReport report;
        Mat mask;
        const Mat F = findFundamentalMatBEEM(k.keypoints1, k.keypoints2, k.ratios, mask, params, report);
        ASSERT_FALSE(F.empty()) << "variant " << variant;
        EXPECT_EQ(BEEMReport::SAMPLE_POINTS, report.sampleKind) << "variant " << variant;
        expectValidBeemModel(k, F, mask, params.threshold);
        EXPECT_TRUE(isSuccess(k, mask)) << "variant " << variant;
        // The same search as the points-only overload on the centres.
        EXPECT_EQ(0, cvtest::norm(pointsF, F, NORM_INF)) << "variant " << variant;
        EXPECT_EQ(points.iterations, report.iterations) << "variant " << variant;
    }
}

TEST(BEEM_PointsOnly, bad_input_throws_naming_the_argument) {
    std::vector<Point2f> p1(10, Point2f(10, 10)), p2 = p1;
    for (int i = 0; i < 10; i++) p1[i].x = p2[i].y = (float)i;
    std::vector<float> r(10, 0.5f);
    std::vector<Point2f> shorter(p2.begin(), p2.end() - 1);
    expectThrowNaming([&] { findFundamentalMatBEEM(p1, shorter, r); }, "points2");
    expectThrowNaming([&] { findFundamentalMatBEEM(p1, p2, std::vector<float>(9, 0.5f)); }, "ratios");
    std::vector<float> bad = r;
    bad[4] = std::numeric_limits<float>::quiet_NaN();
    expectThrowNaming([&] { findFundamentalMatBEEM(p1, p2, bad); }, "ratios[4]");
    std::vector<Point2f> nan = p1;
    nan[3].y = std::numeric_limits<float>::quiet_NaN();
    expectThrowNaming([&] { findFundamentalMatBEEM(nan, p2, r); }, "points1[3]");
    nan = p2;
    nan[7].x = std::numeric_limits<float>::infinity();
    expectThrowNaming([&] { findFundamentalMatBEEM(p1, nan, noArray()); }, "points2[7]");
    // Wrong types: integer points, three coordinates, three channels.
    expectThrowNaming([&] { findFundamentalMatBEEM(Mat(10, 2, CV_32S, Scalar(1)), p2, r); }, "points1");
    expectThrowNaming([&] { findFundamentalMatBEEM(p1, Mat(10, 3, CV_32F, Scalar(1)), r); }, "points2");
    expectThrowNaming([&] { findFundamentalMatBEEM(Mat(10, 1, CV_64FC3, Scalar(1)), p2, r); }, "points1");
    expectThrowNaming([&] { findFundamentalMatBEEM(p1, p2, std::vector<int>(10, 0)); }, "ratios");
    BEEMParams params;
    params.threshold = -1;
    expectThrowNaming([&] { findFundamentalMatBEEM(p1, p2, r, noArray(), params); }, "threshold");
}

TEST(BEEM_PointsOnly, too_few_points_give_an_empty_Mat) {
    std::vector<Point2f> p1(6), p2(6);
    for (int i = 0; i < 6; i++) p1[i] = p2[i] = Point2f((float)i, (float)(i * i));
    Mat mask;
    BEEMReport report;
    EXPECT_TRUE(findFundamentalMatBEEM(p1, p2, noArray(), mask, BEEMParams(), report).empty());
    ASSERT_EQ(6, mask.rows);
    EXPECT_EQ(0, countNonZero(mask));
    EXPECT_EQ(BEEMReport::STOP_NONE, report.stopReason);
    EXPECT_TRUE(
        findFundamentalMatBEEM(std::vector<Point2f>(), std::vector<Point2f>(), noArray(), mask).empty());
}

TEST(BEEM_PointsOnly, all_wrong_matches_give_an_empty_Mat) {
    SyntheticSceneParams p;
    p.kind = SCENE_GENERAL;
    p.inlierRate = 0;
    p.degenerateShare = 0;
    p.numCorrespondences = 300;
    for (int s = 0; s < 3; s++) {
        p.seed = 1700 + s;
        const TwoViewCase c = usableSubset(makeSyntheticScene(p));
        BEEMReport report;
        const MethodRun run = runPoints(c, true, s, report);
        EXPECT_TRUE(run.F.empty()) << "seed " << s;
        EXPECT_EQ(0, countNonZero(run.mask));
    }
}

// Points-only BEEM against USAC_DEFAULT on the same point correspondences (accuracy only; the times
// are printed, not checked).
struct Comparison {
    int runs = 0, beemSuccess = 0, usacSuccess = 0;
    double beemInliers = 0, usacInliers = 0, beemMs = 0, usacMs = 0;
    void add(const TwoViewCase& c, int seed) {
        BEEMReport report;
        const MethodRun beem = runPoints(c, true, seed, report);
        expectValidBeemModel(c, beem.F, beem.mask, kAccuracyThreshold);
        const MethodRun usac = runMethod(c, METHOD_USAC_DEFAULT, kAccuracyThreshold, kAccuracyMaxIters, seed);
        const CaseScore b = scoreRun(c, beem), u = scoreRun(c, usac);
        runs++;
        beemSuccess += b.success;
        usacSuccess += u.success;
        beemInliers += b.inliersFound;
        usacInliers += u.inliersFound;
        beemMs += beem.milliseconds;
        usacMs += usac.milliseconds;
    }
    void print(const std::string& name) const {
        std::cout << name << ": points-only BEEM " << beemSuccess << " / " << runs << " successes, "
                  << beemInliers / runs << " labelled inliers, " << beemMs / runs << " ms; USAC_DEFAULT "
                  << usacSuccess << " / " << runs << ", " << usacInliers / runs << ", " << usacMs / runs
                  << " ms (mean per run)\n";
    }
};

TEST(BEEM_PointsOnly, aloe_as_accurate_as_USAC_DEFAULT) {
    const TwoViewCase c = usableSubset(aloeCase());
    Comparison cmp;
    for (int seed = 0; seed < 3; seed++) cmp.add(c, seed);
    cmp.print("aloe");
    // Measured: 3 of 3 each, 2732 labelled inliers against 2679.
    EXPECT_GE(cmp.beemSuccess, cmp.usacSuccess);
    EXPECT_GE(cmp.beemInliers, cmp.usacInliers);
}

TEST(BEEM_PointsOnly, chessboard_rig_as_accurate_as_USAC_DEFAULT) {
    const ChessboardRig& rig = chessboardRig();
    ASSERT_GE(rig.pairs.size(), 10u);
    Comparison cmp;
    for (size_t k = 0; k < rig.pairs.size(); k++) {
        const TwoViewCase c = usableSubset(makeChessboardCase(rig, k));
        for (int seed = 0; seed < 3; seed++) cmp.add(c, seed);
    }
    cmp.print("chessboard rig");
    EXPECT_GE(cmp.beemSuccess, cmp.usacSuccess);
    // Measured: 39 of 39 each, 146.6 labelled inliers per run against 147.0. BEEM counts supporters
    // where USAC_DEFAULT scores residuals (MSAC): on two pairs BEEM's S_best is a few members larger
    // than USAC's but holds 10-20 fewer labelled inliers (it gains as many on another pair).
    EXPECT_GE(cmp.beemInliers, 0.98 * cmp.usacInliers);
}

}  // namespace
}  // namespace opencv_test
