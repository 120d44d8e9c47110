// This file is part of the beem module. See README.md at the top of the repository.
//
// Fits F to the aloe pair through the installed library: SIFT, BFMatcher::knnMatch, fromKnnMatches, BEEM.
// aloe is a rectified pair, so the true epipolar lines are the image rows: nearly all inliers must have y2
// within 2 px of y1 (the 1.5 px Sampson threshold of that F is sqrt(2) * 1.5 px of row distance),
// and the epipole must be at infinity along x (within 5 degrees).
#include <cstdio>
#include <opencv2/beem.hpp>
#include <opencv2/imgcodecs.hpp>

int main(int argc, char** argv) {
    if (argc < 2) return std::fprintf(stderr, "usage: consumer DATA_DIR\n"), 1;
    const std::string dir = argv[1];
    const cv::Mat im1 = cv::imread(dir + "/aloeL.jpg", cv::IMREAD_GRAYSCALE);
    const cv::Mat im2 = cv::imread(dir + "/aloeR.jpg", cv::IMREAD_GRAYSCALE);
    if (im1.empty() || im2.empty()) return std::fprintf(stderr, "no aloe pair in %s\n", dir.c_str()), 1;
    std::vector<cv::KeyPoint> q, t;
    cv::Mat dq, dt;
    cv::SIFT::create(4000)->detectAndCompute(im1, cv::noArray(), q, dq);
    cv::SIFT::create(4000)->detectAndCompute(im2, cv::noArray(), t, dt);
    std::vector<std::vector<cv::DMatch>> knn;
    cv::BFMatcher(cv::NORM_L2).knnMatch(dq, dt, knn, 2);
    std::vector<cv::KeyPoint> k1, k2;
    std::vector<float> ratios;
    std::vector<cv::DMatch> matches;
    cv::beem::fromKnnMatches(q, t, knn, k1, k2, ratios, matches);
    cv::Mat mask;
    const cv::Mat F = cv::findFundamentalMatBEEM(k1, k2, ratios, mask);
    int inliers = 0, offRow = 0;
    for (size_t i = 0; i < k1.size(); i++)
        if (mask.at<uchar>((int)i)) {
            inliers++;
            offRow += std::abs(k1[i].pt.y - k2[i].pt.y) > 2;
        }
    cv::Mat e;  // the epipole in image 1: F e = 0
    if (!F.empty()) cv::SVD::solveZ(F, e);
    const bool epipoleAlongX =
        !F.empty() && std::abs(e.at<double>(0)) > 0 &&
        std::abs(e.at<double>(2)) < std::abs(e.at<double>(0)) * 1e-3 &&
        std::abs(e.at<double>(1)) < std::abs(e.at<double>(0)) * std::tan(5 * CV_PI / 180);
    std::printf("%zu matches, %d inliers, %d off their row, epipole (%g, %g, %g)\n", k1.size(), inliers,
                offRow, F.empty() ? 0 : e.at<double>(0), F.empty() ? 0 : e.at<double>(1),
                F.empty() ? 0 : e.at<double>(2));
    return inliers >= 100 && offRow <= inliers / 20 && epipoleAlongX ? 0 : 1;
}
