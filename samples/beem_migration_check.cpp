// This file is part of the beem module. See README.md at the top of the repository.
//
// Measures what modules/beem/doc/migration.md says differs between cv::findFundamentalMat and
// cv::findFundamentalMatBEEM, on one real pair (default aloe at 1/2 scale, SIFT, beem::ratioMatch):
// the scale of F each method returns, the shape of the mask, and what each does with bad input.
// The USAC flags and FM_RANSAC get the matches with ratio <= 0.8, BEEM all of them with their
// ratios. With --plane it also counts, for every method, the inliers on and off the pair's dominant
// homography (cv::findHomography, RANSAC at 3 px on the same matches): how much of F rests on one
// plane (the tutorial's dominant-plane pair, modules/beem/tutorials/two_view).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <opencv2/beem.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "beem_eval/real_scenes.hpp"

using namespace cv;

namespace {

std::string describe(const Mat& F) {
    if (F.empty()) return "empty Mat";
    return format("%dx%d, norm %.4g, F(2,2) = %.4g", F.rows, F.cols, norm(F), F.at<double>(2, 2));
}

void attempt(const char* input, const char* method, const std::function<Mat()>& call) {
    std::string outcome;
    try {
        outcome = "returns " + describe(call());
    } catch (const cv::Exception& e) {
        outcome = "throws: " + e.err;
    }
    std::printf("| %s | %s | %s |\n", input, method, outcome.c_str());
}

struct Matches {
    std::vector<KeyPoint> keypoints1, keypoints2;
    std::vector<float> ratios;
    std::vector<Point2f> used1, used2;  // ratio <= 0.8, what the USAC flags get
    std::vector<int> usedIndex;         // their index in keypoints1 / keypoints2
};

Matches match(const Mat& im1, const Mat& im2) {
    Ptr<SIFT> sift = SIFT::create();
    std::vector<KeyPoint> k1, k2;
    Mat d1, d2;
    sift->detectAndCompute(im1, noArray(), k1, d1);
    sift->detectAndCompute(im2, noArray(), k2, d2);
    Matches m;
    std::vector<DMatch> dmatches;
    beem::ratioMatch(k1, d1, k2, d2, m.keypoints1, m.keypoints2, m.ratios, dmatches);
    for (size_t i = 0; i < m.ratios.size(); i++) {
        if (m.ratios[i] > 0.8f) continue;
        m.used1.push_back(m.keypoints1[i].pt);
        m.used2.push_back(m.keypoints2[i].pt);
        m.usedIndex.push_back((int)i);
    }
    return m;
}

void differences(const Matches& m) {
    const std::vector<Point2f>&q1 = m.used1, &q2 = m.used2;
    std::printf("## F's scale and the mask\n\n| method | F | mask |\n| --- | --- | --- |\n");
    Mat mask;
    Mat F = findFundamentalMatBEEM(m.keypoints1, m.keypoints2, m.ratios, mask);
    std::printf("| BEEM, keypoints and ratios (all %zu matches) | %s | %dx%d %s, %d set |\n", m.ratios.size(),
                describe(F).c_str(), mask.rows, mask.cols, mask.type() == CV_8UC1 ? "CV_8U" : "not CV_8U",
                countNonZero(mask));
    int aboveRatio = 0;
    for (size_t i = 0; i < m.ratios.size(); i++)
        aboveRatio += m.ratios[i] > 0.8f && mask.at<uchar>((int)i) != 0;
    F = findFundamentalMatBEEM(q1, q2, noArray(), mask);
    std::printf("| BEEM, points only (%zu matches) | %s | %dx%d, %d set |\n", q1.size(), describe(F).c_str(),
                mask.rows, mask.cols, countNonZero(mask));
    const std::pair<int, const char*> methods[] = {{USAC_DEFAULT, "USAC_DEFAULT"},
                                                   {USAC_MAGSAC, "USAC_MAGSAC"},
                                                   {USAC_ACCURATE, "USAC_ACCURATE"},
                                                   {FM_RANSAC, "FM_RANSAC"}};
    for (const auto& method : methods) {
        F = findFundamentalMat(q1, q2, method.first, 1.5, 0.99, 10000, mask);
        std::printf("| %s (%zu matches) | %s | %dx%d, %d set |\n", method.second, q1.size(),
                    describe(F).c_str(), mask.rows, mask.cols, countNonZero(mask));
    }
    std::printf("\nBEEM's mask entries set on matches with a ratio above 0.8: %d\n\n", aboveRatio);

    std::printf("## Bad input\n\n| input | method | outcome |\n| --- | --- | --- |\n");
    attempt("threshold -1", "FM_RANSAC",
            [&] { return findFundamentalMat(q1, q2, FM_RANSAC, -1, 0.99, 10000); });
    attempt("threshold -1", "USAC_DEFAULT",
            [&] { return findFundamentalMat(q1, q2, USAC_DEFAULT, -1, 0.99, 10000); });
    attempt("threshold -1", "BEEM",
            [&] { return findFundamentalMatBEEM(m.keypoints1, m.keypoints2, m.ratios, -1, 0.99, 10000); });
    attempt("confidence 1.5", "FM_RANSAC",
            [&] { return findFundamentalMat(q1, q2, FM_RANSAC, 1.5, 1.5, 10000); });
    attempt("confidence 1.5", "USAC_DEFAULT",
            [&] { return findFundamentalMat(q1, q2, USAC_DEFAULT, 1.5, 1.5, 10000); });
    attempt("confidence 1.5", "BEEM",
            [&] { return findFundamentalMatBEEM(m.keypoints1, m.keypoints2, m.ratios, 1.5, 1.5, 10000); });
    std::vector<Point2f> nan1 = q1;
    nan1[5].x = std::nanf("");
    attempt("a NaN coordinate (points1[5])", "FM_RANSAC",
            [&] { return findFundamentalMat(nan1, q2, FM_RANSAC, 1.5, 0.99, 10000); });
    attempt("a NaN coordinate (points1[5])", "USAC_DEFAULT",
            [&] { return findFundamentalMat(nan1, q2, USAC_DEFAULT, 1.5, 0.99, 10000); });
    attempt("a NaN coordinate (points1[5])", "BEEM",
            [&] { return findFundamentalMatBEEM(nan1, q2, noArray()); });
    const std::vector<Point2f> shorter(q2.begin(), q2.end() - 1);
    attempt("points2 one shorter", "FM_RANSAC",
            [&] { return findFundamentalMat(q1, shorter, FM_RANSAC, 1.5, 0.99, 10000); });
    attempt("points2 one shorter", "USAC_DEFAULT",
            [&] { return findFundamentalMat(q1, shorter, USAC_DEFAULT, 1.5, 0.99, 10000); });
    attempt("points2 one shorter", "BEEM", [&] { return findFundamentalMatBEEM(q1, shorter, noArray()); });
    const std::vector<Point2f> seven1(q1.begin(), q1.begin() + 7), seven2(q2.begin(), q2.begin() + 7);
    attempt("7 correspondences", "FM_RANSAC",
            [&] { return findFundamentalMat(seven1, seven2, FM_RANSAC, 1.5, 0.99, 10000); });
    attempt("7 correspondences", "BEEM", [&] { return findFundamentalMatBEEM(seven1, seven2, noArray()); });
}

void dominantPlane(const Matches& m) {
    Mat onPlane;
    findHomography(m.used1, m.used2, RANSAC, 3.0, onPlane, 10000, 0.999);
    std::printf(
        "## Inliers on and off the dominant homography\n\n%zu matches with ratio <= 0.8; the dominant "
        "homography (RANSAC, 3 px) holds %d of them.\n\n",
        m.used1.size(), countNonZero(onPlane));
    std::printf("| method | F | inliers | on the plane | off it |\n| --- | --- | ---: | ---: | ---: |\n");
    auto row = [&](const char* name, const Mat& F, const std::vector<uchar>& inlier) {
        int on = 0, off = 0;
        for (size_t j = 0; j < inlier.size(); j++) {
            if (!inlier[j]) continue;
            if (onPlane.at<uchar>((int)j))
                on++;
            else
                off++;
        }
        std::printf("| %s | %s | %d | %d | %d |\n", name, F.empty() ? "none" : "found", on + off, on, off);
    };
    for (int seed = 0; seed < 5; seed++) {
        BEEMParams params;
        params.randomSeed = seed;
        BEEMReport report;
        Mat mask;
        const Mat F = findFundamentalMatBEEM(m.keypoints1, m.keypoints2, m.ratios, mask, params, report);
        std::vector<uchar> inlier(m.used1.size(), 0);
        for (size_t j = 0; j < inlier.size() && !F.empty(); j++) inlier[j] = mask.at<uchar>(m.usedIndex[j]);
        row(format("BEEM, seed %d (planarFraction %.2f)", seed, report.planarFraction).c_str(), F, inlier);
    }
    const std::pair<int, const char*> methods[] = {{USAC_DEFAULT, "USAC_DEFAULT"},
                                                   {USAC_ACCURATE, "USAC_ACCURATE"},
                                                   {USAC_MAGSAC, "USAC_MAGSAC"},
                                                   {USAC_PROSAC, "USAC_PROSAC"},
                                                   {FM_RANSAC, "FM_RANSAC"}};
    for (const auto& method : methods) {
        // USAC_PROSAC takes the matches best first: sorted by ratio.
        std::vector<int> order(m.used1.size());
        for (size_t j = 0; j < order.size(); j++) order[j] = (int)j;
        if (method.first == USAC_PROSAC)
            std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
                return m.ratios[m.usedIndex[a]] < m.ratios[m.usedIndex[b]];
            });
        std::vector<Point2f> p1, p2;
        for (int j : order) {
            p1.push_back(m.used1[j]);
            p2.push_back(m.used2[j]);
        }
        Mat mask;
        const Mat F = findFundamentalMat(p1, p2, method.first, 1.5, 0.99, 10000, mask);
        std::vector<uchar> inlier(m.used1.size(), 0);
        for (size_t j = 0; j < order.size() && !F.empty(); j++) inlier[order[j]] = mask.at<uchar>((int)j);
        row(method.second, F, inlier);
    }
}

}  // namespace

int main(int argc, char** argv) {
    const String keys =
        "{help h | | print this help}"
        "{@image1 | | first image; a bare name is looked for in the data folder (default: aloeL.jpg, at 1/2 "
        "scale)}"
        "{@image2 | | second image (default: aloeR.jpg)}"
        "{plane | false | count the inliers on and off the dominant homography instead}";
    CommandLineParser parser(argc, argv, keys);
    parser.about(
        "Measures how findFundamentalMatBEEM and findFundamentalMat differ (modules/beem/doc/migration.md).");
    if (parser.has("help")) {
        parser.printMessage();
        return 0;
    }
    std::string p1 = parser.get<std::string>("@image1"), p2 = parser.get<std::string>("@image2");
    const bool aloe = p1.empty() && p2.empty();
    if (p1.empty()) p1 = "aloeL.jpg";
    if (p2.empty()) p2 = "aloeR.jpg";
    // A bare file name is looked for in the data folder.
    for (std::string* p : {&p1, &p2})
        if (p->find('/') == std::string::npos) *p = beem::sampleDataDir() + "/" + *p;
    Mat im1 = imread(p1, IMREAD_GRAYSCALE), im2 = imread(p2, IMREAD_GRAYSCALE);
    if (im1.empty() || im2.empty()) {
        std::fprintf(stderr, "cannot read %s or %s (run scripts/setup.sh to get the sample images)\n",
                     p1.c_str(), p2.c_str());
        return 1;
    }
    if (aloe) {
        resize(im1, im1, Size(), 0.5, 0.5, INTER_AREA);
        resize(im2, im2, Size(), 0.5, 0.5, INTER_AREA);
    }
    const Matches m = match(im1, im2);
    std::printf("%s / %s%s: %zu matches, %zu with ratio <= 0.8\n\n", p1.c_str(), p2.c_str(),
                aloe ? " (1/2 scale)" : "", m.ratios.size(), m.used1.size());
    if (m.used1.size() < 8) {
        std::fprintf(stderr, "too few matches\n");
        return 1;
    }
    if (parser.get<bool>("plane"))
        dominantPlane(m);
    else
        differences(m);
    return 0;
}
