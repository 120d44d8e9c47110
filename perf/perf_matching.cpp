// This file is part of the beem module. See README.md at the top of the repository.
//
// 2-NN matching of 5000 x 5000 descriptors of the aloe pair: beem::ratioMatch (cv::flann kd-trees for
// SIFT, LSH for ORB, index build included) against exact search with cv::BFMatcher. Accuracy (how many
// exact matches ratioMatch keeps) is asserted in test_ratio_matching.cpp; modules/beem/doc/matching.md
// has both.
#include <opencv2/imgcodecs.hpp>

#include "beem_eval/real_scenes.hpp"
#include "perf_precomp.hpp"

namespace opencv_test {

namespace {
enum { DESCRIPTOR_SIFT = 0, DESCRIPTOR_ORB = 1 };
enum { MATCHER_RATIO_MATCH = 0, MATCHER_BF = 1 };
}  // namespace

CV_ENUM(Descriptor, DESCRIPTOR_SIFT, DESCRIPTOR_ORB)
CV_ENUM(Matcher, MATCHER_RATIO_MATCH, MATCHER_BF)

namespace {

typedef tuple<Descriptor, Matcher> Descriptor_Matcher;
typedef perf::TestBaseWithParam<Descriptor_Matcher> Aloe5000;

PERF_TEST_P(Aloe5000, knnMatch2, testing::Combine(Descriptor::all(), Matcher::all())) {
    const int descriptor = get<0>(GetParam());
    const AloeFeatures& f = aloeFeatures(descriptor == DESCRIPTOR_ORB);
    std::vector<KeyPoint> k1, k2;
    std::vector<float> ratios;
    std::vector<DMatch> matches;
    std::vector<std::vector<DMatch>> knn;
    const bool bf = get<1>(GetParam()) == MATCHER_BF;
    BFMatcher exact(descriptor == DESCRIPTOR_ORB ? NORM_HAMMING : NORM_L2);

    TEST_CYCLE() {
        if (bf) {
            knn.clear();  // knnMatch appends
            exact.knnMatch(f.d1, f.d2, knn, 2);
        } else {
            ratioMatch(f.k1, f.d1, f.k2, f.d2, k1, k2, ratios, matches);
        }
    }

    if (bf)
        ASSERT_EQ((size_t)f.d1.rows, knn.size());
    else
        ASSERT_GT(matches.size(), (size_t)f.d1.rows / 2);
    SANITY_CHECK_NOTHING();
}

}  // namespace
}  // namespace opencv_test
