// This file is part of the beem module. See README.md at the top of the repository.
#include <opencv2/calib3d.hpp>

#include "test_precomp.hpp"

namespace opencv_test {
namespace {

const int kAllKinds[] = {SCENE_GENERAL, SCENE_DOMINANT_PLANE, SCENE_SMALL_REGION, SCENE_SEVERAL_REGIONS,
                         SCENE_REPEATED_STRUCTURE};

SyntheticSceneParams sceneParams(int kind, uint64 seed, bool noise = true) {
    SyntheticSceneParams p;
    p.kind = kind;
    p.seed = seed;
    if (!noise) p.positionNoise = p.scaleNoise = p.angleNoise = 0;
    return p;
}

std::vector<Point2f> pointsWithLabel(const std::vector<KeyPoint>& keypoints, const std::vector<int>& labels,
                                     int label) {
    std::vector<Point2f> points;
    for (size_t i = 0; i < labels.size(); i++)
        if (labels[i] == label) points.push_back(keypoints[i].pt);
    return points;
}

int countLabel(const TwoViewCase& c, int label) {
    return (int)std::count(c.labels.begin(), c.labels.end(), label);
}

void expectWellFormed(const TwoViewCase& c, const SyntheticSceneParams& p) {
    const size_t n = (size_t)p.numCorrespondences;
    ASSERT_EQ(n, c.keypoints1.size());
    ASSERT_EQ(n, c.keypoints2.size());
    ASSERT_EQ(n, c.ratios.size());
    ASSERT_EQ(n, c.labels.size());
    ASSERT_EQ(CV_64FC1, c.F.type());
    ASSERT_EQ(Size(3, 3), c.F.size());
    EXPECT_NEAR(1.0, cvtest::norm(c.F, NORM_L2), 1e-12);
    EXPECT_EQ(p.imageSize, c.image1Size);
    EXPECT_EQ(p.imageSize, c.image2Size);
    EXPECT_FALSE(c.description.empty());
    const Rect2f image(0, 0, (float)p.imageSize.width, (float)p.imageSize.height);
    for (size_t i = 0; i < n; i++) {
        for (const KeyPoint* k : {&c.keypoints1[i], &c.keypoints2[i]}) {
            EXPECT_TRUE(image.contains(k->pt)) << i << " " << k->pt;
            EXPECT_GT(k->size, 0.f) << i;
            EXPECT_GE(k->angle, 0.f) << i;
            EXPECT_LT(k->angle, 360.f) << i;
        }
        EXPECT_GE(c.ratios[i], 0.01f) << i;
        EXPECT_LE(c.ratios[i], 0.999f) << i;
    }
}

TEST(BEEM_SyntheticScene, labelCountsAsRequested) {
    struct Request {
        int n;
        double inlierRate, degenerateShare;
        int inliers, degenerate;
    };
    const Request requests[] = {{300, 0.2, 0.7, 60, 42}, {200, 0.35, 0.5, 70, 35}, {101, 0.13, 0.9, 13, 12}};
    for (int kind : kAllKinds)
        for (const Request& r : requests) {
            SCOPED_TRACE(cv::format("kind %d, N %d", kind, r.n));
            SyntheticSceneParams p = sceneParams(kind, 7);
            p.numCorrespondences = r.n;
            p.inlierRate = r.inlierRate;
            p.degenerateShare = r.degenerateShare;
            const TwoViewCase c = makeSyntheticScene(p);
            expectWellFormed(c, p);
            const int degenerate = kind == SCENE_GENERAL ? 0 : r.degenerate;
            EXPECT_EQ(r.n - r.inliers, countLabel(c, LABEL_OUTLIER));
            EXPECT_EQ(r.inliers - degenerate, countLabel(c, LABEL_INLIER));
            EXPECT_EQ(degenerate, countLabel(c, LABEL_DEGENERATE_INLIER));
        }
}

TEST(BEEM_SyntheticScene, extremeRatesAndShares) {
    SyntheticSceneParams p = sceneParams(SCENE_SMALL_REGION, 3);
    p.inlierRate = 0;
    EXPECT_EQ(p.numCorrespondences, countLabel(makeSyntheticScene(p), LABEL_OUTLIER));
    p.inlierRate = 1;
    p.degenerateShare = 1;
    EXPECT_EQ(p.numCorrespondences, countLabel(makeSyntheticScene(p), LABEL_DEGENERATE_INLIER));
    p.kind = SCENE_DOMINANT_PLANE;
    p.degenerateShare = 0;
    EXPECT_EQ(p.numCorrespondences, countLabel(makeSyntheticScene(p), LABEL_INLIER));
    p.numCorrespondences = 0;
    EXPECT_TRUE(makeSyntheticScene(p).labels.empty());
}

TEST(BEEM_SyntheticScene, labelsAreShuffled) {
    const TwoViewCase c = makeSyntheticScene(sceneParams(SCENE_DOMINANT_PLANE, 5));
    const int half = (int)c.labels.size() / 2;
    int firstHalf[3] = {0, 0, 0}, all[3] = {0, 0, 0};
    for (int i = 0; i < (int)c.labels.size(); i++) {
        all[c.labels[i]]++;
        if (i < half) firstHalf[c.labels[i]]++;
    }
    for (int l = 0; l < 3; l++) {
        EXPECT_GT(firstHalf[l], all[l] / 5) << l;
        EXPECT_LT(firstHalf[l], all[l] * 4 / 5) << l;
    }
}

TEST(BEEM_SyntheticScene, centresAgreeWithTheTrueF) {
    for (int kind : kAllKinds)
        for (double noise : {0.0, 0.3, 1.0}) {
            SCOPED_TRACE(cv::format("kind %d, noise %g", kind, noise));
            SyntheticSceneParams p = sceneParams(kind, 11);
            p.positionNoise = noise;
            const TwoViewCase c = makeSyntheticScene(p);
            const Matx33d F = c.F;
            double worstInlier = 0, bestOutlier = DBL_MAX;
            for (size_t i = 0; i < c.labels.size(); i++) {
                const double s = sampsonDistance(F, c.keypoints1[i].pt, c.keypoints2[i].pt);
                if (c.labels[i] == LABEL_OUTLIER)
                    bestOutlier = std::min(bestOutlier, s);
                else
                    worstInlier = std::max(worstInlier, s);
            }
            EXPECT_LT(worstInlier, 4 * noise + 0.1);
            EXPECT_GE(bestOutlier, 3.0);
        }
}

// Without noise, the second-view size and angle follow the patch's local transformation, so the
// three extra points of each keypoint agree with F too.
TEST(BEEM_SyntheticScene, keypointShapesFollowTheLocalTransform) {
    for (int kind : kAllKinds)
        for (uint64 seed = 1; seed <= 3; seed++) {
            SCOPED_TRACE(cv::format("kind %d, seed %d", kind, (int)seed));
            SyntheticSceneParams p = sceneParams(kind, seed, false);
            p.inlierRate = 0.5;
            const TwoViewCase c = makeSyntheticScene(p);
            const Matx33d F = c.F;
            int inliers = 0, consistent = 0, outliersConsistent = 0;
            for (size_t i = 0; i < c.labels.size(); i++) {
                const bool ok = isSiftConsistent(F, c.keypoints1[i], c.keypoints2[i], 0.5, 2.625);
                if (c.labels[i] == LABEL_OUTLIER) {
                    outliersConsistent += ok;
                } else {
                    inliers++;
                    consistent += ok;
                }
            }
            EXPECT_GE(consistent, 0.95 * inliers);
            EXPECT_EQ(0, outliersConsistent);
        }
}

// A wrong angle convention would pass the test above for keypoints with a tiny size only; with noise
// on angle and size the extra points must degrade.
TEST(BEEM_SyntheticScene, shapeNoiseBreaksTheFourPointAgreement) {
    SyntheticSceneParams p = sceneParams(SCENE_GENERAL, 2, false);
    p.inlierRate = 0.5;
    p.angleNoise = 20;
    const TwoViewCase c = makeSyntheticScene(p);
    const Matx33d F = c.F;
    int inliers = 0, consistent = 0;
    for (size_t i = 0; i < c.labels.size(); i++)
        if (c.labels[i] != LABEL_OUTLIER) {
            inliers++;
            consistent += isSiftConsistent(F, c.keypoints1[i], c.keypoints2[i], 0.5, 2.625);
        }
    EXPECT_LT(consistent, 0.7 * inliers);
}

TEST(BEEM_SyntheticScene, planeInliersFitOneHomography) {
    for (uint64 seed = 1; seed <= 3; seed++) {
        SCOPED_TRACE(cv::format("seed %d", (int)seed));
        const TwoViewCase c = makeSyntheticScene(sceneParams(SCENE_DOMINANT_PLANE, seed, false));
        const std::vector<Point2f> plane1 = pointsWithLabel(c.keypoints1, c.labels, LABEL_DEGENERATE_INLIER);
        const std::vector<Point2f> plane2 = pointsWithLabel(c.keypoints2, c.labels, LABEL_DEGENERATE_INLIER);
        const Mat H = findHomography(plane1, plane2, 0);
        ASSERT_FALSE(H.empty());
        std::vector<Point2f> mapped;
        perspectiveTransform(plane1, mapped, H);
        double worst = 0;
        for (size_t i = 0; i < mapped.size(); i++) worst = std::max(worst, cv::norm(mapped[i] - plane2[i]));
        EXPECT_LT(worst, 1.0);

        // The plane fills a large part of the image.
        const Rect box = boundingRect(plane1);
        EXPECT_GT(box.width, c.image1Size.width / 2);
        EXPECT_GT(box.height, c.image1Size.height / 2);

        // The other inliers are off the plane: they show parallax against its homography.
        const std::vector<Point2f> off1 = pointsWithLabel(c.keypoints1, c.labels, LABEL_INLIER);
        const std::vector<Point2f> off2 = pointsWithLabel(c.keypoints2, c.labels, LABEL_INLIER);
        perspectiveTransform(off1, mapped, H);
        int parallax = 0;
        for (size_t i = 0; i < mapped.size(); i++) parallax += cv::norm(mapped[i] - off2[i]) > 5;
        EXPECT_GE(parallax, 0.9 * off1.size());
    }
}

// The repeated-structure outliers: one period away from the plane's mapping, with its local shape,
// so that they and the plane's inliers fit one wrong F, which the true F still outnumbers.
TEST(BEEM_SyntheticScene, repeatedStructureOutliersFitOneWrongModel) {
    for (uint64 seed = 1; seed <= 3; seed++) {
        SCOPED_TRACE(cv::format("seed %d", (int)seed));
        SyntheticSceneParams p = sceneParams(SCENE_REPEATED_STRUCTURE, seed, false);
        p.inlierRate = 0.3;
        p.degenerateShare = 0.5;
        const TwoViewCase c = makeSyntheticScene(p);
        const std::vector<Point2f> plane1 = pointsWithLabel(c.keypoints1, c.labels, LABEL_DEGENERATE_INLIER);
        const std::vector<Point2f> plane2 = pointsWithLabel(c.keypoints2, c.labels, LABEL_DEGENERATE_INLIER);
        const Matx33d H = Matx33d(findHomography(plane1, plane2, 0));

        // Each outlier's offset from the plane's mapping; the repeated ones share one, the period.
        std::vector<int> outliers;
        std::vector<Point2d> offsets;
        for (size_t i = 0; i < c.labels.size(); i++) {
            if (c.labels[i] != LABEL_OUTLIER) continue;
            const Vec3d h = H * Vec3d(c.keypoints1[i].pt.x, c.keypoints1[i].pt.y, 1);
            outliers.push_back((int)i);
            offsets.push_back(Point2d(c.keypoints2[i].pt) - Point2d(h[0] / h[2], h[1] / h[2]));
        }
        size_t best = 0, bestCount = 0;
        for (size_t a = 0; a < offsets.size(); a++) {
            size_t count = 0;
            for (size_t b = 0; b < offsets.size(); b++) count += cv::norm(offsets[a] - offsets[b]) < 0.5;
            if (count > bestCount) {
                best = a;
                bestCount = count;
            }
        }
        const Point2d period = offsets[best];
        const int offPlane = countLabel(c, LABEL_INLIER);
        EXPECT_EQ((size_t)std::min((int)outliers.size(), offPlane / 2), bestCount) << "period " << period;
        EXPECT_GE(cv::norm(period), 40 - 0.5);
        EXPECT_LE(cv::norm(period), 80 + 0.5);

        // The wrong F: the plane's homography with the epipole at infinity along the period.
        const Matx33d ex(0, 0, period.y, 0, 0, -period.x, -period.y, period.x, 0);
        const Matx33d wrong = ex * H;
        const SiftSupport support(c.keypoints1, c.keypoints2, 0.5, 2.625);
        int repeatedConsistent = 0;
        for (size_t k = 0; k < outliers.size(); k++)
            if (cv::norm(offsets[k] - period) < 0.5)
                repeatedConsistent +=
                    isSiftConsistent(wrong, c.keypoints1[outliers[k]], c.keypoints2[outliers[k]], 0.5, 2.625);
        EXPECT_GE(repeatedConsistent, 0.95 * bestCount) << "the keypoint shapes follow the plane's mapping";
        EXPECT_GE(support.count(wrong), 0.95 * (plane1.size() + bestCount));
        EXPECT_GT(support.count(Matx33d(c.F)), support.count(wrong)) << "the true F has the largest support";
    }
}

TEST(BEEM_SyntheticScene, smallRegionInliersShareOneWindow) {
    for (uint64 seed = 1; seed <= 3; seed++) {
        SCOPED_TRACE(cv::format("seed %d", (int)seed));
        const SyntheticSceneParams p = sceneParams(SCENE_SMALL_REGION, seed);
        const TwoViewCase c = makeSyntheticScene(p);
        const Rect region = boundingRect(pointsWithLabel(c.keypoints1, c.labels, LABEL_DEGENERATE_INLIER));
        EXPECT_LE(region.width, 0.15 * p.imageSize.width);
        EXPECT_LE(region.height, 0.15 * p.imageSize.height);
        const Rect spread = boundingRect(pointsWithLabel(c.keypoints1, c.labels, LABEL_INLIER));
        EXPECT_GT(spread.width, 0.4 * p.imageSize.width);
        EXPECT_GT(spread.height, 0.4 * p.imageSize.height);
    }
}

TEST(BEEM_SyntheticScene, severalRegionInliersShareThreeWindows) {
    for (uint64 seed = 1; seed <= 3; seed++) {
        SCOPED_TRACE(cv::format("seed %d", (int)seed));
        const SyntheticSceneParams p = sceneParams(SCENE_SEVERAL_REGIONS, seed);
        const TwoViewCase c = makeSyntheticScene(p);
        const std::vector<Point2f> points = pointsWithLabel(c.keypoints1, c.labels, LABEL_DEGENERATE_INLIER);
        const Rect all = boundingRect(points);
        EXPECT_GT(std::max(all.width / (double)p.imageSize.width, all.height / (double)p.imageSize.height),
                  0.3);

        Mat assignment, centres;
        kmeans(Mat(points).reshape(1), 3, assignment, TermCriteria(TermCriteria::COUNT, 50, 0), 5,
               KMEANS_PP_CENTERS, centres);
        for (int k = 0; k < 3; k++) {
            std::vector<Point2f> cluster;
            for (size_t i = 0; i < points.size(); i++)
                if (assignment.at<int>((int)i) == k) cluster.push_back(points[i]);
            // 42 region inliers: 14 in each window.
            EXPECT_EQ(14u, cluster.size()) << k;
            const Rect box = boundingRect(cluster);
            EXPECT_LE(box.width, 0.15 * p.imageSize.width) << k;
            EXPECT_LE(box.height, 0.15 * p.imageSize.height) << k;
        }
    }
}

void expectKeypointsEqual(const std::vector<KeyPoint>& a, const std::vector<KeyPoint>& b) {
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); i++) {
        EXPECT_EQ(a[i].pt, b[i].pt) << i;
        EXPECT_EQ(a[i].size, b[i].size) << i;
        EXPECT_EQ(a[i].angle, b[i].angle) << i;
    }
}

TEST(BEEM_SyntheticScene, seedDeterminesTheScene) {
    for (int kind : kAllKinds) {
        SCOPED_TRACE(cv::format("kind %d", kind));
        const uint64 rngState = theRNG().state;
        const TwoViewCase a = makeSyntheticScene(sceneParams(kind, 42));
        const TwoViewCase b = makeSyntheticScene(sceneParams(kind, 42));
        const TwoViewCase d = makeSyntheticScene(sceneParams(kind, 43));
        EXPECT_EQ(rngState, theRNG().state) << "the global RNG must not be used";

        expectKeypointsEqual(a.keypoints1, b.keypoints1);
        expectKeypointsEqual(a.keypoints2, b.keypoints2);
        EXPECT_EQ(a.ratios, b.ratios);
        EXPECT_EQ(a.labels, b.labels);
        EXPECT_EQ(0, cvtest::norm(a.F, b.F, NORM_INF));
        EXPECT_EQ(a.description, b.description);

        EXPECT_GT(cvtest::norm(a.F, d.F, NORM_INF), 1e-3);
        int samePoints = 0;
        for (size_t i = 0; i < a.keypoints1.size(); i++)
            samePoints += a.keypoints1[i].pt == d.keypoints1[i].pt;
        EXPECT_EQ(0, samePoints);
        EXPECT_NE(a.ratios, d.ratios);
    }
}

TEST(BEEM_SyntheticScene, ratioDistributions) {
    SyntheticSceneParams p = sceneParams(SCENE_GENERAL, 9);
    p.numCorrespondences = 1000;
    p.inlierRate = 0.5;
    auto meanRatios = [](const TwoViewCase& c, bool inliers) {
        double sum = 0;
        int n = 0;
        for (size_t i = 0; i < c.labels.size(); i++)
            if ((c.labels[i] != LABEL_OUTLIER) == inliers) {
                sum += c.ratios[i];
                n++;
            }
        return sum / n;
    };
    const TwoViewCase c = makeSyntheticScene(p);
    const double inlierMean = meanRatios(c, true), outlierMean = meanRatios(c, false);
    EXPECT_GT(inlierMean, 0.35);
    EXPECT_LT(inlierMean, 0.55);
    EXPECT_GT(outlierMean, 0.7);
    EXPECT_LT(outlierMean, 0.9);

    p.inlierRatioScale = 1.4;
    const TwoViewCase shifted = makeSyntheticScene(p);
    EXPECT_GT(meanRatios(shifted, true), inlierMean + 0.1);
    EXPECT_NEAR(outlierMean, meanRatios(shifted, false), 0.02);
    for (float r : shifted.ratios) {
        EXPECT_GE(r, 0.01f);
        EXPECT_LE(r, 0.999f);
    }
}

// The relative pose follows the field of view, so narrow and wide lenses and other image sizes
// give scenes with the same properties.
TEST(BEEM_SyntheticScene, otherCamerasAndImageSizes) {
    const std::pair<Size, double> cameras[] = {
        {Size(1280, 720), 1000}, {Size(320, 240), 300}, {Size(640, 480), 3000}, {Size(480, 640), 250}};
    for (const auto& camera : cameras)
        for (int kind : kAllKinds) {
            SCOPED_TRACE(cv::format("%dx%d, f %g, kind %d", camera.first.width, camera.first.height,
                                    camera.second, kind));
            SyntheticSceneParams p = sceneParams(kind, 4, false);
            p.imageSize = camera.first;
            p.focalLength = camera.second;
            p.inlierRate = 0.4;
            const TwoViewCase c = makeSyntheticScene(p);
            expectWellFormed(c, p);
            EXPECT_EQ(180, countLabel(c, LABEL_OUTLIER));
            EXPECT_EQ(kind == SCENE_GENERAL ? 0 : 84, countLabel(c, LABEL_DEGENERATE_INLIER));
            const Matx33d F = c.F;
            int consistent = 0;
            for (size_t i = 0; i < c.labels.size(); i++) {
                const double s = sampsonDistance(F, c.keypoints1[i].pt, c.keypoints2[i].pt);
                if (c.labels[i] == LABEL_OUTLIER) {
                    EXPECT_GE(s, 3.0) << i;
                } else {
                    EXPECT_LT(s, 0.1) << i;
                    consistent += isSiftConsistent(F, c.keypoints1[i], c.keypoints2[i], 0.5, 2.625);
                }
            }
            EXPECT_GE(consistent, 0.95 * 120);
        }
}

TEST(BEEM_SyntheticScene, rejectsBadParameters) {
    std::vector<std::function<void(SyntheticSceneParams&)>> edits = {
        [](SyntheticSceneParams& p) { p.numCorrespondences = -1; },
        [](SyntheticSceneParams& p) { p.inlierRate = 1.5; },
        [](SyntheticSceneParams& p) { p.inlierRate = std::numeric_limits<double>::quiet_NaN(); },
        [](SyntheticSceneParams& p) { p.degenerateShare = -0.1; },
        [](SyntheticSceneParams& p) { p.kind = SCENE_REPEATED_STRUCTURE + 1; },
        [](SyntheticSceneParams& p) { p.imageSize = Size(100, 80); },
        [](SyntheticSceneParams& p) { p.focalLength = 0; },
        [](SyntheticSceneParams& p) { p.focalLength = 150; },  // a fish-eye field of view
        [](SyntheticSceneParams& p) { p.positionNoise = -1; },
        [](SyntheticSceneParams& p) { p.inlierRatioScale = 0; },
    };
    for (size_t i = 0; i < edits.size(); i++) {
        SyntheticSceneParams p;
        edits[i](p);
        EXPECT_THROW(makeSyntheticScene(p), cv::Exception) << i;
    }
}

}  // namespace
}  // namespace opencv_test
