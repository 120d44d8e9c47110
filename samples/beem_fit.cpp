// This file is part of the beem module. See README.md at the top of the repository.
//
// Fits F to a real image pair with BEEM: SIFT keypoints, ratio matching, findFundamentalMatBEEM.
// Prints F, the inlier count and the timing, and USAC_DEFAULT on the same matches for comparison.
#include <cstdio>
#include <iostream>
#include <opencv2/beem.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>

#include "beem_eval/real_scenes.hpp"

using namespace cv;

int main(int argc, char** argv) {
    const String keys =
        "{help h | | print this help}"
        "{@image1 | | first image (default: aloeL.jpg of the data folder)}"
        "{@image2 | | second image (default: aloeR.jpg)}"
        "{threshold | 1.5 | Sampson threshold in px}"
        "{seed | 0 | random seed}"
        "{runs | 20 | timed repetitions of the estimate}";
    CommandLineParser parser(argc, argv, keys);
    parser.about("Fits a fundamental matrix to an image pair with BEEM.");
    if (parser.has("help")) {
        parser.printMessage();
        return 0;
    }
    std::string p1 = parser.get<std::string>("@image1"), p2 = parser.get<std::string>("@image2");
    if (p1.empty()) p1 = beem::sampleDataDir() + "/aloeL.jpg";
    if (p2.empty()) p2 = beem::sampleDataDir() + "/aloeR.jpg";
    const Mat im1 = imread(p1, IMREAD_GRAYSCALE), im2 = imread(p2, IMREAD_GRAYSCALE);
    if (im1.empty() || im2.empty()) {
        std::fprintf(stderr, "cannot read %s or %s (run scripts/setup.sh to get the sample images)\n",
                     p1.c_str(), p2.c_str());
        return 1;
    }
    std::vector<KeyPoint> k1, k2;
    Mat d1, d2;
    Ptr<SIFT> sift = SIFT::create();
    TickMeter tm;
    tm.start();
    sift->detectAndCompute(im1, noArray(), k1, d1);
    sift->detectAndCompute(im2, noArray(), k2, d2);
    const beem::TwoViewCase c = beem::matchDescriptors(k1, d1, k2, d2);
    tm.stop();
    std::printf("%s <-> %s: %zu / %zu keypoints, %zu putative matches (SIFT + matching %.1f ms)\n",
                p1.c_str(), p2.c_str(), k1.size(), k2.size(), c.ratios.size(), tm.getTimeMilli());

    BEEMParams params;
    params.threshold = parser.get<double>("threshold");
    params.randomSeed = parser.get<int>("seed");
    BEEMReport report;
    Mat mask, F;
    const int runs = std::max(1, parser.get<int>("runs"));
    tm.reset();
    for (int r = 0; r < runs; r++) {
        tm.start();
        F = findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, mask, params, report);
        tm.stop();
    }
    if (F.empty()) {
        std::printf("BEEM: no model found (alpha-hat %.3f, %d samples)\n", report.estimatedInlierRate,
                    report.iterations);
    } else {
        std::cout << "F =\n" << F << "\n";
        std::printf(
            "BEEM: %d inliers of %d used matches, %d samples (%d global, %d local, %d exploitations), "
            "alpha-hat %.3f, P_q %.3f, %.3f ms per call (mean of %d calls)\n",
            report.inliers, report.usedCorrespondences, report.iterations, report.globalExplorations,
            report.localExplorations, report.exploitations, report.estimatedInlierRate, report.modelQuality,
            tm.getTimeMilli() / runs, runs);
    }

    // The same matches through USAC_DEFAULT, those under the same ratio threshold.
    std::vector<Point2f> q1, q2;
    for (size_t i = 0; i < c.ratios.size(); i++)
        if (c.ratios[i] <= params.ratioThreshold) {
            q1.push_back(c.keypoints1[i].pt);
            q2.push_back(c.keypoints2[i].pt);
        }
    if (q1.size() >= 8) {
        tm.reset();
        Mat umask, U;
        for (int r = 0; r < runs; r++) {
            tm.start();
            U = findFundamentalMat(q1, q2, USAC_DEFAULT, params.threshold, 0.99, 10000, umask);
            tm.stop();
        }
        std::printf("USAC_DEFAULT: %d inliers, %.3f ms per call\n", U.empty() ? 0 : countNonZero(umask),
                    tm.getTimeMilli() / runs);
    }
    return F.empty() ? 2 : 0;
}
