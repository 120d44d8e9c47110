// This file is part of the beem module. See README.md at the top of the repository.
#include <functional>
#include <iostream>

#include "test_accuracy_common.hpp"
#include "test_precomp.hpp"

namespace opencv_test {
namespace {

TEST(BEEM_Estimator, dominant_plane_low_inlier_rate) {
    int successes = 0;
    const int runs = 10;
    for (int s = 0; s < runs; s++) {
        const TwoViewCase c = syntheticScene(SCENE_DOMINANT_PLANE, 0.2, 0.8, 300, 100 + s);
        BEEMParams params;
        params.randomSeed = s;
        BEEMReport report;
        Mat mask;
        Mat F = findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, mask, params, report);
        ASSERT_FALSE(F.empty()) << "seed " << s;
        expectValidBeemModel(c, F, mask, params.threshold);
        successes += isSuccess(c, mask);
        EXPECT_EQ(report.inliers, countNonZero(mask));
        EXPECT_TRUE(report.stopReason == BEEMReport::STOP_CONVERGED ||
                    report.stopReason == BEEMReport::STOP_NOT_DEGENERATE)
            << report.stopReason;
        // Section V: the total is in practice slightly higher than the number of outliers, the
        // final |C| - |S_best| samples after a few global ones (and exploitation's inner samples);
        // without the sweep (STOP_NOT_DEGENERATE) it is lower still.
        const int outliers = report.usedCorrespondences - report.bestSupport;
        EXPECT_LT(report.iterations, 2 * outliers) << "seed " << s << ", |C| - |S_best| = " << outliers;
    }
    EXPECT_GE(successes, 9);
}

TEST(BEEM_Estimator, small_region_low_inlier_rate) {
    int successes = 0;
    for (int s = 0; s < 10; s++) {
        const TwoViewCase c = syntheticScene(SCENE_SMALL_REGION, 0.15, 0.7, 300, 200 + s);
        BEEMParams params;
        params.randomSeed = s;
        Mat mask;
        Mat F = findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, mask, params);
        ASSERT_FALSE(F.empty()) << "seed " << s;
        expectValidBeemModel(c, F, mask, params.threshold);
        successes += isSuccess(c, mask);
    }
    EXPECT_GE(successes, 9);
}

TEST(BEEM_Estimator, deterministic_for_a_fixed_seed_and_leaves_theRNG_alone) {
    const TwoViewCase c = syntheticScene(SCENE_DOMINANT_PLANE, 0.25, 0.7, 300, 7);
    BEEMParams params;
    params.randomSeed = 42;
    const uint64 before = theRNG().state;
    BEEMReport r1, r2;
    Mat m1, m2;
    Mat F1 = findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, m1, params, r1);
    Mat F2 = findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, m2, params, r2);
    EXPECT_EQ(before, theRNG().state);
    ASSERT_FALSE(F1.empty());
    EXPECT_EQ(0, cvtest::norm(F1, F2, NORM_INF));
    EXPECT_EQ(0, cvtest::norm(m1, m2, NORM_INF));
    EXPECT_EQ(r1.iterations, r2.iterations);
    EXPECT_EQ(r1.globalExplorations, r2.globalExplorations);
}

// Each thread keeps the largest buffers of a call for the next one (beem.hpp): what a call leaves
// there, larger or of the other kind (2-SIFT or point correspondences), must not reach the next.
TEST(BEEM_Estimator, results_do_not_depend_on_earlier_calls_on_the_thread) {
    const TwoViewCase small = syntheticScene(SCENE_DOMINANT_PLANE, 0.25, 0.7, 300, 8);
    const TwoViewCase large = syntheticScene(SCENE_GENERAL, 0.5, 0, 3000, 9);
    BEEMParams params;
    params.randomSeed = 5;
    BEEMReport r1, r2, other;
    Mat m1, m2, mask;
    const Mat F1 = findFundamentalMatBEEM(small.keypoints1, small.keypoints2, small.ratios, m1, params, r1);
    ASSERT_FALSE(F1.empty());
    EXPECT_FALSE(findFundamentalMatBEEM(large.keypoints1, large.keypoints2, large.ratios, mask, params, other)
                     .empty());
    std::vector<Point2f> p1, p2;
    KeyPoint::convert(large.keypoints1, p1);
    KeyPoint::convert(large.keypoints2, p2);
    EXPECT_FALSE(findFundamentalMatBEEM(p1, p2, large.ratios, mask, params, other).empty());
    const Mat F2 = findFundamentalMatBEEM(small.keypoints1, small.keypoints2, small.ratios, m2, params, r2);
    ASSERT_FALSE(F2.empty());
    EXPECT_EQ(0, cvtest::norm(F1, F2, NORM_INF));
    EXPECT_EQ(0, cvtest::norm(m1, m2, NORM_INF));
    EXPECT_EQ(r1.iterations, r2.iterations);
    EXPECT_EQ(r1.inliers, r2.inliers);
}

TEST(BEEM_Estimator, all_wrong_matches_give_an_empty_Mat) {
    for (int s = 0; s < 3; s++) {
        const TwoViewCase c = syntheticScene(SCENE_GENERAL, 0.0, 0.0, 300, 300 + s);
        // Searched, the search finds no model it could return.
        BEEMParams searched;
        searched.unrelatedInlierRate = 0;
        Mat mask;
        BEEMReport report;
        Mat F = findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, mask, searched, report);
        EXPECT_TRUE(F.empty()) << "seed " << s;
        EXPECT_FALSE(report.modelFound);
        ASSERT_EQ(300, mask.rows);
        EXPECT_EQ(0, countNonZero(mask));
        EXPECT_GT(report.iterations, 0) << "seed " << s;
        EXPECT_LT(report.modelQuality, 0.99);
        // With alpha-hat under unrelatedInlierRate, nothing is searched: the same empty result.
        BEEMParams told;
        told.unrelatedInlierRate = 0.5;
        ASSERT_LT(report.estimatedInlierRate, told.unrelatedInlierRate) << "seed " << s;
        F = findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, mask, told, report);
        EXPECT_TRUE(F.empty()) << "seed " << s;
        EXPECT_FALSE(report.modelFound);
        ASSERT_EQ(300, mask.rows);
        EXPECT_EQ(0, countNonZero(mask));
        EXPECT_EQ(BEEMReport::STOP_UNRELATED, report.stopReason) << "seed " << s;
        EXPECT_EQ(0, report.iterations) << "seed " << s;
        // The points overload: with ratios the same verdict, without them (no prior) a search.
        std::vector<Point2f> p1, p2;
        for (size_t i = 0; i < c.keypoints1.size(); i++) {
            p1.push_back(c.keypoints1[i].pt);
            p2.push_back(c.keypoints2[i].pt);
        }
        F = findFundamentalMatBEEM(p1, p2, c.ratios, mask, told, report);
        EXPECT_TRUE(F.empty()) << "seed " << s;
        EXPECT_EQ(BEEMReport::STOP_UNRELATED, report.stopReason) << "seed " << s;
        EXPECT_EQ(0, report.iterations) << "seed " << s;
        told.maxIterations = 200;  // seven-point samples of random points: the cap ends it
        F = findFundamentalMatBEEM(p1, p2, noArray(), mask, told, report);
        EXPECT_TRUE(F.empty()) << "seed " << s;
        EXPECT_NE(BEEMReport::STOP_UNRELATED, report.stopReason) << "seed " << s;
        EXPECT_GT(report.iterations, 0) << "seed " << s;
    }
}

TEST(BEEM_Estimator, drop_in_overload_matches_the_params_call) {
    const TwoViewCase c = syntheticScene(SCENE_GENERAL, 0.3, 0.0, 200, 9);
    BEEMParams params;
    params.threshold = 2.0;
    params.confidence = 0.995;
    params.maxIterations = 5000;
    Mat m1, m2;
    Mat F1 = findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, m1, params);
    Mat F2 = findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, 2.0, 0.995, 5000, m2);
    ASSERT_FALSE(F1.empty());
    EXPECT_EQ(0, cvtest::norm(F1, F2, NORM_INF));
    EXPECT_EQ(0, cvtest::norm(m1, m2, NORM_INF));
}

TEST(BEEM_Estimator, max_iterations_is_a_hard_cap) {
    const TwoViewCase c = syntheticScene(SCENE_GENERAL, 0.0, 0.0, 300, 11);
    BEEMParams params;
    params.maxIterations = 50;
    params.unrelatedInlierRate = 0;  // random matches: searched all the same
    BEEMReport report;
    findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, noArray(), params, report);
    EXPECT_LE(report.iterations, 50);
    EXPECT_EQ(BEEMReport::STOP_MAX_ITERATIONS, report.stopReason);
}

TEST(BEEM_Estimator, blurred_pair_keeps_its_priors) {
    // A prior learned on sharp scenes, used on pairs whose inlier ratios are shifted up as a blurred,
    // noisy pair's are. The plain CDF fit collapses alpha-hat; the priors must not go silent:
    // with the alpha floor, P_in still ranks the true inliers well above the outliers, and the
    // search succeeds.
    std::vector<float> in, out;
    for (int s = 0; s < 4; s++) {
        SyntheticSceneParams p;
        p.numCorrespondences = 1000;
        p.inlierRate = 0.5;
        p.seed = 500 + s;
        const TwoViewCase c = makeSyntheticScene(p);
        for (size_t i = 0; i < c.ratios.size(); i++) (c.labels[i] ? in : out).push_back(c.ratios[i]);
    }
    BEEMParams params;
    params.ratioPrior = makePtr<RatioPrior>(in, out);
    params.adaptPrior = false;
    int successes = 0;
    double collapse = 0, separation = 0;
    const int runs = 6;
    for (int s = 0; s < runs; s++) {
        SyntheticSceneParams p;
        p.kind = SCENE_DOMINANT_PLANE;
        p.inlierRate = 0.3;
        p.inlierRatioScale = 2.2;
        p.seed = 21 + s;
        const TwoViewCase blurred = usableSubset(makeSyntheticScene(p));
        BEEMReport report;
        Mat mask;
        Mat F = findFundamentalMatBEEM(blurred.keypoints1, blurred.keypoints2, blurred.ratios, mask, params,
                                       report);
        collapse += report.estimatedInlierRate / labelledInlierRate(blurred);
        successes += !F.empty() && isSuccess(blurred, mask);
        const double alpha = std::max(report.estimatedInlierRate, params.minPriorInlierRate);
        double pin[2] = {0, 0}, count[2] = {0, 0};
        for (size_t i = 0; i < blurred.ratios.size(); i++) {
            const int inlier = blurred.labels[i] != LABEL_OUTLIER;
            pin[inlier] +=
                params.ratioPrior->inlierProbability(blurred.ratios[i], alpha, report.priorScale, 0.8);
            count[inlier]++;
        }
        separation += (pin[1] / count[1]) / (pin[0] / count[0]);
    }
    EXPECT_LT(collapse / runs, 0.7) << "the case to handle: the plain fit's alpha-hat collapses";
    EXPECT_GT(separation / runs, 2.0) << "P_in still separates inliers from outliers";
    EXPECT_GE(successes, runs - 1);
}

// SIFT gives a keypoint one copy per dominant orientation, and the copies of a match, right or
// wrong, match each other too (BEEMParams::countLocationsOnce). A twin of a wrong match supports
// every model that the match supports, so twinned wrong matches make chance supports that P_om does
// not expect, and the search trusts them (P_q near 1) and explores around them. Counted once, the
// search sees one correspondence per location pair: it succeeds at least as often, with clearly
// fewer samples (at least halved: without the rule, one chance support trusted for a few hundred
// local samples costs more than these searches take in all), and the mask gives each twin its
// location's value.
TEST(BEEM_Estimator, location_twins_count_once) {
    const int runs = 20;
    int successOnce = 0, successEvery = 0;
    long samplesOnce = 0, samplesEvery = 0;
    for (int s = 0; s < runs; s++) {
        TwoViewCase c = syntheticScene(SCENE_GENERAL, 0.08, 0.0, 300, 760 + s);
        addLocationTwins(c, 0.12, 760 + s);  // the share of the prior's real training pairs
        const TwoViewCase u = usableSubset(c);
        BEEMParams once, every;
        every.countLocationsOnce = false;
        once.randomSeed = every.randomSeed = s;
        Mat m1, m2;
        BEEMReport a, b;
        const Mat F1 = findFundamentalMatBEEM(u.keypoints1, u.keypoints2, u.ratios, m1, once, a);
        const Mat F2 = findFundamentalMatBEEM(u.keypoints1, u.keypoints2, u.ratios, m2, every, b);
        successOnce += !F1.empty() && isSuccess(u, m1);
        successEvery += !F2.empty() && isSuccess(u, m2);
        samplesOnce += a.iterations;
        samplesEvery += b.iterations;
        // Every correspondence is used without the rule; with it, all but one at each location pair.
        int twins = 0;
        for (size_t i = 0; i < u.ratios.size(); i++)
            for (size_t j = 0; j < i; j++)
                if (u.keypoints1[i].pt == u.keypoints1[j].pt && u.keypoints2[i].pt == u.keypoints2[j].pt) {
                    twins++;
                    if (!F1.empty()) {
                        EXPECT_EQ(m1.at<uchar>((int)i), m1.at<uchar>((int)j)) << s << ": " << i;
                    }
                    break;
                }
        EXPECT_LT(0, twins) << s;
        EXPECT_EQ(twins, a.sameLocation) << s;
        EXPECT_EQ(0, b.sameLocation) << s;
        EXPECT_EQ((int)u.ratios.size(), b.usedCorrespondences) << s;
        EXPECT_EQ((int)u.ratios.size() - twins, a.usedCorrespondences) << s;
        EXPECT_EQ(0, a.duplicates) << s;
    }
    std::cout << "Location twins (12% of the matches): success " << successOnce << " / " << runs
              << " counted once, " << successEvery << " counted each; mean samples "
              << (double)samplesOnce / runs << " against " << (double)samplesEvery / runs << "\n";
    EXPECT_GE(successOnce, successEvery);
    EXPECT_LT(2 * samplesOnce, samplesEvery);
}

TEST(BEEM_Estimator, learned_prior_needs_fewer_global_samples_than_a_flat_one) {
    // With a flat prior (the same density for inliers and outliers) P_in is the same for every
    // correspondence and global exploration samples uniformly; the learned prior weights the
    // samples towards the inliers. A 2-SIFT sample is then all-inlier with probability
    // (W_in / W)^2 instead of alpha^2 (W_in / W: the inliers' share of the summed P_in): the wait
    // for the first all-inlier sample drops by gain = ((W_in / W) / alpha)^2. Local exploration
    // below P_q = 1 shortens both searches' global phases (after P_q = 1 there are no global
    // samples), so the measured factor is smaller than gain; "clearly fewer" is at least 2.
    std::vector<float> in, out, all;
    for (int s = 0; s < 4; s++) {
        const TwoViewCase c = syntheticScene(SCENE_GENERAL, 0.5, 0.0, 1000, 700 + s);
        for (size_t i = 0; i < c.ratios.size(); i++) (c.labels[i] ? in : out).push_back(c.ratios[i]);
    }
    all = in;
    all.insert(all.end(), out.begin(), out.end());
    BEEMParams learned, flat;
    learned.ratioPrior = makePtr<RatioPrior>(in, out);
    flat.ratioPrior = makePtr<RatioPrior>(all, all);
    learned.adaptPrior = flat.adaptPrior = false;  // no fitted scale: the flat prior stays flat
    flat.unrelatedInlierRate = 0;  // its alpha-hat says nothing (any alpha fits equal densities)
    int globalLearned = 0, globalFlat = 0;
    double gain = 0;
    const int runs = 20;
    for (int s = 0; s < runs; s++) {
        const TwoViewCase c = usableSubset(
            syntheticScene(s % 2 ? SCENE_SMALL_REGION : SCENE_DOMINANT_PLANE, 0.15, 0.7, 400, 720 + s));
        const double alpha = labelledInlierRate(c);
        double wIn = 0, w = 0;
        for (size_t i = 0; i < c.ratios.size(); i++) {
            const double p = learned.ratioPrior->inlierProbability(c.ratios[i], alpha, 1, 0.8);
            w += p;
            wIn += c.labels[i] ? p : 0;
        }
        gain += (wIn / w / alpha) * (wIn / w / alpha) / runs;
        learned.randomSeed = flat.randomSeed = s;
        BEEMReport a, b;
        findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, noArray(), learned, a);
        findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, noArray(), flat, b);
        EXPECT_EQ(1.0, a.modelQuality) << "seed " << s;
        EXPECT_EQ(1.0, b.modelQuality) << "seed " << s;
        globalLearned += a.globalExplorations;
        globalFlat += b.globalExplorations;
    }
    ASSERT_GT(gain, 4) << "the learned prior must separate the scenes' ratios for the test to tell";
    EXPECT_LT(2 * globalLearned, globalFlat) << "global samples: learned prior " << globalLearned
                                             << ", flat prior " << globalFlat << ", expected factor " << gain;
}

// One case estimated with a search option on and off (the same seed): what each found.
struct OnAndOff {
    BEEMReport on, off;
    int inliersOn = 0, inliersOff = 0;  // labelled inliers in each mask
    bool successOn = false, successOff = false;
};
OnAndOff estimateOnAndOff(const TwoViewCase& c, BEEMParams on, BEEMParams off, int seed) {
    on.randomSeed = off.randomSeed = seed;
    OnAndOff r;
    MethodRun a, b;
    a.F = findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, a.mask, on, r.on);
    b.F = findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, b.mask, off, r.off);
    EXPECT_FALSE(a.F.empty());
    EXPECT_FALSE(b.F.empty());
    expectValidBeemModel(c, a.F, a.mask, on.threshold);
    expectValidBeemModel(c, b.F, b.mask, off.threshold);
    r.inliersOn = scoreRun(c, a).inliersFound;
    r.inliersOff = scoreRun(c, b).inliersFound;
    r.successOn = !a.F.empty() && isSuccess(c, a.mask);
    r.successOff = !b.F.empty() && isSuccess(c, b.mask);
    return r;
}

int exploitationSamples(const BEEMReport& r) {
    return r.iterations - r.globalExplorations - r.localExplorations;
}

TEST(BEEM_Estimator, sequential_screening_keeps_the_inliers) {
    // The screening changes the cost of the final phase, not what it finds.
    int screened = 0, full = 0, rejections = 0;
    for (int s = 0; s < 8; s++) {
        const TwoViewCase c = usableSubset(
            syntheticScene(s % 2 ? SCENE_SMALL_REGION : SCENE_DOMINANT_PLANE, 0.2, 0.8, 600, 40 + s));
        // The screening is of the final sweep's hypotheses: the paper's rule runs it on every scene.
        BEEMParams on;
        on.sweepIfDegenerate = false;
        BEEMParams off = on;
        off.screenLocalHypotheses = false;
        const OnAndOff r = estimateOnAndOff(c, on, off, s);
        screened += r.inliersOn;
        full += r.inliersOff;
        rejections += r.on.sprtRejections;
        EXPECT_EQ(0, r.off.sprtRejections);
        EXPECT_TRUE(r.successOn) << "seed " << s;
    }
    EXPECT_GT(rejections, 0);
    EXPECT_GE(screened, full - 2) << "labelled inliers found with and without screening";
}

TEST(BEEM_Estimator, exploiting_each_set_once_keeps_the_inliers) {
    // Most exploitation runs of Algorithm 1 climb back to S_best; stopping them there removes most
    // exploitation samples and changes nothing that the search returns.
    int once = 0, again = 0, samplesOnce = 0, samplesAgain = 0;
    for (int s = 0; s < 8; s++) {
        const TwoViewCase c = usableSubset(
            syntheticScene(s % 2 ? SCENE_SMALL_REGION : SCENE_DOMINANT_PLANE, 0.3, 0.7, 300, 60 + s));
        // Most of those runs start from the final sweep's hypotheses: the paper's rule runs it, and
        // the paper's exploitation (no end on settled samples, which would cut the same runs short).
        BEEMParams on;
        on.sweepIfDegenerate = false;
        on.exploitationSettledSamples = 0;
        BEEMParams off = on;
        off.exploitSetsOnce = false;
        const OnAndOff r = estimateOnAndOff(c, on, off, s);
        once += r.inliersOn;
        again += r.inliersOff;
        samplesOnce += exploitationSamples(r.on);
        samplesAgain += exploitationSamples(r.off);
        EXPECT_TRUE(r.successOn) << "seed " << s;
    }
    EXPECT_LT(2 * samplesOnce, samplesAgain) << "exploitation samples with and without the rule";
    EXPECT_GE(once, again - 2) << "labelled inliers found with and without the rule";
}

TEST(BEEM_Estimator, restarting_exploitation_on_large_gains_only_keeps_the_inliers) {
    // On a real pair exploitation's support grows in small steps at the end (a few members at the
    // threshold's edge, out of thousands); not restarting I_LO on them draws fewer samples and
    // ends at the same support, give or take those few. Below 100 members every gain restarts,
    // as in Algorithm 1.
    const TwoViewCase c = usableSubset(aloeCase());
    int labelled = 0;
    for (int label : c.labels) labelled += label != LABEL_OUTLIER;
    for (int s = 0; s < 3; s++) {
        // Without the settled rule, which would end both runs before most of their small gains.
        BEEMParams on;
        on.exploitationSettledSamples = 0;
        BEEMParams paper = on;
        paper.exploitationRestartGain = 0;
        const OnAndOff r = estimateOnAndOff(c, on, paper, s);
        EXPECT_TRUE(r.successOn) << "seed " << s;
        EXPECT_LT(exploitationSamples(r.on), exploitationSamples(r.off)) << "seed " << s;
        // The rule gives up gains under 1% of |S| per run: at most 1% of the labelled inliers.
        EXPECT_GE(r.inliersOn, r.inliersOff - 0.01 * labelled) << "seed " << s;
    }
}

TEST(BEEM_Estimator, ending_exploitation_once_settled_keeps_the_inliers) {
    // Off a plane or a region, a support S that the re-fits of its samples keep returning to is a
    // fixed point: the rest of I_LO's samples find nothing more, and are not drawn.
    int labelled = 0, inliersOn = 0, inliersOff = 0, samplesOn = 0, samplesOff = 0;
    for (int s = 0; s < 6; s++) {
        const TwoViewCase c =
            usableSubset(syntheticScene(SCENE_GENERAL, 0.7, 0, s % 2 ? 300 : 1000, 500 + s));
        for (int label : c.labels) labelled += label != LABEL_OUTLIER;
        BEEMParams paper;
        paper.exploitationSettledSamples = 0;
        const OnAndOff r = estimateOnAndOff(c, BEEMParams(), paper, s);
        EXPECT_TRUE(r.successOn) << "seed " << s;
        EXPECT_LT(exploitationSamples(r.on), exploitationSamples(r.off)) << "seed " << s;
        inliersOn += r.inliersOn;
        inliersOff += r.inliersOff;
        samplesOn += exploitationSamples(r.on);
        samplesOff += exploitationSamples(r.off);
    }
    EXPECT_LT(3 * samplesOn, 2 * samplesOff) << "exploitation samples with and without the rule";
    // A run ends within the restart gain of |S|: at most 1% of the labelled inliers.
    EXPECT_GE(inliersOn, inliersOff - 0.01 * labelled) << "labelled inliers found with and without the rule";
}

TEST(BEEM_Estimator, more_samples_do_not_lose_a_found_model) {
    // P_q counts the global samples (BEEMParams::qualityFromGlobalSamples): a model that the search
    // returns with a cap of 5000 samples it also returns with 20000. With Algorithm 1's count each
    // local sample lowered P_q, and on these small, low-rate scenes a model kept from early on
    // could fall below the return gate as the search went on.
    int found = 0, lost = 0, lostWithEverySample = 0;
    for (int s = 0; s < 200; s++) {
        const bool plane = s % 2 == 1;
        const TwoViewCase c = usableSubset(syntheticScene(plane ? SCENE_DOMINANT_PLANE : SCENE_GENERAL, 0.1,
                                                          plane ? 0.7 : 0, 100, 2000 + s));
        for (bool globalOnly : {true, false}) {
            BEEMParams few;
            few.qualityFromGlobalSamples = globalOnly;
            few.maxIterations = 5000;
            BEEMParams many = few;
            many.maxIterations = 20000;
            BEEMReport r;
            const bool foundFew =
                !findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, noArray(), few, r).empty();
            const bool foundMany =
                !findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, noArray(), many, r).empty();
            if (globalOnly) {
                found += foundFew;
                lost += foundFew && !foundMany;
                EXPECT_FALSE(foundFew && !foundMany) << "seed " << 2000 + s;
            } else {
                lostWithEverySample += foundFew && !foundMany;
            }
        }
    }
    std::cout << "  models at 5000 samples: " << found << " of 200; lost at 20000: " << lost
              << " (with every sample counted: " << lostWithEverySample << ")\n";
    EXPECT_EQ(0, lost);
    // The scenes are ones where the count matters: Algorithm 1's loses models on some of them.
    EXPECT_GT(lostWithEverySample, 0);
    EXPECT_GT(found, 100) << "models found of 200";
}

TEST(BEEM_Estimator, ending_exploitation_once_settled_leaves_degenerate_supports_alone) {
    // On a plane or in one small region S settles as well, but later samples can still leave it:
    // there the rule does not end the run, and the search is the paper's, sample for sample.
    for (int s = 0; s < 6; s++) {
        const double rate = s % 3 == 0 ? 0.2 : s % 3 == 1 ? 0.3 : 0.5;
        const TwoViewCase c = usableSubset(
            syntheticScene(s % 2 ? SCENE_SMALL_REGION : SCENE_DOMINANT_PLANE, rate, 1.0, 300, 520 + s));
        BEEMParams paper;
        paper.exploitationSettledSamples = 0;
        paper.randomSeed = s;
        BEEMParams params;
        params.randomSeed = s;
        BEEMReport a, b;
        const Mat Fa = findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, noArray(), params, a);
        const Mat Fb = findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, noArray(), paper, b);
        EXPECT_TRUE(a.degenerateSupport) << "seed " << s;
        EXPECT_EQ(b.iterations, a.iterations) << "seed " << s;
        EXPECT_EQ(b.bestSupport, a.bestSupport) << "seed " << s;
        ASSERT_EQ(Fb.empty(), Fa.empty()) << "seed " << s;
        if (!Fa.empty()) {
            EXPECT_EQ(0, cvtest::norm(Fa, Fb, NORM_INF)) << "seed " << s;
        }
    }
}

TEST(BEEM_Estimator, ending_exploitation_once_settled_tests_a_grown_support_again) {
    // With most inliers on a plane, the support the re-fits first settle on can be the plane's
    // alone, which is degenerate: the run goes on, grows onto the inliers off the plane, and settles
    // again there. That support is tested too, and the run ends. (Tested once per run, 3 of these
    // 30 scenes drew all of I_LO's samples after reaching it, as many as the paper's rule.)
    int labelled = 0, inliersOn = 0, inliersOff = 0;
    for (int s = 0; s < 30; s++) {
        const TwoViewCase c = usableSubset(syntheticScene(SCENE_DOMINANT_PLANE, 0.7, 0.7, 300, 540 + s));
        for (int label : c.labels) labelled += label != LABEL_OUTLIER;
        BEEMParams paper;
        paper.exploitationSettledSamples = 0;
        const OnAndOff r = estimateOnAndOff(c, BEEMParams(), paper, 540 + s);
        EXPECT_TRUE(r.successOn) << "seed " << 540 + s;
        EXPECT_FALSE(r.on.degenerateSupport) << "seed " << 540 + s;
        EXPECT_LT(exploitationSamples(r.on), exploitationSamples(r.off)) << "seed " << 540 + s;
        inliersOn += r.inliersOn;
        inliersOff += r.inliersOff;
    }
    EXPECT_GE(inliersOn, inliersOff - 0.01 * labelled) << "labelled inliers found with and without the rule";
}

// The two stopping rules, each with what it promises when it says it stopped.
void expectStopInvariants(const BEEMReport& r, const BEEMParams& params, const std::string& where) {
    if (r.stopReason == BEEMReport::STOP_CONVERGED) {
        // Algorithm 1: |C| - |S_best| samples in a row at P_q = 1 without an update of S_best.
        EXPECT_GE(r.iterations, r.usedCorrespondences - r.bestSupport) << where;
        EXPECT_EQ(1.0, r.modelQuality) << where;
    }
    if (r.stopReason == BEEMReport::STOP_NOT_DEGENERATE) {
        EXPECT_TRUE(params.sweepIfDegenerate) << where;
        // S_best was trusted and neither planar nor in one region: the sweep was skipped.
        EXPECT_EQ(1.0, r.modelQuality) << where;
        EXPECT_FALSE(r.degenerateSupport) << where;
        const double offPlane = (1 - r.planarFraction) * r.bestSupport;
        EXPECT_GE(offPlane, 8.0) << where << ": members off the plane";
        if (r.planarFraction >= 0.85 && r.sampleKind == BEEMReport::SAMPLE_2SIFT) {
            // A plane holds most of S_best, but more members lie off it than chance gives a wrong
            // model.
            EXPECT_GE(bestModelPom(*params.usedOutlierSupport(), (int)offPlane, r.usedCorrespondences,
                                   params.outlierSupportLimit),
                      1.0)
                << where << ": " << offPlane << " members off the plane";
        }
        EXPECT_GE(r.supportSpread, 0.3) << where;
    }
    if (!params.sweepIfDegenerate) {
        EXPECT_NE(BEEMReport::STOP_NOT_DEGENERATE, r.stopReason) << where;
    }
}

TEST(BEEM_Estimator, stopping_rules_hold_their_invariants) {
    int notDegenerate = 0, converged = 0;
    for (int s = 0; s < 12; s++) {
        const int kind = s % 3 == 0 ? SCENE_DOMINANT_PLANE : s % 3 == 1 ? SCENE_SMALL_REGION : SCENE_GENERAL;
        const TwoViewCase c =
            usableSubset(syntheticScene(kind, s % 2 ? 0.1 : 0.3, 0.7 + 0.025 * (s % 4), 300, 90 + s));
        for (int paper = 0; paper < 2; paper++) {
            BEEMParams params;
            params.randomSeed = s;
            params.sweepIfDegenerate = paper == 0;
            BEEMReport r;
            Mat mask;
            findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, mask, params, r);
            expectStopInvariants(r, params, format("seed %d, %s rule", s, paper ? "paper's" : "new"));
            notDegenerate += r.stopReason == BEEMReport::STOP_NOT_DEGENERATE;
            converged += r.stopReason == BEEMReport::STOP_CONVERGED;
        }
    }
    EXPECT_GT(notDegenerate, 0);  // both invariants were put to the test
    EXPECT_GE(converged, 12);     // every run of the paper's rule, and the degenerate ones of the new
}

TEST(BEEM_Estimator, final_sweep_only_where_degenerate) {
    // The new rule skips the sweep on a non-degenerate S_best: the paper's rule needs at least
    // |C| - |S_best| samples there, the new one far fewer, and finds what the paper's finds.
    int samplesNew = 0, sweepSamples = 0, successNew = 0, successPaper = 0;
    const int runs = 8;
    for (int s = 0; s < runs; s++) {
        const TwoViewCase c =
            usableSubset(syntheticScene(SCENE_GENERAL, 0.4, 0, s % 2 ? 300 : 1000, 300 + s));
        BEEMParams paper;
        paper.sweepIfDegenerate = false;
        const OnAndOff r = estimateOnAndOff(c, BEEMParams(), paper, s);
        EXPECT_EQ(BEEMReport::STOP_NOT_DEGENERATE, r.on.stopReason) << "seed " << s;
        EXPECT_FALSE(r.on.degenerateSupport) << "seed " << s;
        samplesNew += r.on.iterations;
        sweepSamples += r.off.usedCorrespondences - r.off.bestSupport;
        successNew += r.successOn;
        successPaper += r.successOff;
        EXPECT_GE(r.inliersOn, r.inliersOff - 2) << "seed " << s;
    }
    EXPECT_LT(4 * samplesNew, sweepSamples) << "samples of the new rule, and of the paper's sweep alone";
    EXPECT_EQ(runs, successNew);
    EXPECT_EQ(runs, successPaper);
}

TEST(BEEM_Estimator, degeneracy_is_reported) {
    // All inliers on one plane: F is not unique, and the report says so. Inliers spread in depth:
    // it does not. All inliers in one small region: their spread is small.
    for (int s = 0; s < 4; s++) {
        const struct {
            int kind;
            double share;
        } kinds[3] = {{SCENE_DOMINANT_PLANE, 1.0}, {SCENE_GENERAL, 0.0}, {SCENE_SMALL_REGION, 1.0}};
        for (int k = 0; k < 3; k++) {
            const TwoViewCase c =
                usableSubset(syntheticScene(kinds[k].kind, 0.4, kinds[k].share, 600, 500 + 10 * s + k));
            BEEMParams params;
            params.randomSeed = s;
            BEEMReport r;
            Mat mask;
            Mat F = findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, mask, params, r);
            ASSERT_FALSE(F.empty()) << "seed " << s << " kind " << k;
            if (k == 0) {
                EXPECT_GE(r.planarFraction, 0.85) << "seed " << s;
                EXPECT_TRUE(r.degenerateSupport) << "seed " << s;
            } else if (k == 1) {
                EXPECT_LT(r.planarFraction, 0.85) << "seed " << s;
                EXPECT_GE(r.supportSpread, 0.3) << "seed " << s;
                EXPECT_FALSE(r.degenerateSupport) << "seed " << s;
            } else {
                EXPECT_LT(r.supportSpread, 0.3) << "seed " << s;
                EXPECT_TRUE(r.degenerateSupport) << "seed " << s;
            }
        }
    }
}

TEST(BEEM_Estimator, an_all_planar_support_is_always_reported_degenerate) {
    // All inliers on one plane, 100 scenes: F is never unique, and every report must say so. The
    // degeneracy test samples homographies from four of S_best's members; one sample of four close
    // points gives a homography that holds only part of the plane, and fitted once on its inliers
    // it missed the plane in 2 of these 100 searches (planarFraction 0.75). Fitted again until it
    // holds no more, it must find the plane in each.
    for (int s = 0; s < 100; s++) {
        const TwoViewCase c = usableSubset(syntheticScene(SCENE_DOMINANT_PLANE, 0.4, 1.0, 600, 900000 + s));
        BEEMParams params;
        params.randomSeed = s;
        BEEMReport r;
        Mat mask;
        const Mat F = findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, mask, params, r);
        ASSERT_FALSE(F.empty()) << "seed " << s;
        EXPECT_GE(r.planarFraction, 0.85) << "seed " << s;
        EXPECT_TRUE(r.degenerateSupport) << "seed " << s;
    }
}

TEST(BEEM_Estimator, a_plane_with_many_inliers_off_it_is_not_degenerate) {
    // 88% of 1400 inliers on one plane (as aloe, where 80-86% of the 2800 inliers are within 3 px of
    // one homography): the other 170 pin F down off the plane, far more than chance gives a wrong
    // model, so the sweep is skipped; the paper's sweep finds nothing more.
    int planar = 0, samplesNew = 0, sweepSamples = 0;
    const int runs = 4;
    for (int s = 0; s < runs; s++) {
        const TwoViewCase c = usableSubset(syntheticScene(SCENE_DOMINANT_PLANE, 0.6, 0.88, 3000, 700 + s));
        BEEMParams paper;
        paper.sweepIfDegenerate = false;
        const OnAndOff r = estimateOnAndOff(c, BEEMParams(), paper, s);
        const std::string where = format("seed %d", s);
        expectStopInvariants(r.on, BEEMParams(), where);
        EXPECT_EQ(BEEMReport::STOP_NOT_DEGENERATE, r.on.stopReason) << where;
        planar += r.on.planarFraction >= 0.85;
        samplesNew += r.on.iterations;
        sweepSamples += r.off.usedCorrespondences - r.off.bestSupport;
        EXPECT_TRUE(r.successOn) << where;
        EXPECT_TRUE(r.successOff) << where;
        EXPECT_GE(r.inliersOn, r.inliersOff - 2) << where;
    }
    EXPECT_GE(2 * planar, runs) << "runs whose S_best a plane holds 85% of";
    EXPECT_LT(4 * samplesNew, sweepSamples) << "samples of the new rule, and of the paper's sweep alone";
}

TEST(BEEM_Estimator, escapes_a_degeneracy_holding_all_but_a_few_inliers) {
    // The final sweep's purpose: a plane or a small region holds 95-98% of the inliers, at 10-30%
    // inliers. Whatever decides when the sweep runs must still find the few off it, every time.
    // (At N = 300 such a scene has one or two inliers off the degeneracy; there the paper's sweep
    // itself fails on some seeds, with either rule.)
    for (int s = 0; s < 8; s++) {
        const int kind = s % 2 ? SCENE_SMALL_REGION : SCENE_DOMINANT_PLANE;
        const double rate = 0.1 + 0.2 * (s / 2) / 3.0, share = 0.95 + 0.01 * (s % 4);
        const TwoViewCase c = usableSubset(syntheticScene(kind, rate, share, 1000, 700 + s));
        BEEMParams params;
        params.randomSeed = s;
        Mat mask;
        Mat F = findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, mask, params);
        ASSERT_FALSE(F.empty()) << "seed " << s;
        EXPECT_TRUE(isSuccess(c, mask)) << "seed " << s << ": " << c.description;
    }
}

// The smallest best support whose P_om is 1 at |C| = n: from it on P_q = 1 whatever the number of
// samples, and the search returns its model (when the refit keeps the eight-point minimum).
int certainSupport(int n) {
    const BEEMParams params;
    const Ptr<OutlierSupportDistribution> pom = OutlierSupportDistribution::createDefault();
    int s = 3;
    while (s <= n && bestModelPom(*pom, s, n, params.outlierSupportLimit) < 1.0) s++;
    return s;
}

TEST(BEEM_Estimator, final_model_keeps_a_small_support) {
    // At N = 100 and 10% inliers the best support has 5 to 9 members, too few and too clustered for
    // an eight-point fit on their centres: a returned model must still keep most of them (a refit
    // on the centres alone kept none on some seeds). Where the true F's own support reaches the
    // support of P_om = 1 and the eight-point minimum, a model must be returned.
    int returned = 0, reachable = 0;
    for (int s = 1; s <= 10; s++) {
        const TwoViewCase c = usableSubset(syntheticScene(SCENE_DOMINANT_PLANE, 0.1, 0.7, 100, s));
        const BEEMParams params;
        const int trueSupport =
            SiftSupport(c.keypoints1, c.keypoints2, params.threshold, params.pointOffset).count(Matx33d(c.F));
        const bool certain = trueSupport >= std::max(8, certainSupport((int)c.ratios.size()));
        reachable += certain;
        BEEMReport report;
        Mat mask;
        Mat F = findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, mask, params, report);
        if (F.empty()) {
            EXPECT_FALSE(certain) << "seed " << s << ": the true F has " << trueSupport << " supporters";
            EXPECT_EQ(0, countNonZero(mask)) << "seed " << s;
            continue;
        }
        returned++;
        expectValidBeemModel(c, F, mask, params.threshold);
        EXPECT_GE(report.inliers, 8) << "seed " << s;
        EXPECT_GE(report.inliers, 0.8 * report.bestSupport) << "seed " << s;
    }
    EXPECT_GE(reachable, 3) << "too few scenes in which a model must be returned for the test to tell";
    EXPECT_GE(returned, reachable);
}

TEST(BEEM_Estimator, small_supports_grow_from_whole_fits) {
    // At N = 100 and 10% inliers (9-10 inliers, SIFT sizes of 2-8 px) local samples of half of a
    // small S_best do not generalise, and S_best can stop at 7 of 9 (BEEMParams::wholeSmallBestFit).
    // Where the true F's own support reaches the support of P_om = 1 and the eight-point minimum,
    // the search with whole fits must return a model that succeeds. The paper's local exploration
    // is run too: the scenes must include some it does not solve, or the test could not tell.
    int reachable = 0, solved = 0, solvedHalfOnly = 0;
    for (int s = 1; s <= 10; s++) {
        const TwoViewCase c = usableSubset(syntheticScene(SCENE_GENERAL, 0.1, 0.0, 100, s));
        BEEMParams params, halfOnly;  // halfOnly: the paper's local samples alone
        params.randomSeed = halfOnly.randomSeed = s - 1;
        halfOnly.wholeSmallBestFit = false;
        // planeAndParallax also completes small supports (four members on a homography are found
        // on any scene): off in both, so that the test tells what the whole fits do.
        params.planeAndParallax = halfOnly.planeAndParallax = false;
        const int trueSupport =
            SiftSupport(c.keypoints1, c.keypoints2, params.threshold, params.pointOffset).count(Matx33d(c.F));
        if (trueSupport < std::max(8, certainSupport((int)c.ratios.size()))) continue;
        reachable++;
        Mat mask, halfOnlyMask;
        const Mat F = findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, mask, params);
        const Mat halfOnlyF =
            findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, halfOnlyMask, halfOnly);
        EXPECT_FALSE(F.empty()) << "seed " << s << ": the true F has " << trueSupport << " supporters";
        if (F.empty()) continue;
        expectValidBeemModel(c, F, mask, params.threshold);
        EXPECT_TRUE(isSuccess(c, mask)) << "seed " << s;
        solved += isSuccess(c, mask);
        solvedHalfOnly += !halfOnlyF.empty() && isSuccess(c, halfOnlyMask);
    }
    EXPECT_GE(reachable, 3) << "too few scenes in which a model must be returned for the test to tell";
    EXPECT_EQ(reachable, solved);
    EXPECT_LT(solvedHalfOnly, reachable)
        << "the paper's local samples solve every scene: the test cannot tell";
}

TEST(BEEM_Estimator, small_planar_supports_are_completed_off_the_plane) {
    // At N = 100 and 10% inliers with 70% of them on one plane, the true support is 6-7 members on
    // the plane and 2-3 off it. A local sample (half of S_best and one extra) fixes the epipole
    // along one line only, and a rank-2 fit of such a support can drop its members off the plane:
    // S_best stops on the plane with one member off it, or is returned without a model.
    // BEEMParams::planeAndParallax completes it by F = [e']_x H. Where the true F's own support
    // reaches the support of P_om = 1 and the eight-point minimum, every search must succeed, with
    // the inliers off the plane (isSuccess asks for half of them), unless its S_best has at least
    // the true F's support (the plane and as many chance matches as there are inliers off it: the
    // search maximises the support, and cannot tell them apart). Without the completion
    // fewer must succeed, or the test could not tell.
    int reachable = 0, solved = 0, solvedWithout = 0, ties = 0;
    for (int s = 1; s <= 20; s++) {
        const TwoViewCase c = usableSubset(syntheticScene(SCENE_DOMINANT_PLANE, 0.1, 0.7, 100, s));
        BEEMParams params, without;
        params.randomSeed = without.randomSeed = s - 1;
        without.planeAndParallax = false;
        const SiftSupport support(c.keypoints1, c.keypoints2, params.threshold, params.pointOffset);
        const int trueSupport = support.count(Matx33d(c.F));
        if (trueSupport < std::max(8, certainSupport((int)c.ratios.size()))) continue;
        reachable++;
        Mat mask, withoutMask;
        BEEMReport report;
        const Mat F = findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, mask, params, report);
        const Mat withoutF =
            findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, withoutMask, without);
        solvedWithout += !withoutF.empty() && isSuccess(c, withoutMask);
        EXPECT_FALSE(F.empty()) << "seed " << s << ": the true F has " << trueSupport << " supporters";
        if (F.empty()) continue;
        expectValidBeemModel(c, F, mask, params.threshold);
        const bool success = isSuccess(c, mask);
        EXPECT_TRUE(success || report.bestSupport >= trueSupport)
            << "seed " << s << ": S_best has " << report.bestSupport << " members, the true F " << trueSupport
            << " supporters";
        solved += success;
        ties += !success;
    }
    std::printf(
        "planar small supports: %d reachable scenes, %d solved (%d with an S_best of the true "
        "support or more that misses it), %d without the completion\n",
        reachable, solved, ties, solvedWithout);
    EXPECT_GE(reachable, 5) << "too few scenes in which a model must be returned for the test to tell";
    EXPECT_LT(solvedWithout, solved) << "the completion solves no scene that the search without it does not";
}

// Repeated-structure scenes 1-240 (N = 300, 10-20% inliers, 50-67% of them on the plane), each
// searched with the defaults and with @p switchOff applied (which turns @p rule off): the generator
// must make 200 of them at least, every model of the defaults must be valid, and the defaults must
// solve more of them than the search without the rule. @p name labels the printed counts.
void expectRepeatedStructureGain(void (*switchOff)(BEEMParams&), const char* name, const char* rule) {
    int scenes = 0, solved = 0, solvedWithout = 0;
    for (int s = 1; s <= 240; s++) {
        const double f = (s - 1) / 239.0, g = ((7 * (s - 1)) % 240) / 239.0;
        TwoViewCase c;
        try {
            c = usableSubset(syntheticScene(SCENE_REPEATED_STRUCTURE, 0.1 + 0.1 * f, 0.5 + 0.17 * g, 300, s));
        } catch (const cv::Exception&) {  // no room for the repeated-structure outliers
            continue;
        }
        scenes++;
        BEEMParams params, without;
        params.randomSeed = without.randomSeed = s - 1;
        switchOff(without);
        Mat mask, withoutMask;
        const Mat F = findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, mask, params);
        const Mat withoutF =
            findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, withoutMask, without);
        if (!F.empty()) {
            expectValidBeemModel(c, F, mask, params.threshold);
        }
        solved += !F.empty() && isSuccess(c, mask);
        solvedWithout += !withoutF.empty() && isSuccess(c, withoutMask);
    }
    std::printf("%s: %d of %d repeated-structure scenes solved, %d without %s\n", name, solved, scenes,
                solvedWithout, rule);
    EXPECT_GE(scenes, 200);
    EXPECT_GT(solved, solvedWithout) << rule << " solves no scene more than the search without it";
}

// The search on @p c (BEEMParams::randomSeed @p seed) with the defaults and with @p switchOff applied
// must be the same: a model or none in both, the same samples and exploitations, F and mask. The
// defaults' F and report are returned in @p F and @p report.
void expectSameSearch(const TwoViewCase& c, int seed, void (*switchOff)(BEEMParams&),
                      const std::string& label, Mat& F, BEEMReport& report) {
    BEEMParams params, without;
    params.randomSeed = without.randomSeed = seed;
    switchOff(without);
    Mat mask, withoutMask;
    BEEMReport withoutReport;
    F = findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, mask, params, report);
    const Mat withoutF =
        findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, withoutMask, without, withoutReport);
    ASSERT_EQ(F.empty(), withoutF.empty()) << label;
    EXPECT_EQ(withoutReport.iterations, report.iterations) << label;
    EXPECT_EQ(withoutReport.exploitations, report.exploitations) << label;
    if (!F.empty()) {
        EXPECT_EQ(0, cvtest::norm(F, withoutF, NORM_INF)) << label;
    }
    EXPECT_EQ(0, cvtest::norm(mask, withoutMask, NORM_INF)) << label;
}

// The 20 general scenes at 70% inliers (N = 300, seeds 1-20), on which a rule for hard scenes must
// leave the search as it is: expectSameSearch with and without @p switchOff, a model found, and
// @p whyIdle asserting on each default search's report why the rule could not act there.
void expectIdleAtHighInlierRate(void (*switchOff)(BEEMParams&),
                                const std::function<void(const BEEMReport&, const std::string&)>& whyIdle) {
    for (int s = 1; s <= 20; s++) {
        const TwoViewCase c = usableSubset(syntheticScene(SCENE_GENERAL, 0.7, 0.0, 300, s));
        const std::string label = format("general scene, seed %d", s);
        Mat F;
        BEEMReport report;
        expectSameSearch(c, s - 1, switchOff, label, F, report);
        ASSERT_FALSE(F.empty()) << label;
        whyIdle(report, label);
    }
}

TEST(BEEM_Estimator, two_plane_supports_are_completed_off_the_first) {
    // Repeated texture: wrong matches that join points of the plane to copies of their matches one
    // period away lie on a second homography, and with the plane's right matches they make one F.
    // Such an S_best is not degenerate and reaches P_q = 1, and the global samples that confirm it
    // rarely reveal the true F's larger support (the inliers off the plane).
    // BEEMParams::completeTwoPlanes completes it off the first plane before it is confirmed. Over
    // repeated-structure scenes, the searches with it must succeed more often than without, and
    // every model must be valid. Without a plane (general scenes) it must change nothing: a plane
    // must hold half of S_best for the test to run.
    const auto off = [](BEEMParams& p) { p.completeTwoPlanes = false; };
    expectRepeatedStructureGain(off, "two-plane supports", "the completion");

    for (int s = 1; s <= 20; s++) {
        const TwoViewCase c = usableSubset(syntheticScene(SCENE_GENERAL, 0.1 + 0.01 * s, 0.0, 300, s));
        Mat F;
        BEEMReport report;
        expectSameSearch(c, s - 1, off, format("general scene, seed %d", s), F, report);
    }
}

TEST(BEEM_Estimator, unlikely_confirming_supports_are_exploited) {
    // The global samples that confirm a small, non-degenerate S_best send a hypothesis to
    // exploitation only when its raw 2-SIFT support beats the global state's largest one, which
    // may come from a sample whose model happened to generalise well (on repeated texture, a
    // wrong S_best of a plane and the wrong matches of its copies). BEEMParams::
    // exploitUnlikelySupports also exploits the hypotheses whose support chance would hardly give.
    // Over repeated-structure scenes (these seeds are not the training sets', which chose the rule)
    // the searches with it must succeed more often than without, and every model must be valid.
    // An S_best of 64 members or more must not see the rule at all (without that bound, 3 of the
    // 20 searches at 70% inliers below differ).
    const auto off = [](BEEMParams& p) { p.exploitUnlikelySupports = false; };
    expectRepeatedStructureGain(off, "unlikely supports", "the rule");
    // 70% inliers: confirming hypotheses of S_best's own model with a little less than 90% of
    // their support inside it are common, which the rule would exploit without its bound.
    expectIdleAtHighInlierRate(off, [](const BEEMReport& report, const std::string& label) {
        ASSERT_GE(report.bestSupport, 64) << label << ": S_best too small for this check";
    });
}

TEST(BEEM_Estimator, chance_supports_are_not_exploited_before_confirmation) {
    // BEEMParams::skipChanceSupports: until P_q = 1, a global hypothesis of 3-7 supporters whose P_om
    // is under 0.9 is not exploited. Where even three supporters have P_om >= 0.9 (|C| up to about
    // 330) the rule cannot act: the search must be the same with and without it.
    const auto off = [](BEEMParams& p) { p.skipChanceSupports = false; };
    const Ptr<OutlierSupportDistribution> pom = OutlierSupportDistribution::createDefault();
    for (int s = 1; s <= 10; s++) {
        const TwoViewCase c =
            usableSubset(syntheticScene(SCENE_GENERAL, s <= 5 ? 0.1 : 0.2, 0.0, 300, 700 + s));
        const std::string label = format("N = 300, seed %d", 700 + s);
        ASSERT_GE(bestModelPom(*pom, 3, (int)c.ratios.size(), BEEMParams().outlierSupportLimit), 0.9)
            << label << ": the rule could act here";
        Mat F;
        BEEMReport report;
        expectSameSearch(c, s, off, label, F, report);
        EXPECT_EQ(0, report.chanceSupports) << label;
    }
    // At N = 10000 and 10% inliers (|C| about 5000, where chance models have 3-9 supporters) the
    // first samples' chance supports are skipped: every scene is solved as without the rule, with
    // fewer exploitations in all, and with the rule off none is counted.
    int skipped = 0, exploitations = 0, exploitationsWithout = 0;
    BEEMParams without;
    off(without);
    for (int s = 1; s <= 8; s++) {
        const TwoViewCase c = usableSubset(syntheticScene(SCENE_GENERAL, 0.1, 0.0, 10000, 710 + s));
        const std::string label = format("N = 10000, seed %d", 710 + s);
        const OnAndOff r = estimateOnAndOff(c, BEEMParams(), without, s);
        EXPECT_TRUE(r.successOn) << label;
        EXPECT_TRUE(r.successOff) << label << ": not solved without the rule";
        EXPECT_EQ(0, r.off.chanceSupports) << label;
        skipped += r.on.chanceSupports;
        exploitations += r.on.exploitations;
        exploitationsWithout += r.off.exploitations;
    }
    std::printf("chance supports: %d skipped; exploitations %d with the rule, %d without\n", skipped,
                exploitations, exploitationsWithout);
    EXPECT_GT(skipped, 0) << "no chance support was skipped";
    EXPECT_LT(exploitations, exploitationsWithout);
}

TEST(BEEM_Estimator, degenerate_sweeps_draw_global_samples_too) {
    // On repeated texture a wrong S_best can be a plane of the texture's right matches and of wrong
    // ones one period away, or wrong matches gathered in one region: assessed degenerate, it is
    // swept by local samples, which do not leave it. BEEMParams::globalSamplesInSweep draws every
    // other sample of the sweep globally, up to eq. (1)'s bound. Over repeated-structure scenes
    // (not the training sets' seeds, which chose the rule) the searches with it must succeed more
    // often than without, and every model must be valid. A search whose S_best is never assessed
    // degenerate (general scenes at 70% inliers) must not see the rule at all.
    const auto off = [](BEEMParams& p) { p.globalSamplesInSweep = false; };
    expectRepeatedStructureGain(off, "global samples in the sweep", "the rule");
    expectIdleAtHighInlierRate(off, [](const BEEMReport& report, const std::string& label) {
        ASSERT_FALSE(report.degenerateSupport) << label << ": S_best degenerate, the rule could act";
    });
}

// ---- bad input -------------------------------------------------------------------------------

TEST(BEEM_API, bad_input_throws_naming_the_argument) {
    std::vector<KeyPoint> k1(10, KeyPoint(Point2f(10, 10), 4.f, 0.f)), k2 = k1;
    std::vector<float> r(10, 0.5f);
    std::vector<KeyPoint> shorter(k2.begin(), k2.end() - 1);
    expectThrowNaming([&] { findFundamentalMatBEEM(k1, shorter, r); }, "keypoints2");
    expectThrowNaming([&] { findFundamentalMatBEEM(k1, k2, std::vector<float>(9, 0.5f)); }, "ratios");
    std::vector<float> bad = r;
    bad[4] = std::numeric_limits<float>::quiet_NaN();
    expectThrowNaming([&] { findFundamentalMatBEEM(k1, k2, bad); }, "ratios[4]");
    bad[4] = 1.5f;
    expectThrowNaming([&] { findFundamentalMatBEEM(k1, k2, bad); }, "ratios[4]");
    bad[4] = -0.1f;
    expectThrowNaming([&] { findFundamentalMatBEEM(k1, k2, bad); }, "ratios[4]");
    expectThrowNaming([&] { findFundamentalMatBEEM(k1, k2, std::vector<int>(10, 0)); }, "ratios");
    std::vector<KeyPoint> kb = k1;
    kb[2].pt.x = std::numeric_limits<float>::infinity();
    expectThrowNaming([&] { findFundamentalMatBEEM(kb, k2, r); }, "keypoints1[2]");
    kb = k2;
    kb[3].size = -1.f;
    expectThrowNaming([&] { findFundamentalMatBEEM(k1, kb, r); }, "keypoints2[3].size");
    BEEMParams p;
    p.threshold = 0;
    expectThrowNaming([&] { findFundamentalMatBEEM(k1, k2, r, noArray(), p); }, "threshold");
    p = BEEMParams();
    p.confidence = 1.0;
    expectThrowNaming([&] { findFundamentalMatBEEM(k1, k2, r, noArray(), p); }, "confidence");
    for (double gain : {-0.01, 1.0, std::numeric_limits<double>::quiet_NaN()}) {
        p = BEEMParams();
        p.exploitationRestartGain = gain;
        expectThrowNaming([&] { findFundamentalMatBEEM(k1, k2, r, noArray(), p); },
                          "exploitationRestartGain");
    }
    for (int settled : {-1, std::numeric_limits<int>::min()}) {
        p = BEEMParams();
        p.exploitationSettledSamples = settled;
        expectThrowNaming([&] { findFundamentalMatBEEM(k1, k2, r, noArray(), p); },
                          "exploitationSettledSamples");
    }
}

TEST(BEEM_API, used_priors_are_the_shipped_ones_of_the_detector_unless_set) {
    // Empty Ptrs by default (the detector chooses); usedRatioPrior() / usedOutlierSupport() are
    // never empty (what a binding can hand out), and setting a prior is what a call uses.
    BEEMParams p;
    EXPECT_TRUE(p.ratioPrior.empty());
    EXPECT_TRUE(p.outlierSupport.empty());
    for (int d : {beem::DETECTOR_SIFT, beem::DETECTOR_ORB, beem::DETECTOR_AKAZE}) {
        p.detector = d;
        EXPECT_EQ(beem::RatioPrior::createDefault(d).get(), p.usedRatioPrior().get()) << d;
        EXPECT_EQ(beem::OutlierSupportDistribution::createDefault(d).get(), p.usedOutlierSupport().get())
            << d;
    }
    const TwoViewCase c = syntheticScene(SCENE_GENERAL, 0.5, 0, 300, 3);
    BEEMParams shipped, explicitPriors, swapped;
    explicitPriors.setRatioPrior(beem::RatioPrior::createDefault());
    explicitPriors.setOutlierSupport(beem::OutlierSupportDistribution::createDefault());
    EXPECT_EQ(beem::RatioPrior::createDefault().get(), explicitPriors.usedRatioPrior().get());
    Mat m1, m2, m3;
    BEEMReport r1, r3;
    const Mat F1 = findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, m1, shipped, r1);
    const Mat F2 = findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, m2, explicitPriors);
    ASSERT_FALSE(F1.empty());
    EXPECT_EQ(0, cvtest::norm(F1, F2, NORM_INF));
    EXPECT_EQ(0, cvtest::norm(m1, m2, NORM_INF));
    // A prior with the inlier and outlier samples swapped is the one used: alpha-hat follows it.
    const Ptr<beem::RatioPrior> prior = beem::RatioPrior::createDefault();
    swapped.setRatioPrior(makePtr<beem::RatioPrior>(prior->outlierSamples(), prior->inlierSamples()));
    findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, m3, swapped, r3);
    EXPECT_GT(r1.estimatedInlierRate, 0.3);
    EXPECT_LT(r3.estimatedInlierRate, 0.5 * r1.estimatedInlierRate);
}

TEST(BEEM_API, too_few_usable_correspondences_give_an_empty_Mat) {
    std::vector<KeyPoint> k1(5, KeyPoint(Point2f(10, 10), 4.f, 0.f)), k2 = k1;
    std::vector<double> r(5, 0.95);  // all above the ratio threshold
    r[0] = 0.3;
    Mat mask;
    BEEMReport report;
    Mat F = findFundamentalMatBEEM(k1, k2, r, mask, BEEMParams(), report);
    EXPECT_TRUE(F.empty());
    ASSERT_EQ(5, mask.rows);
    EXPECT_EQ(0, countNonZero(mask));
    EXPECT_EQ(1, report.usedCorrespondences);
    EXPECT_EQ(BEEMReport::STOP_NONE, report.stopReason);
    // No correspondences at all.
    F = findFundamentalMatBEEM(std::vector<KeyPoint>(), std::vector<KeyPoint>(), std::vector<float>(), mask);
    EXPECT_TRUE(F.empty());
}

TEST(BEEM_API, every_mask_kind_gets_the_same_mask) {
    // The mask is written straight into a Mat or a vector that is one block, and through copyTo
    // into anything else: a UMat, a column of a larger Mat (which must keep its other columns).
    SyntheticSceneParams p;
    p.numCorrespondences = 301;  // an odd count: rows of the wider Mat below are not one block
    p.inlierRate = 0.5;
    p.seed = 7;
    const TwoViewCase c = usableSubset(makeSyntheticScene(p));
    Mat reference;
    const Mat F = findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, reference);
    ASSERT_FALSE(F.empty());
    const int n = (int)c.ratios.size();
    ASSERT_EQ(n, reference.rows);
    ASSERT_GT(countNonZero(reference), 8);

    std::vector<uchar> asVector;
    findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, asVector);
    EXPECT_EQ(0, cvtest::norm(reference, Mat(asVector), NORM_INF));

    Mat preallocated(n, 1, CV_8U, Scalar(7));  // the right size and type: written in place
    const uchar* data = preallocated.data;
    findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, preallocated);
    EXPECT_EQ(data, preallocated.data);
    EXPECT_EQ(0, cvtest::norm(reference, preallocated, NORM_INF));

    Mat wide(n, 3, CV_8U, Scalar(9));
    Mat column = wide.col(1);
    ASSERT_FALSE(column.isContinuous());
    findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, column);
    EXPECT_EQ(0, cvtest::norm(reference, wide.col(1), NORM_INF));
    EXPECT_EQ(n, countNonZero(wide.col(0) == 9));
    EXPECT_EQ(n, countNonZero(wide.col(2) == 9));

    UMat asUMat;
    findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, asUMat);
    EXPECT_EQ(0, cvtest::norm(reference, asUMat.getMat(ACCESS_READ), NORM_INF));
}

}  // namespace
}  // namespace opencv_test
