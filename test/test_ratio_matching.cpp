// This file is part of the beem module. See README.md at the top of the repository.
//
// fromKnnMatches (knnMatch output to BEEM's inputs) and ratioMatch (approximate 2-NN with Lowe's
// ratio) against exact search on real image pairs.
#include <opencv2/imgcodecs.hpp>

#include "test_precomp.hpp"

namespace opencv_test {
namespace {

std::vector<KeyPoint> keypointsAt(int n, float y) {
    std::vector<KeyPoint> k(n);
    for (int i = 0; i < n; i++) k[i] = KeyPoint(Point2f((float)i, y), 4.f + i, 10.f * i);
    return k;
}

TEST(BEEM_FromKnnMatches, mapsEachKeptListToItsKeypointsAndMatch) {
    const std::vector<KeyPoint> query = keypointsAt(3, 0), train = keypointsAt(4, 1);
    const std::vector<std::vector<DMatch>> knn = {
        {},                                                         // no neighbour: skipped
        {DMatch(0, 2, 1.f)},                                        // one neighbour: skipped
        {DMatch(1, 3, 2.f), DMatch(1, 1, 4.f)},                     // ratio 0.5
        {DMatch(2, 1, 0.f), DMatch(2, 0, 0.f)},                     // two identical neighbours: ratio 1
        {DMatch(0, 1, 3.f), DMatch(0, 2, 3.f), DMatch(0, 0, 5.f)},  // a tie, k = 3: ratio 1
        {DMatch(2, 0, 1.f), DMatch(2, 3, 8.f)}};                    // the same query again: kept, ratio 1/8
    std::vector<KeyPoint> k1, k2;
    std::vector<float> ratios;
    std::vector<DMatch> matches;
    fromKnnMatches(query, train, knn, k1, k2, ratios, matches);
    const int kept[] = {2, 3, 4, 5};
    const float expectedRatios[] = {0.5f, 1.f, 1.f, 0.125f};
    ASSERT_EQ(4u, k1.size());
    ASSERT_EQ(4u, k2.size());
    ASSERT_EQ(4u, ratios.size());
    ASSERT_EQ(4u, matches.size());
    for (int i = 0; i < 4; i++) {
        const DMatch& m = knn[kept[i]][0];
        EXPECT_EQ(m.queryIdx, matches[i].queryIdx) << i;
        EXPECT_EQ(m.trainIdx, matches[i].trainIdx) << i;
        EXPECT_EQ(m.distance, matches[i].distance) << i;
        EXPECT_EQ(query[m.queryIdx].pt, k1[i].pt) << i;
        EXPECT_EQ(query[m.queryIdx].size, k1[i].size) << i;
        EXPECT_EQ(query[m.queryIdx].angle, k1[i].angle) << i;
        EXPECT_EQ(train[m.trainIdx].pt, k2[i].pt) << i;
        EXPECT_EQ(train[m.trainIdx].size, k2[i].size) << i;
        EXPECT_EQ(expectedRatios[i], ratios[i]) << i;
    }

    // Nothing to keep: empty outputs, also where they held something before.
    fromKnnMatches(query, train, {{}, {DMatch(0, 0, 1.f)}}, k1, k2, ratios, matches);
    EXPECT_TRUE(k1.empty() && k2.empty() && ratios.empty() && matches.empty());
}

TEST(BEEM_FromKnnMatches, outputsMayBeTheInputs) {
    std::vector<KeyPoint> a = keypointsAt(3, 0), b = keypointsAt(3, 1);
    const std::vector<KeyPoint> a0 = a, b0 = b;
    std::vector<float> ratios;
    std::vector<DMatch> matches;
    fromKnnMatches(a, b, {{DMatch(2, 0, 1.f), DMatch(2, 1, 2.f)}, {DMatch(0, 2, 1.f), DMatch(0, 1, 4.f)}}, a,
                   b, ratios, matches);
    ASSERT_EQ(2u, a.size());
    EXPECT_EQ(a0[2].pt, a[0].pt);
    EXPECT_EQ(b0[0].pt, b[0].pt);
    EXPECT_EQ(a0[0].pt, a[1].pt);
    EXPECT_EQ(b0[2].pt, b[1].pt);
}

TEST(BEEM_FromKnnMatches, rejectsBadLists) {
    const std::vector<KeyPoint> query = keypointsAt(3, 0), train = keypointsAt(4, 1);
    std::vector<KeyPoint> k1, k2;
    std::vector<float> ratios;
    std::vector<DMatch> matches;
    const auto run = [&](const DMatch& a, const DMatch& b) {
        fromKnnMatches(query, train, {{DMatch(0, 0, 1.f), DMatch(0, 1, 2.f)}, {a, b}}, k1, k2, ratios,
                       matches);
    };
    EXPECT_NO_THROW(run(DMatch(2, 3, 1.f), DMatch(2, 0, 2.f)));
    EXPECT_THROW(run(DMatch(-1, 3, 1.f), DMatch(-1, 0, 2.f)), cv::Exception);
    EXPECT_THROW(run(DMatch(3, 3, 1.f), DMatch(3, 0, 2.f)), cv::Exception);
    EXPECT_THROW(run(DMatch(2, -1, 1.f), DMatch(2, 0, 2.f)), cv::Exception);
    EXPECT_THROW(run(DMatch(2, 4, 1.f), DMatch(2, 0, 2.f)), cv::Exception);
    EXPECT_THROW(run(DMatch(2, 3, 3.f), DMatch(2, 0, 2.f)), cv::Exception) << "unsorted";
    EXPECT_THROW(run(DMatch(2, 3, -1.f), DMatch(2, 0, 2.f)), cv::Exception) << "negative";
    EXPECT_THROW(run(DMatch(2, 3, std::numeric_limits<float>::quiet_NaN()), DMatch(2, 0, 2.f)),
                 cv::Exception);
    EXPECT_THROW(run(DMatch(2, 3, 1.f), DMatch(2, 0, std::numeric_limits<float>::quiet_NaN())),
                 cv::Exception);
    try {
        run(DMatch(2, 7, 1.f), DMatch(2, 0, 2.f));
        ADD_FAILURE() << "no exception";
    } catch (const cv::Exception& e) {
        EXPECT_NE(std::string::npos, e.err.find("knnMatches[1][0].trainIdx = 7")) << e.err;
    }
    // Only the kept lists are checked: a bad index in a short list is never read.
    EXPECT_NO_THROW(fromKnnMatches(query, train, {{DMatch(9, 9, 1.f)}}, k1, k2, ratios, matches));
}

// The matches that exact 2-NN search accepts at ratio 0.8, and how many of them ratioMatch keeps
// (same train keypoint, ratio at most 0.8 too).
void expectRetention(const AloeFeatures& f, int normType) {
    std::vector<std::vector<DMatch>> exact;
    BFMatcher(normType).knnMatch(f.d1, f.d2, exact, 2);
    std::vector<KeyPoint> k1, k2;
    std::vector<float> ratios;
    std::vector<DMatch> matches;
    ratioMatch(f.k1, f.d1, f.k2, f.d2, k1, k2, ratios, matches);
    ASSERT_EQ(k1.size(), matches.size());
    ASSERT_EQ(k2.size(), matches.size());
    ASSERT_EQ(ratios.size(), matches.size());
    std::vector<int> found(f.k1.size(), -1);
    for (size_t i = 0; i < matches.size(); i++) {
        const DMatch& m = matches[i];
        ASSERT_TRUE(m.queryIdx >= 0 && m.queryIdx < (int)f.k1.size());
        ASSERT_TRUE(m.trainIdx >= 0 && m.trainIdx < (int)f.k2.size());
        EXPECT_EQ(-1, found[m.queryIdx]) << "one entry per query keypoint";
        found[m.queryIdx] = (int)i;
        EXPECT_EQ(f.k1[m.queryIdx].pt, k1[i].pt);
        EXPECT_EQ(f.k2[m.trainIdx].pt, k2[i].pt);
        // The reported distance is the true one between the two descriptors.
        EXPECT_NEAR(cv::norm(f.d1.row(m.queryIdx), f.d2.row(m.trainIdx), normType), m.distance,
                    1e-4 * (1 + m.distance));
        EXPECT_GE(ratios[i], 0.f);
        EXPECT_LE(ratios[i], 1.f);
    }
    int accepted = 0, kept = 0;
    for (const std::vector<DMatch>& l : exact) {
        ASSERT_EQ(2u, l.size());
        const float ratio = l[1].distance > 0 ? l[0].distance / l[1].distance : 1.f;
        if (ratio > 0.8f) continue;
        accepted++;
        const int i = found[l[0].queryIdx];
        kept += i >= 0 && matches[i].trainIdx == l[0].trainIdx && ratios[i] <= 0.8f;
    }
    ASSERT_GT(accepted, 100);
    EXPECT_GE(kept, 0.95 * accepted) << kept << " of " << accepted << " kept";
    std::cout << "ratioMatch kept " << kept << " of the " << accepted
              << " matches exact search accepts at 0.8 (" << f.d1.rows << " x " << f.d2.rows
              << " descriptors)" << std::endl;
}

TEST(BEEM_RatioMatch, siftKeepsWhatExactSearchAccepts) { expectRetention(aloeFeatures(false), NORM_L2); }

TEST(BEEM_RatioMatch, orbKeepsWhatExactSearchAccepts) { expectRetention(aloeFeatures(true), NORM_HAMMING); }

TEST(BEEM_RatioMatch, sameResultWhateverTheThreadsAndRNGState) {
    for (bool binary : {false, true}) {
        const AloeFeatures& f = aloeFeatures(binary);
        std::vector<KeyPoint> k1, k2;
        std::vector<float> ra, rb;
        std::vector<DMatch> a, b;
        const int threads = getNumThreads();
        theRNG().state = 1;
        ratioMatch(f.k1, f.d1, f.k2, f.d2, k1, k2, ra, a);
        EXPECT_EQ(1u, theRNG().state) << "the caller's random state is left as it was";
        setNumThreads(1);
        theRNG().state = 987654321;
        ratioMatch(f.k1, f.d1, f.k2, f.d2, k1, k2, rb, b);
        setNumThreads(threads);
        ASSERT_EQ(a.size(), b.size()) << binary;
        for (size_t i = 0; i < a.size(); i++) {
            EXPECT_EQ(a[i].queryIdx, b[i].queryIdx) << i;
            EXPECT_EQ(a[i].trainIdx, b[i].trainIdx) << i;
            EXPECT_EQ(ra[i], rb[i]) << i;
        }
    }
}

TEST(BEEM_RatioMatch, resultFeedsTheEstimatorAndTheMaskMapsBack) {
    // A rectified pair: the inliers BEEM finds, taken back through matches[i] to the caller's
    // keypoints, lie on the same image row.
    const AloeFeatures& f = aloeFeatures(false);
    std::vector<KeyPoint> k1, k2;
    std::vector<float> ratios;
    std::vector<DMatch> matches;
    ratioMatch(f.k1, f.d1, f.k2, f.d2, k1, k2, ratios, matches);
    Mat mask;
    const Mat F = findFundamentalMatBEEM(k1, k2, ratios, mask);
    ASSERT_FALSE(F.empty());
    ASSERT_EQ((int)matches.size(), mask.rows);
    int inliers = 0, onRow = 0;
    for (size_t i = 0; i < matches.size(); i++) {
        if (!mask.at<uchar>((int)i)) continue;
        inliers++;
        // The 1.5 px Sampson threshold of the rectified F is 1.5 * sqrt(2) px of row distance.
        onRow +=
            std::abs(f.k1[matches[i].queryIdx].pt.y - f.k2[matches[i].trainIdx].pt.y) <= 1.5 * std::sqrt(2.);
    }
    EXPECT_GT(inliers, 100);
    EXPECT_GE(onRow, 0.95 * inliers);
}

TEST(BEEM_RatioMatch, smallAndBadInput) {
    const Mat d = (Mat_<float>(3, 2) << 0, 0, 10, 0, 0, 20);
    const std::vector<KeyPoint> k = keypointsAt(3, 0);
    std::vector<KeyPoint> k1, k2;
    std::vector<float> ratios;
    std::vector<DMatch> matches;
    ratioMatch(keypointsAt(2, 0), Mat(Matx22f(1, 0, 9, 0)), k, d, k1, k2, ratios, matches);
    ASSERT_EQ(2u, matches.size());
    EXPECT_EQ(0, matches[0].trainIdx);
    EXPECT_NEAR(1.0 / 9.0, ratios[0], 1e-6);
    EXPECT_EQ(1, matches[1].trainIdx);
    EXPECT_NEAR(1.0 / 9.0, ratios[1], 1e-6);
    // No second neighbour, no ratio: nothing.
    ratioMatch(k, d, keypointsAt(1, 1), d.row(0), k1, k2, ratios, matches);
    EXPECT_TRUE(k1.empty() && k2.empty() && ratios.empty() && matches.empty());
    ratioMatch({}, Mat(), k, d, k1, k2, ratios, matches);
    EXPECT_TRUE(matches.empty());

    EXPECT_THROW(ratioMatch(keypointsAt(2, 0), d, k, d, k1, k2, ratios, matches), cv::Exception);
    EXPECT_THROW(ratioMatch(k, d, keypointsAt(4, 0), d, k1, k2, ratios, matches), cv::Exception);
    EXPECT_THROW(ratioMatch(k, Mat::ones(3, 2, CV_64F), k, d, k1, k2, ratios, matches), cv::Exception);
    EXPECT_THROW(ratioMatch(k, Mat::ones(3, 2, CV_8U), k, d, k1, k2, ratios, matches), cv::Exception);
    EXPECT_THROW(ratioMatch(k, Mat::ones(3, 3, CV_32F), k, d, k1, k2, ratios, matches), cv::Exception);
    RatioMatcherParams params;
    params.trees = 0;
    EXPECT_THROW(ratioMatch(k, d, k, d, k1, k2, ratios, matches, params), cv::Exception);
}

}  // namespace
}  // namespace opencv_test
