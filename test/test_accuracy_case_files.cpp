// This file is part of the beem module. See README.md at the top of the repository.
//
// The accuracy results are reproducible: every method repeats exactly for a fixed seed, and a case
// written to a case file and read back gives every method the same input, so the same results
// (what samples/beem_eval relies on to rerun a scene of the suite).
#include <cstdio>

#include "test_accuracy_common.hpp"
#include "test_precomp.hpp"

namespace opencv_test {
namespace {

struct TempFile {
    explicit TempFile(const char* suffix) : path(cv::tempfile(suffix)) {}
    ~TempFile() { std::remove(path.c_str()); }
    String path;
};

void expectSameRun(const MethodRun& a, const MethodRun& b, const std::string& what) {
    ASSERT_EQ(a.F.empty(), b.F.empty()) << what;
    if (!a.F.empty()) {
        EXPECT_EQ(0, cvtest::norm(a.F, b.F, NORM_INF)) << what;
    }
    EXPECT_EQ(0, cvtest::norm(a.mask, b.mask, NORM_INF)) << what;
    EXPECT_EQ(a.iterations, b.iterations) << what;
}

// A hard scene, so that every method runs long enough for its random sampling to matter.
TwoViewCase hardScene() {
    SyntheticSceneParams p;
    p.kind = SCENE_DOMINANT_PLANE;
    p.numCorrespondences = 300;
    p.inlierRate = 0.1;
    p.degenerateShare = 0.8;
    p.seed = 77;
    return makeSyntheticScene(p);
}

TEST(BEEM_Accuracy_CaseFile, every_method_repeats_exactly_for_a_fixed_seed) {
    const TwoViewCase c = usableSubset(hardScene());
    for (int m = 0; m < METHOD_COUNT; m++) {
        const MethodRun a = runMethod(c, m, kAccuracyThreshold, kAccuracyMaxIters, 3);
        theRNG().state = 12345;  // what ran before must not matter
        const MethodRun b = runMethod(c, m, kAccuracyThreshold, kAccuracyMaxIters, 3);
        expectSameRun(a, b, methodName(m));
    }
}

void expectSameResultsAfterRoundTrip(const TwoViewCase& c, const char* suffix,
                                     const std::vector<int>& methods) {
    TempFile file(suffix);
    writeCase(file.path, c);
    const TwoViewCase back = readCase(file.path);
    ASSERT_EQ(c.ratios.size(), back.ratios.size());
    EXPECT_EQ(c.labels, back.labels);
    for (int m : methods) {
        const MethodRun a = runMethod(c, m, kAccuracyThreshold, kAccuracyMaxIters, 1);
        const MethodRun b = runMethod(back, m, kAccuracyThreshold, kAccuracyMaxIters, 1);
        expectSameRun(a, b, methodName(m) + " after " + suffix);
        const CaseScore sa = scoreRun(c, a), sb = scoreRun(back, b);
        EXPECT_EQ(sa.success, sb.success);
        EXPECT_EQ(sa.inliersFound, sb.inliersFound);
        EXPECT_EQ(sa.medianInlierError, sb.medianInlierError);
    }
}

TEST(BEEM_Accuracy_CaseFile, synthetic_case_gives_identical_results_after_a_round_trip) {
    std::vector<int> all;
    for (int m = 0; m < METHOD_COUNT; m++) all.push_back(m);
    // The whole case, not the usable subset: the ratio threshold must cut the same correspondences.
    expectSameResultsAfterRoundTrip(hardScene(), ".yml.gz", all);
}

TEST(BEEM_Accuracy_CaseFile, real_case_gives_identical_results_after_a_round_trip) {
    // SIFT keypoints carry every float bit of their position, size and angle.
    expectSameResultsAfterRoundTrip(aloeCase(), ".json", {METHOD_BEEM, METHOD_USAC_MAGSAC});
}

}  // namespace
}  // namespace opencv_test
