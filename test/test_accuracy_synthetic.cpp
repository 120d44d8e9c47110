// This file is part of the beem module. See README.md at the top of the repository.
//
// BEEM against cv::findFundamentalMat's USAC and classic flags on synthetic scene sets after the
// paper's Table I, every method on the same usable correspondences in the same run.
#include "test_accuracy_common.hpp"
#include "test_precomp.hpp"

namespace opencv_test {
namespace {

// A scene set: `runs` scenes whose inlier rate and degenerate share step through the given ranges.
// SyntheticSceneParams::inlierRate is of all N; outliers have higher ratios than inliers, so the
// ratio threshold keeps about 0.45 of the outliers and 0.96 of the inliers, and the usable inlier
// rate is about twice the nominal one at these rates. The ranges below are chosen for the usable
// rates the set's comment states; the table prints the rates measured.
struct SceneSet {
    const char* kindName;
    int kind;
    int n;                  // N before the ratio threshold
    double rate0, rate1;    // nominal inlier rate, first and last scene
    double share0, share1;  // degenerate share of the inliers
    int runs;
    uint64 seed;  // scene seeds seed .. seed + runs - 1; method seeds 0 .. runs - 1
    // 15-30% usable inliers with a dominant degeneracy: where BEEM must succeed in >= 90% of the runs.
    bool hardRegime;
};

void PrintTo(const SceneSet& s, std::ostream* out) { *out << s.kindName << " N=" << s.n << " x" << s.runs; }

// Time budget (2 cores, the whole suite < 3 minutes): FM_RANSAC runs its 10000 iterations on every
// hard scene, ~0.25 s at N=300 and ~0.8 s at N=3000; the other methods together take about as much
// again at N=300 and a third of it at N=3000. Hence 20 scenes per set at N <= 300 (the paper's 20
// runs per scene; one run is 5 points of success rate), 10 at N=1000, 5 at N=3000.
const SceneSet kSceneSets[] = {
    // Table I's Flowerpot: 17% inliers, 70% of them in one small region.
    {"small region", SCENE_SMALL_REGION, 300, 0.08, 0.155, 0.7, 0.9, 20, 1000, true},
    // Book, Board, Indoor: 17-27% inliers, 78-88% of them on a plane.
    {"dominant plane", SCENE_DOMINANT_PLANE, 300, 0.08, 0.155, 0.7, 0.9, 20, 2000, true},
    // Cars: 17% inliers, 74% of them in several small regions.
    {"several regions", SCENE_SEVERAL_REGIONS, 300, 0.08, 0.155, 0.7, 0.9, 20, 3000, true},
    // Outdoor: 10% inliers, no degeneracy (usable 10-20%).
    {"no degeneracy", SCENE_GENERAL, 300, 0.05, 0.105, 0, 0, 20, 4000, false},
    // Few correspondences, many inliers (usable 30-60%), mild degeneracy.
    {"small region", SCENE_SMALL_REGION, 100, 0.17, 0.41, 0, 0.5, 20, 5000, false},
    // More correspondences, same hard regime.
    {"dominant plane", SCENE_DOMINANT_PLANE, 1000, 0.08, 0.155, 0.7, 0.9, 10, 6000, true},
    // Below the hard regime: usable 10-15% inliers.
    {"several regions", SCENE_SEVERAL_REGIONS, 1000, 0.05, 0.076, 0.5, 0.7, 10, 7000, false},
    // Many correspondences, 90% of the inliers on the plane.
    {"dominant plane", SCENE_DOMINANT_PLANE, 3000, 0.08, 0.155, 0.9, 0.9, 5, 8000, true},
    // Many correspondences, easy: usable 30-60% inliers, no degeneracy.
    {"no degeneracy", SCENE_GENERAL, 3000, 0.17, 0.41, 0, 0, 5, 9000, false},
    // A facade: half to two thirds of the inliers on a plane of repeated texture, and wrong matches
    // of that texture (half as many as the off-plane inliers) that pass the keypoint-shape test
    // (usable 20-35% inliers; at the hard regime's 15-30% BEEM succeeded in 18 of 20 runs).
    {"repeated structure", SCENE_REPEATED_STRUCTURE, 300, 0.1, 0.2, 0.5, 0.67, 20, 10000, false},
};

std::string percentRange(double a, double b) {
    return cvRound(100 * a) == cvRound(100 * b) ? format("%d%%", cvRound(100 * a))
                                                : format("%d-%d%%", cvRound(100 * a), cvRound(100 * b));
}

typedef testing::TestWithParam<SceneSet> BEEM_Accuracy_Synthetic;

TEST_P(BEEM_Accuracy_Synthetic, againstUsacOnTheSameScenes) {
    const SceneSet& set = GetParam();
    std::vector<TwoViewCase> cases;
    for (int i = 0; i < set.runs; i++) {
        // Rate and share step through their ranges in different orders, so that they do not vary together.
        const double f = set.runs > 1 ? (double)i / (set.runs - 1) : 0;
        const double g = set.runs > 1 ? (double)((7 * i) % set.runs) / (set.runs - 1) : 0;
        SyntheticSceneParams p;
        p.kind = set.kind;
        p.numCorrespondences = set.n;
        p.inlierRate = set.rate0 + (set.rate1 - set.rate0) * f;
        p.degenerateShare = set.share0 + (set.share1 - set.share0) * g;
        p.seed = set.seed + (uint64)i;
        cases.push_back(usableSubset(makeSyntheticScene(p)));
    }
    if (set.hardRegime)
        for (const TwoViewCase& c : cases) {
            // The set must be in the regime the 90% rule is about.
            EXPECT_GE(labelledInlierRate(c), 0.14) << c.description;
            EXPECT_LE(labelledInlierRate(c), 0.31) << c.description;
        }

    const std::string degeneracy =
        set.share1 > 0 ? ", deg " + percentRange(set.share0, set.share1) : std::string();
    const std::string name =
        format("%s%s, N=%d (%s)", set.kindName, degeneracy.c_str(), set.n, usableSummary(cases).c_str());
    for (int i = 0; i < set.runs; i++) {
        saveCaseIfRequested(name, i, cases[i]);
        runAllMethods(name, cases[i], i);
    }

    const double beem = accuracyTable().successRate(name, METHOD_BEEM);
    if (set.hardRegime) {
        EXPECT_GE(beem, 0.9) << name;
    }
    expectBeemNotBehindUsac(name);
}

INSTANTIATE_TEST_CASE_P(/**/, BEEM_Accuracy_Synthetic, testing::ValuesIn(kSceneSets));

}  // namespace
}  // namespace opencv_test
