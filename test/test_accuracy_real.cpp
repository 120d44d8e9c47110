// This file is part of the beem module. See README.md at the top of the repository.
//
// BEEM against cv::findFundamentalMat on real image pairs with known geometry: the rectified aloe
// pair with its ground-truth disparity, the pairs of a chessboard-calibrated stereo rig, and pairs of
// unrelated images. The sample images must be in sampleDataDir() (scripts/setup.sh puts them there).
#include <iomanip>
#include <iostream>

#include "test_accuracy_common.hpp"
#include "test_precomp.hpp"

namespace opencv_test {
namespace {

int countLabelled(const TwoViewCase& c, const Mat& mask) {
    int found = 0;
    for (size_t i = 0; i < c.labels.size(); i++)
        found += c.labels[i] != LABEL_OUTLIER && (mask.empty() || mask.at<uchar>((int)i) != 0);
    return found;
}

TEST(BEEM_Accuracy_Real, aloe_recall_of_ground_truth_inliers) {
    const TwoViewCase& full = aloeCase();
    const TwoViewCase usable = usableSubset(full);
    const int inliers = countLabelled(usable, Mat());
    // The labelling itself: aloe is a well-textured pair, most distinctive matches are right.
    ASSERT_GT(inliers, 500) << full.description;
    const std::string name = "aloe, SIFT at 1/2 scale, GT disparity (" + usableSummary({usable}) + ")";
    saveCaseIfRequested(name, 0, usable);
    // alpha from the same matches labelled with their ambiguous ones set apart (labelledTestCases).
    const LabelledRealCase& labelled = labelledTestCases(false).front();
    ASSERT_EQ("aloe", labelled.kind);
    ASSERT_EQ(full.ratios, labelled.c.ratios);
    // Ten seeds: the table's median time per method is then that of ten calls (with three, BEEM
    // against USAC_DEFAULT on this pair came out either way from one run of the suite to the next).
    for (int seed = 0; seed < 10; seed++) {
        const std::vector<MethodRun> runs = runAllMethods(name, usable, seed, labelled.inlierRate);
        ASSERT_FALSE(runs[METHOD_BEEM].F.empty()) << "seed " << seed;
        const double recall = (double)countLabelled(usable, runs[METHOD_BEEM].mask) / inliers;
        EXPECT_GE(recall, 0.9) << "seed " << seed << ": " << full.description;
    }
    expectBeemNotBehindUsac(name);
}

// Per method, the RMS symmetric epipolar distance of its F on each rig pair's corners, for seeds
// 0..2 (runs: pair x seed): computed once, the runs added to the table once.
struct CornerErrors {
    std::string sceneSet;
    std::vector<std::vector<double>> perMethod;
};

const CornerErrors& chessboardCornerErrors() {
    static const CornerErrors errors = [] {
        const ChessboardRig& rig = chessboardRig();
        std::vector<TwoViewCase> cases;
        std::vector<double> rates;
        for (const LabelledRealCase& l : labelledTestCases(false))
            if (l.kind == "chessboard") {
                cases.push_back(usableSubset(l.c));  // makeChessboardCase(rig, k), k in order
                rates.push_back(l.inlierRate);
            }
        CV_Assert(cases.size() == rig.pairs.size());
        CornerErrors e;
        e.sceneSet =
            format("chessboard rig, %zu pairs, undistorted (%s)", cases.size(), usableSummary(cases).c_str());
        e.perMethod.resize(METHOD_COUNT);
        for (size_t k = 0; k < cases.size(); k++) {
            saveCaseIfRequested(e.sceneSet, (int)k, cases[k]);
            for (int seed = 0; seed < 3; seed++) {
                const std::vector<MethodRun> runs = runAllMethods(e.sceneSet, cases[k], seed, rates[k]);
                for (int m = 0; m < METHOD_COUNT; m++)
                    e.perMethod[m].push_back(rmsSymmetricEpipolarDistance(runs[m].F, rig.pairs[k].corners1,
                                                                          rig.pairs[k].corners2));
            }
        }
        return e;
    }();
    return errors;
}

// Runs whose F is within 1.5 px RMS symmetric epipolar distance of the pair's corners.
int goodRuns(const std::vector<double>& errors) {
    return (int)std::count_if(errors.begin(), errors.end(), [](double x) { return x < 1.5; });
}

TEST(BEEM_Accuracy_Real, chessboard_rig_pairs) {
    const ChessboardRig& rig = chessboardRig();
    // The ground truth: each camera's calibration and the one F of the rig fit the corners.
    std::vector<Point2f> all1, all2;
    for (const ChessboardPair& p : rig.pairs) {
        all1.insert(all1.end(), p.corners1.begin(), p.corners1.end());
        all2.insert(all2.end(), p.corners2.begin(), p.corners2.end());
    }
    EXPECT_LT(rig.reprojectionError1, 1.0);
    EXPECT_LT(rig.reprojectionError2, 1.0);
    const double rigError = rmsSymmetricEpipolarDistance(rig.F, all1, all2);
    ASSERT_LT(rigError, 0.5) << "the rig's F does not fit its own corners";
    ASSERT_GE(rig.pairs.size(), 10u);

    const CornerErrors& errors = chessboardCornerErrors();
    std::cout << "Chessboard rig: calibration RMS " << rig.reprojectionError1 << " / "
              << rig.reprojectionError2 << " px, rig F on all corners " << rigError
              << " px. Runs (pair x seed) whose F is within 1.5 px "
              << "RMS symmetric epipolar distance of the pair's corners:\n";
    for (int m = 0; m < METHOD_COUNT; m++) {
        std::vector<double> sorted = errors.perMethod[m];
        std::sort(sorted.begin(), sorted.end());
        std::cout << "  " << std::setw(14) << std::left << methodName(m) << std::right
                  << goodRuns(errors.perMethod[m]) << " / " << sorted.size() << ", median "
                  << sorted[sorted.size() / 2] << " px\n";
    }
    // Most runs: on a few pairs the SIFT matches are mostly on the desk or keyboard (a plane with
    // repeated texture) and every method's F is off on the board.
    const int beemGood = goodRuns(errors.perMethod[METHOD_BEEM]);
    const int beemRuns = (int)errors.perMethod[METHOD_BEEM].size();
    EXPECT_GE(3 * beemGood, 2 * beemRuns)
        << "BEEM's F is within 1.5 px on " << beemGood << " of " << beemRuns;
    expectBeemNotBehindUsac(errors.sceneSet);
}

// The bar of issue #12: BEEM's F within 1.5 px of the corners on at least 95% of the runs, and on
// no fewer runs than the best USAC flag's. The second half holds (BEEM 34 of 39, USAC_DEFAULT
// 33), the first does not, hence disabled; run it with --gtest_also_run_disabled_tests. Where the
// runs are lost (pairs counted from 0, seeds 0-2; measured on 2026-12-24, with
// BEEMParams::countLocationsOnce; pair 7 on 2026-12-25, with BEEMParams::exploitUnlikelySupports):
// - pair 2 (all three seeds, every method): its matches sit in one region and every method's F is
//   72-93 px off on the board (the ground-truth F fits the matches worse than those: truncated
//   Sampson cost 243 against 235). On pair 7 the USAC flags' F is 1.9 px off in every run, BEEM's
//   on seed 1 only (0.31-0.34 px on seeds 0 and 2); there the 1.9 px model has more support and a
//   lower truncated Sampson cost than the 0.31 px one. So 95% (37 runs) is out of reach of every
//   method on this rig. With BEEMParams::exploitUnlikelySupports (chosen on the training sets,
//   not on this rig) seed 1 is within 0.34 px as well.
// - pair 8, which BEEM lost in all three runs (2.4-7.3 px) before countLocationsOnce, is now within
//   0.3 px in each. Its extra members were wrong matches on the board's repeated squares, 70-80 px
//   along the epipolar lines, and about 15% of every support were twins: matches repeated at the
//   same two locations with another orientation (13% of the pair's matches are such twins, 16% of
//   its wrong ones), each counted twice. The rule was chosen on training scenes with twins, not
//   on this pair (BEEMParams::countLocationsOnce).
// - pair 1, seeds 1 and 2 (3.5 and 43 px): a wrong support confirmed at P_q = 1 by the global
//   samples of eq. (1) at its share of the P_in mass, where the other seeds find the true one
//   (before the rule, pair 1 lost seeds 0 and 1 in the same way, with supports of 120 and 119
//   members against USAC_DEFAULT's 130 centres; which seeds lose moves with the search's order of
//   C).
// - pair 11, seed 2 (66 px before 2026-12-25), now within 0.2 px: its S_best of 107 members in one
//   region (the true one has 161) was assessed degenerate and swept by 199 local samples, which
//   never left it. BEEMParams::globalSamplesInSweep (chosen on the training sets, not on this rig)
//   also draws global samples in that sweep, one of which finds the true model.
TEST(BEEM_Accuracy_Real, DISABLED_chessboard_rig_corner_error_bar) {
    const CornerErrors& errors = chessboardCornerErrors();
    const int beemGood = goodRuns(errors.perMethod[METHOD_BEEM]);
    const int runs = (int)errors.perMethod[METHOD_BEEM].size();
    int bestUsac = 0, bestUsacMethod = METHOD_USAC_DEFAULT;
    for (int m = METHOD_USAC_DEFAULT; m <= METHOD_USAC_FAST; m++)
        if (goodRuns(errors.perMethod[m]) > bestUsac) {
            bestUsac = goodRuns(errors.perMethod[m]);
            bestUsacMethod = m;
        }
    EXPECT_GE(100 * beemGood, 95 * runs) << "BEEM's F is within 1.5 px on " << beemGood << " of " << runs;
    EXPECT_GE(beemGood, bestUsac) << "BEEM " << beemGood << ", " << methodName(bestUsacMethod) << " "
                                  << bestUsac << " of " << runs;
}

// Every match of two unrelated images is wrong: the right answer is no model. Returns the number
// of BEEM runs (seeds 0 .. seeds-1) that returned a model anyway, and checks that each of them
// ended on the prior's verdict (BEEMParams::unrelatedInlierRate), not by chance in the search.
// The search with that rule off is run too, and what it returns printed: it is not asserted, since
// on repeated texture the search alone returns chance models (graf1 / left01 2 of 10 runs, left01 /
// graf1 10 of 10, once the small-support rules, BEEMParams::wholeSmallBestFit and the refinement's
// pencil, were added; none before them, when only the eight-inlier minimum kept them out).
int modelsOnUnrelatedPair(const std::string& image1, const std::string& image2, double scale2, int seeds,
                          std::string& name) {
    const TwoViewCase usable = usableSubset(
        makeUnrelatedCase(sampleDataDir() + "/" + image1, sampleDataDir() + "/" + image2, 1, scale2));
    name = format("unrelated %s / %s (usable N %zu)", image1.c_str(), image2.c_str(), usable.ratios.size());
    saveCaseIfRequested(name, 0, usable);
    int models = 0, searchedModels = 0;
    for (int seed = 0; seed < seeds; seed++) {
        const std::vector<MethodRun> runs = runAllMethods(name, usable, seed, 0.0);
        models += !runs[METHOD_BEEM].F.empty();
        EXPECT_EQ(BEEMReport::STOP_UNRELATED, runs[METHOD_BEEM].stopReason)
            << name << ", seed " << seed << ": alpha-hat " << runs[METHOD_BEEM].estimatedInlierRate;
        BEEMParams searched;
        searched.randomSeed = seed;
        searched.unrelatedInlierRate = 0;
        searchedModels +=
            !findFundamentalMatBEEM(usable.keypoints1, usable.keypoints2, usable.ratios, noArray(), searched)
                 .empty();
    }
    std::cout << name << ": searched with unrelatedInlierRate = 0, " << searchedModels << " of " << seeds
              << " runs return a model\n";
    return models;
}

TEST(BEEM_Accuracy_Real, unrelated_pair_gives_no_model) {
    std::string name;
    const int seeds = 10;
    EXPECT_EQ(0, modelsOnUnrelatedPair("box.png", "aloeL.jpg", 0.5, seeds, name)) << name;
    expectBeemNotBehindUsac(name);
}

TEST(BEEM_Accuracy_Real, unrelated_pair_with_more_chance_matches) {
    // With about 120 usable matches P_q = 1 needs a best support of about 14 (P_om = 1 once a
    // model at BEEMParams::outlierSupportLimit, 3.5% of |C|, would have fewer chance supporters
    // but for a 1/1000 chance), against about 4 for a model at that rate. Chance models on this
    // pair's repeated texture reach it (left01 / graf1: 7-11 of 65 at P_q = 1), so the prior's
    // alpha-hat is what must tell. Both directions, which differ in their matches.
    std::string name;
    const int seeds = 10;
    EXPECT_EQ(0, modelsOnUnrelatedPair("graf1.png", "left01.jpg", 1, seeds, name)) << name;
    expectBeemNotBehindUsac(name);
    EXPECT_EQ(0, modelsOnUnrelatedPair("left01.jpg", "graf1.png", 1, seeds, name)) << name;
}

// The test pairs with image 2 degraded (labelledTestCases(true): rescale 0.5-0.7, blur 1-2, noise
// 3-8, JPEG 30-60, two copies of each pair), one seed per copy: a row of the table per set. graf is
// a plane and does not determine F: its copies are only in BEEM_Prior_Real.
TEST(BEEM_Accuracy_Real, degraded_copies) {
    std::vector<const LabelledRealCase*> aloe, board;
    for (const LabelledRealCase& l : labelledTestCases(true)) (l.kind == "aloe" ? aloe : board).push_back(&l);
    board.erase(std::remove_if(board.begin(), board.end(),
                               [](const LabelledRealCase* l) { return l->kind != "chessboard"; }),
                board.end());
    ASSERT_FALSE(aloe.empty());
    ASSERT_FALSE(board.empty());
    for (const auto* set : {&aloe, &board}) {
        std::vector<TwoViewCase> usable;
        for (const LabelledRealCase* l : *set) usable.push_back(usableSubset(l->c));
        const std::string name =
            format("%s, image 2 degraded, %zu copies (%s)", set == &aloe ? "aloe" : "chessboard rig",
                   usable.size(), usableSummary(usable).c_str());
        for (size_t k = 0; k < usable.size(); k++) {
            saveCaseIfRequested(name, (int)k, usable[k]);
            runAllMethods(name, usable[k], (int)k, (*set)[k]->inlierRate);
        }
        expectBeemNotBehindUsac(name);
    }
}

}  // namespace
}  // namespace opencv_test
