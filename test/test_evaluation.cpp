// This file is part of the beem module. See README.md at the top of the repository.
//
// Unit tests of the evaluation utilities (evaluation.cpp) on hand-built cases whose scores are known.
#include <set>
#include <sstream>

#include "test_precomp.hpp"

namespace opencv_test {
namespace {

TEST(BEEM_Evaluation, method_names_round_trip) {
    std::set<std::string> names;
    for (int m = 0; m < METHOD_COUNT; m++) {
        const std::string name = methodName(m);
        EXPECT_FALSE(name.empty());
        EXPECT_EQ(m, methodFromName(name)) << name;
        names.insert(name);
    }
    EXPECT_EQ((size_t)METHOD_COUNT, names.size()) << "names must be distinct";
    EXPECT_EQ("BEEM", methodName(METHOD_BEEM));
    EXPECT_EQ("USAC_PROSAC", methodName(METHOD_USAC_PROSAC));
    EXPECT_EQ(METHOD_FM_LMEDS, methodFromName("FM_LMEDS"));
    EXPECT_EQ(-1, methodFromName("usac_default"));
    EXPECT_EQ(-1, methodFromName(""));
    EXPECT_THROW(methodName(-1), cv::Exception);
    EXPECT_THROW(methodName(METHOD_COUNT), cv::Exception);
}

TEST(BEEM_Evaluation, usable_subset_keeps_ratios_up_to_the_threshold_in_order) {
    TwoViewCase c;
    const float ratios[] = {0.1f, 0.9f, 0.75f, 0.80001f, 0.5f, 1.0f};
    for (int i = 0; i < 6; i++) {
        c.keypoints1.push_back(KeyPoint(Point2f((float)i, 0), 2.f));
        c.keypoints2.push_back(KeyPoint(Point2f(0, (float)i), 3.f));
        c.ratios.push_back(ratios[i]);
        c.labels.push_back(i % 3);
    }
    c.F = Mat::eye(3, 3, CV_64F);
    c.description = "six";
    c.image1Size = Size(10, 20);

    const TwoViewCase u = usableSubset(c);
    ASSERT_EQ(3u, u.ratios.size());
    EXPECT_EQ(std::vector<float>({0.1f, 0.75f, 0.5f}), u.ratios);
    EXPECT_EQ(std::vector<int>({0, 2, 1}), u.labels);
    ASSERT_EQ(3u, u.keypoints1.size());
    ASSERT_EQ(3u, u.keypoints2.size());
    EXPECT_EQ(Point2f(2, 0), u.keypoints1[1].pt);
    EXPECT_EQ(Point2f(0, 4), u.keypoints2[2].pt);
    EXPECT_EQ("six", u.description);
    EXPECT_EQ(Size(10, 20), u.image1Size);
    EXPECT_EQ(0, cvtest::norm(c.F, u.F, NORM_INF));

    EXPECT_EQ(3u, usableSubset(c, 0.75).ratios.size()) << "the threshold itself is usable";
    EXPECT_EQ(2u, usableSubset(c, 0.7499).ratios.size());
    EXPECT_EQ(5u, usableSubset(c, 0.95).ratios.size());
    EXPECT_EQ(0u, usableSubset(c, 0.05).ratios.size());
    c.labels.clear();
    EXPECT_TRUE(usableSubset(c).labels.empty()) << "no labels stay no labels";
}

// Rectified pair: F = [[0,0,0],[0,0,-1],[0,1,0]], the Sampson distance of (x1, y1) <-> (x2, y2) is
// |y1 - y2| / sqrt(2), so each correspondence's error is set by its vertical offset.
TwoViewCase rectifiedCase(const std::vector<double>& dy, const std::vector<int>& labels) {
    TwoViewCase c;
    for (size_t i = 0; i < dy.size(); i++) {
        c.keypoints1.push_back(KeyPoint(Point2f(10.f * i, 50.f), 4.f));
        c.keypoints2.push_back(KeyPoint(Point2f(10.f * i - 3, (float)(50.0 + dy[i])), 4.f));
        c.ratios.push_back(0.5f);
    }
    c.labels = labels;
    c.F = Mat(rectifiedPairFundamental());
    return c;
}

MethodRun handRun(const TwoViewCase& c, const std::vector<uchar>& mask, bool withModel = true) {
    MethodRun run;
    if (withModel) run.F = c.F.clone();
    run.mask = Mat(mask, true);
    return run;
}

TEST(BEEM_Evaluation, score_of_a_hand_built_mask) {
    const double s = std::sqrt(2.0);
    // Errors (px): 0.1, 0.2, 0.3, 0.4, 5 for the inliers; the outliers' do not count.
    const TwoViewCase c =
        rectifiedCase({0.1 * s, 0.2 * s, 7.0, 0.3 * s, 0.4 * s, 9.0, 5 * s}, {1, 2, 0, 2, 1, 0, 2});
    // Accepts inliers 0, 1, 3 (one label-1, two label-2) and outlier 2.
    const CaseScore a = scoreRun(c, handRun(c, {1, 1, 1, 1, 0, 0, 0}));
    EXPECT_EQ(4, a.accepted);
    EXPECT_EQ(3, a.inliersFound);
    EXPECT_EQ(1, a.nonDegenerateFound);
    EXPECT_NEAR(0.3, a.medianInlierError, 1e-6) << "the median of all labelled inliers, found or not";
    EXPECT_FALSE(a.success) << "3 of 5 inliers is below 75%";

    // 4 of 5 inliers and 1 of the 2 label-1 ones: success. Mask values other than 1 count as accepted.
    const CaseScore b = scoreRun(c, handRun(c, {255, 1, 0, 1, 0, 0, 7}));
    EXPECT_EQ(4, b.inliersFound);
    EXPECT_EQ(1, b.nonDegenerateFound);
    EXPECT_TRUE(b.success);

    // The same mask without a model counts nothing.
    const CaseScore none = scoreRun(c, handRun(c, {1, 1, 0, 1, 0, 0, 1}, false));
    EXPECT_FALSE(none.success);
    EXPECT_EQ(0, none.accepted);
    EXPECT_EQ(0, none.inliersFound);
    EXPECT_EQ(std::numeric_limits<double>::infinity(), none.medianInlierError);
}

TEST(BEEM_Evaluation, score_without_labelled_inliers_rewards_no_model) {
    const TwoViewCase c = rectifiedCase({3, 4, 5}, {0, 0, 0});
    const CaseScore model = scoreRun(c, handRun(c, {1, 1, 0}));
    EXPECT_FALSE(model.success) << "any F of an unrelated pair is wrong";
    EXPECT_EQ(2, model.accepted);
    EXPECT_EQ(0, model.inliersFound);
    EXPECT_TRUE(scoreRun(c, handRun(c, {0, 0, 0}, false)).success);
}

TEST(BEEM_Evaluation, score_rejects_a_case_without_labels_or_a_mask_of_another_size) {
    TwoViewCase c = rectifiedCase({0, 0, 0}, {1, 1, 1});
    EXPECT_THROW(scoreRun(c, handRun(c, {1, 1})), cv::Exception);
    c.labels.clear();
    EXPECT_THROW(scoreRun(c, handRun(c, {1, 1, 1})), cv::Exception);
}

TEST(BEEM_Evaluation, run_method_withholds_ratios_above_the_threshold_from_every_method) {
    SyntheticSceneParams p;
    p.numCorrespondences = 200;
    p.inlierRate = 0.5;
    p.kind = SCENE_GENERAL;
    p.degenerateShare = 0;
    p.seed = 5;
    const TwoViewCase c = makeSyntheticScene(p);
    for (int m = 0; m < METHOD_COUNT; m++) {
        const MethodRun run = runMethod(c, m, 1.5, 2000, 0);
        ASSERT_EQ(200, run.mask.rows) << methodName(m);
        ASSERT_EQ(CV_8UC1, run.mask.type()) << methodName(m);
        ASSERT_FALSE(run.F.empty()) << methodName(m) << ": 50% inliers without degeneracy";
        EXPECT_EQ(Size(3, 3), run.F.size()) << methodName(m);
        // The call itself is timed: no estimate over 200 correspondences takes no time at all.
        EXPECT_GT(run.milliseconds, 0) << methodName(m);
        EXPECT_EQ(m == METHOD_BEEM, run.iterations >= 0) << methodName(m);
        if (m == METHOD_BEEM) {  // the estimator with these settings, and its own count
            BEEMParams params;
            params.threshold = 1.5;
            params.maxIterations = 2000;
            params.randomSeed = 0;
            BEEMReport report;
            Mat mask;
            const Mat F = findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, mask, params, report);
            EXPECT_EQ(0, cvtest::norm(F, run.F, NORM_INF));
            EXPECT_EQ(0, cvtest::norm(mask, run.mask, NORM_INF));
            EXPECT_EQ(report.iterations, run.iterations);
        }
        int accepted = 0;
        for (int i = 0; i < 200; i++) {
            if (!run.mask.at<uchar>(i)) continue;
            accepted++;
            EXPECT_EQ(1, run.mask.at<uchar>(i)) << methodName(m);
            EXPECT_LE(c.ratios[i], 0.8f) << methodName(m) << " " << i;
        }
        EXPECT_GT(accepted, 50) << methodName(m);
        EXPECT_TRUE(scoreRun(c, run).success) << methodName(m);
    }
}

TEST(BEEM_Evaluation, lmeds_mask_is_the_consensus_at_the_common_threshold) {
    // 70% outliers: LMedS's own mask (under a multiple of the median error) would accept nearly all.
    SyntheticSceneParams p;
    p.numCorrespondences = 300;
    p.inlierRate = 0.15;
    p.seed = 8;
    const TwoViewCase c = usableSubset(makeSyntheticScene(p));
    const MethodRun run = runMethod(c, METHOD_FM_LMEDS, 1.5, 10000, 0);
    ASSERT_FALSE(run.F.empty());
    const Matx33d F(run.F);
    for (int i = 0; i < run.mask.rows; i++) {
        const double d = sampsonDistance(F, Point2d(c.keypoints1[i].pt), Point2d(c.keypoints2[i].pt));
        EXPECT_EQ(d <= 1.5, run.mask.at<uchar>(i) != 0) << i << ": " << d << " px";
    }
    EXPECT_LT(countNonZero(run.mask), run.mask.rows / 2);
}

TEST(BEEM_Evaluation, table_rates_medians_and_order) {
    EvaluationTable t;
    CaseScore good, bad;
    good.success = true;
    good.accepted = 12;
    good.inliersFound = 10;
    good.nonDegenerateFound = 4;
    good.medianInlierError = 0.25;
    bad.accepted = 3;
    bad.inliersFound = 1;
    bad.medianInlierError = 20;
    t.add("second set", METHOD_USAC_FAST, bad, 9);
    t.add("first set", METHOD_BEEM, good, 2);
    t.add("first set", METHOD_BEEM, bad, 4);
    t.add("first set", METHOD_BEEM, good, 3);
    t.add("first set", METHOD_FM_RANSAC, bad, 8);

    EXPECT_EQ(std::vector<std::string>({"second set", "first set"}), t.sceneSets()) << "order of first use";
    EXPECT_DOUBLE_EQ(2.0 / 3.0, t.successRate("first set", METHOD_BEEM));
    EXPECT_DOUBLE_EQ(0.0, t.successRate("first set", METHOD_FM_RANSAC));
    EXPECT_DOUBLE_EQ(0.0, t.successRate("second set", METHOD_USAC_FAST));
    EXPECT_EQ(-1, t.successRate("first set", METHOD_USAC_DEFAULT));
    EXPECT_EQ(-1, t.successRate("no such set", METHOD_BEEM));
    EXPECT_DOUBLE_EQ(3.0, t.medianMilliseconds("first set", METHOD_BEEM));
    EXPECT_DOUBLE_EQ(9.0, t.medianMilliseconds("second set", METHOD_USAC_FAST));
    EXPECT_TRUE(cvIsNaN(t.medianMilliseconds("second set", METHOD_BEEM)));

    std::ostringstream out;
    out << std::scientific;
    t.print(out);
    const std::string text = out.str();
    // Means over the 3 BEEM runs: accepted 9, inliers 7, non-degenerate 8/3; median error 0.25.
    EXPECT_NE(std::string::npos, text.find("| first set | BEEM | 3 | 67% | 9.0 | 7.0 | 2.7 | 0.25 | 3.000 |"))
        << text;
    EXPECT_NE(std::string::npos,
              text.find("| first set | FM_RANSAC | 1 | 0% | 3.0 | 1.0 | 0.0 | 20.00 | 8.000 |"))
        << text;
    EXPECT_LT(text.find("second set"), text.find("first set")) << text;
    EXPECT_EQ(0u, text.find("| scene set | method | runs | success |")) << text;
    EXPECT_TRUE(out.flags() & std::ios_base::scientific) << "print must leave the stream's format alone";
}

}  // namespace
}  // namespace opencv_test
