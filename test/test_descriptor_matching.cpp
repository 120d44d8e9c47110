// This file is part of the beem module. See README.md at the top of the repository.
#include <opencv2/imgproc.hpp>

#include "test_precomp.hpp"

namespace opencv_test {
namespace {

// Blurred random shapes: textured enough for a few hundred SIFT keypoints, with no data files.
Mat makeTexturedImage(Size size, uint64 seed) {
    RNG rng(seed);
    Mat image(size, CV_8UC1, Scalar(128));
    for (int i = 0; i < 150; i++) {
        const Point a(rng.uniform(0, size.width), rng.uniform(0, size.height));
        const Scalar color(rng.uniform(0, 256));
        if (i % 2)
            rectangle(image, a, a + Point(rng.uniform(5, 60), rng.uniform(5, 60)), color, FILLED);
        else
            circle(image, a, rng.uniform(3, 30), color, FILLED);
    }
    GaussianBlur(image, image, Size(0, 0), 1.5);
    return image;
}

TEST(BEEM_DescriptorMatching, siftMatchesFollowTheKnownTransform) {
    const Mat image1 = makeTexturedImage(Size(360, 300), 1);
    // Rotated by 20 degrees about the centre and shifted.
    Mat M = getRotationMatrix2D(Point2f(180, 150), 20, 1.0);
    M.at<double>(0, 2) += 12;
    M.at<double>(1, 2) -= 7;
    Mat image2;
    warpAffine(image1, image2, M, image1.size(), INTER_LINEAR, BORDER_CONSTANT, Scalar(128));

    Ptr<SIFT> sift = SIFT::create();
    std::vector<KeyPoint> k1, k2;
    Mat d1, d2;
    sift->detectAndCompute(image1, noArray(), k1, d1);
    sift->detectAndCompute(image2, noArray(), k2, d2);
    ASSERT_GT(k1.size(), 50u);
    ASSERT_GT(k2.size(), 50u);

    const TwoViewCase c = matchDescriptors(k1, d1, k2, d2);
    ASSERT_EQ(k1.size(), c.keypoints1.size());
    ASSERT_EQ(k1.size(), c.keypoints2.size());
    ASSERT_EQ(k1.size(), c.ratios.size());
    EXPECT_TRUE(c.labels.empty());
    EXPECT_TRUE(c.F.empty());

    const Matx23d A = M;
    int distinctive = 0, correct = 0;
    for (size_t i = 0; i < k1.size(); i++) {
        EXPECT_EQ(k1[i].pt, c.keypoints1[i].pt);
        EXPECT_GE(c.ratios[i], 0.f);
        EXPECT_LE(c.ratios[i], 1.f);
        if (c.ratios[i] >= 0.6f) continue;
        distinctive++;
        const Point2f p = c.keypoints1[i].pt;
        const Point2d expected(A(0, 0) * p.x + A(0, 1) * p.y + A(0, 2),
                               A(1, 0) * p.x + A(1, 1) * p.y + A(1, 2));
        correct += cv::norm(Point2d(c.keypoints2[i].pt) - expected) < 3;
    }
    EXPECT_GT(distinctive, 30);
    EXPECT_GE(correct, 0.9 * distinctive);
    // A good share of the matches in general is correct too, but not all: there is no threshold.
    int ambiguous = 0;
    for (float r : c.ratios) ambiguous += r > 0.8f;
    EXPECT_GT(ambiguous, 0);
}

TEST(BEEM_DescriptorMatching, ratioIsNearestOverSecondNearest) {
    // Hand-made descriptors whose neighbours are known exactly.
    const Mat d2 = (Mat_<float>(3, 2) << 0, 0, 10, 0, 0, 20);
    const Mat d1 = (Mat_<float>(3, 2) << 1, 0, 0, 0, 9, 0);
    std::vector<KeyPoint> k1(3), k2(3);
    for (int i = 0; i < 3; i++) {
        k1[i].pt = Point2f((float)i, 0);
        k2[i].pt = Point2f(100.f + i, 0);
    }
    const TwoViewCase c = matchDescriptors(k1, d1, k2, d2);
    ASSERT_EQ(3u, c.ratios.size());
    EXPECT_EQ(Point2f(100, 0), c.keypoints2[0].pt);
    EXPECT_NEAR(1.0 / 9.0, c.ratios[0], 1e-6);
    EXPECT_EQ(Point2f(100, 0), c.keypoints2[1].pt);
    EXPECT_EQ(0.f, c.ratios[1]);
    EXPECT_EQ(Point2f(101, 0), c.keypoints2[2].pt);
    EXPECT_NEAR(1.0 / 9.0, c.ratios[2], 1e-6);

    // Two identical nearest neighbours: distance 0 over 0.
    const Mat same = (Mat_<float>(2, 2) << 5, 5, 5, 5);
    const TwoViewCase tie =
        matchDescriptors({KeyPoint()}, Mat(Matx12f(5, 5)), {KeyPoint(), KeyPoint()}, same);
    ASSERT_EQ(1u, tie.ratios.size());
    EXPECT_EQ(1.f, tie.ratios[0]);
}

TEST(BEEM_DescriptorMatching, sameMatchesWhateverTheRNGState) {
    // Random descriptors: many near ties, where the randomized kd-trees' approximate search differs
    // from tree to tree.
    Mat d1(300, 128, CV_32F), d2(400, 128, CV_32F);
    RNG rng(3);
    rng.fill(d1, RNG::UNIFORM, 0, 1);
    rng.fill(d2, RNG::UNIFORM, 0, 1);
    std::vector<KeyPoint> k1(300), k2(400);
    for (int i = 0; i < 400; i++) (i < 300 ? k1[i] : k2[i]).pt = Point2f((float)i, 0);
    for (int i = 0; i < 300; i++) k2[i].pt = Point2f((float)i, 1);
    theRNG().state = 1;
    const TwoViewCase a = matchDescriptors(k1, d1, k2, d2);
    EXPECT_EQ(1u, theRNG().state) << "the caller's random state is left as it was";
    theRNG().state = 987654321;
    const TwoViewCase b = matchDescriptors(k1, d1, k2, d2);
    ASSERT_EQ(a.ratios.size(), b.ratios.size());
    for (size_t i = 0; i < a.ratios.size(); i++) {
        EXPECT_EQ(a.keypoints2[i].pt, b.keypoints2[i].pt) << i;
        EXPECT_EQ(a.ratios[i], b.ratios[i]) << i;
    }
}

TEST(BEEM_DescriptorMatching, rejectsBadInput) {
    const Mat d = Mat::ones(4, 8, CV_32F);
    const std::vector<KeyPoint> k(4);
    EXPECT_NO_THROW(matchDescriptors(k, d, k, d));
    EXPECT_THROW(matchDescriptors(std::vector<KeyPoint>(3), d, k, d), cv::Exception);
    EXPECT_THROW(matchDescriptors(k, d, std::vector<KeyPoint>(5), d), cv::Exception);
    EXPECT_THROW(matchDescriptors(k, Mat::ones(4, 8, CV_8U), k, d), cv::Exception);
    EXPECT_THROW(matchDescriptors(k, d, k, Mat::ones(4, 8, CV_64F)), cv::Exception);
    EXPECT_THROW(matchDescriptors(k, d, k, Mat::ones(4, 7, CV_32F)), cv::Exception);
    // Lowe's ratio needs two neighbours.
    EXPECT_THROW(matchDescriptors(k, d, std::vector<KeyPoint>(1), d.row(0)), cv::Exception);
    EXPECT_THROW(matchDescriptors(k, d, std::vector<KeyPoint>(), Mat()), cv::Exception);
    // No keypoints in the first image: nothing to match.
    EXPECT_TRUE(matchDescriptors(std::vector<KeyPoint>(), Mat(), k, d).ratios.empty());
}

}  // namespace
}  // namespace opencv_test
