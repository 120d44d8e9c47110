// This file is part of the beem module. See README.md at the top of the repository.
#include <thread>

#include "test_precomp.hpp"

namespace opencv_test {
namespace {

TEST(BEEM_Threads, concurrent_calls_give_the_serial_results) {
    // Eight calls (different scenes, seeds and options), first one after another, then from four
    // threads at once, two each: the same F, mask and report.
    struct Result {
        Mat F, mask;
        BEEMReport report;
    };
    std::vector<TwoViewCase> calls;
    std::vector<BEEMParams> params;
    for (int i = 0; i < 8; i++) {
        SyntheticSceneParams p;
        p.kind = i % 3 == 0 ? SCENE_DOMINANT_PLANE : i % 3 == 1 ? SCENE_SMALL_REGION : SCENE_GENERAL;
        p.inlierRate = i % 2 ? 0.2 : 0.4;
        p.seed = 900 + i;
        calls.push_back(makeSyntheticScene(p));
        params.push_back(BEEMParams());
        params.back().randomSeed = i;
        params.back().sweepIfDegenerate = i % 4 != 3;
    }
    const auto run = [&](int i, Result& r) {
        const TwoViewCase& c = calls[i];
        r.F = findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, r.mask, params[i], r.report);
    };
    std::vector<Result> serial(calls.size()), concurrent(calls.size());
    for (size_t i = 0; i < calls.size(); i++) run((int)i, serial[i]);
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; t++)
        threads.emplace_back([&, t] {
            for (int i = t; i < (int)calls.size(); i += 4) run(i, concurrent[i]);
        });
    for (std::thread& t : threads) t.join();
    int models = 0;
    for (size_t i = 0; i < calls.size(); i++) {
        const Result &a = serial[i], &b = concurrent[i];
        ASSERT_EQ(a.F.empty(), b.F.empty()) << "call " << i;
        models += !a.F.empty();
        if (!a.F.empty()) {
            EXPECT_EQ(0, cvtest::norm(a.F, b.F, NORM_INF)) << "call " << i;
        }
        EXPECT_EQ(0, cvtest::norm(a.mask, b.mask, NORM_INF)) << "call " << i;
        EXPECT_EQ(a.report.iterations, b.report.iterations) << "call " << i;
        EXPECT_EQ(a.report.bestSupport, b.report.bestSupport) << "call " << i;
        EXPECT_EQ(a.report.stopReason, b.report.stopReason) << "call " << i;
        EXPECT_EQ(a.report.modelQuality, b.report.modelQuality) << "call " << i;
    }
    EXPECT_GE(models, 6);
}

}  // namespace
}  // namespace opencv_test
