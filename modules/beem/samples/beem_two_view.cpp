// This file is part of the beem module. See LICENSE and README.md at the top of the repository.
/**
@file beem_two_view.cpp
@brief Two-view epipolar geometry with BEEM: detects and ratio-matches features in two images,
estimates the fundamental matrix with cv::findFundamentalMatBEEM and, on the same matches, with
cv::findFundamentalMat(USAC_DEFAULT), prints F, the inliers and the time of each stage, and writes
one picture of BEEM's inlier matches and epipolar lines in both images.

Usage: beem_two_view [img1 img2] [--out=beem_two_view.png] [--detector=sift|orb|akaze]
                     [--threshold=px] [--seed=0] [--runs=1]
*/
#include <iostream>
#include <opencv2/calib3d.hpp>

#include "beem_sample_common.hpp"

using namespace cv;

int main(int argc, char** argv) {
    const std::string keys = std::string(beem_sample::commonKeys) +
                             "{out       | beem_two_view.png | the picture of BEEM's result}"
                             "{seed      | 0                 | BEEMParams::randomSeed}";
    CommandLineParser parser(argc, argv, keys);
    parser.about(
        "Estimates the fundamental matrix of an image pair with BEEM (cv::findFundamentalMatBEEM) and\n"
        "with USAC_DEFAULT on the same matches, and draws BEEM's inliers and epipolar lines.\n"
        "Without images it takes aloeL.jpg and aloeR.jpg of $BEEM_DATA_DIR (default ~/.cache/beem/data).\n"
        "Exit status: 0, 1 on bad arguments or an image that cannot be read, 2 when BEEM finds no model.");
    if (parser.has("help")) {
        parser.printMessage();
        return 0;
    }
    beem_sample::Options opt;
    if (!beem_sample::readOptions(parser, opt)) return 1;
    const std::string out = parser.get<std::string>("out");

    const beem_sample::PairMatches m = beem_sample::detectAndMatch(opt);
    std::printf("%s <-> %s\n%s: %zu / %zu keypoints (%.1f ms); cv::beem::ratioMatch: %zu matches (%.1f ms)\n",
                opt.path1.c_str(), opt.path2.c_str(), opt.detector.c_str(), m.keypoints1.size(),
                m.keypoints2.size(), m.detectMs, m.ratios.size(), m.matchMs);

    BEEMParams params;
    params.threshold = opt.threshold;
    params.randomSeed = parser.get<int>("seed");
    BEEMReport report;
    Mat F, mask;
    std::vector<double> total, prior, points, search, refine;
    for (int r = 0; r < opt.runs; r++) {
        TickMeter tm;
        tm.start();
        F = findFundamentalMatBEEM(m.matched1, m.matched2, m.ratios, mask, params, report);
        tm.stop();
        total.push_back(tm.getTimeMilli());
        prior.push_back(report.priorTime);
        points.push_back(report.pointsTime);
        search.push_back(report.searchTime);
        refine.push_back(report.refineTime);
    }
    const char* kind = report.sampleKind == BEEMReport::SAMPLE_2SIFT ? "2-SIFT" : "seven-point";
    std::printf("\nBEEM (%s samples): ", kind);
    if (F.empty()) {
        std::printf("no model found (alpha-hat %.3f, %d samples)\n", report.estimatedInlierRate,
                    report.iterations);
    } else {
        std::cout << "F =\n" << F << "\n";
        std::printf(
            "  %d inliers (the mask); searched %d matches (ratio <= %.2f), one per location pair (%d "
            "location twins and %d copies left out); %d samples: %d global, %d local, %d "
            "exploitations;"
            " alpha-hat %.3f, P_q %.3f\n",
            report.inliers, report.usedCorrespondences, params.ratioThreshold, report.sameLocation,
            report.duplicates, report.iterations, report.globalExplorations, report.localExplorations,
            report.exploitations, report.estimatedInlierRate, report.modelQuality);
    }
    std::printf(
        "  time (ms, median of %d): %.3f in all; prior %.3f, points %.3f, search %.3f, refit %.3f\n"
        "  (BEEMReport's stages; the rest is the input checks, the copies and the mask)\n",
        opt.runs, beem_sample::median(total), beem_sample::median(prior), beem_sample::median(points),
        beem_sample::median(search), beem_sample::median(refine));

    // USAC_DEFAULT on the matches BEEM uses.
    const beem_sample::UsedMatches u = beem_sample::usedMatches(m, params.ratioThreshold);
    if (u.points1.size() >= 8) {
        Mat U, umask;
        std::vector<double> times;
        for (int r = 0; r < opt.runs; r++) {
            TickMeter tm;
            tm.start();
            U = findFundamentalMat(u.points1, u.points2, USAC_DEFAULT, params.threshold, params.confidence,
                                   params.maxIterations, umask);
            tm.stop();
            times.push_back(tm.getTimeMilli());
        }
        std::printf("\nUSAC_DEFAULT on the same %zu matches: ", u.points1.size());
        if (U.empty())
            std::printf("no model found");
        else
            std::cout << "F =\n" << U << "\n  " << countNonZero(umask) << " inliers";
        std::printf(", %.3f ms (median of %d)\n", beem_sample::median(times), opt.runs);
    }

    // The picture: BEEM's result on the matches it used.
    std::vector<uchar> used(u.index.size(), 0);
    for (size_t j = 0; j < u.index.size(); j++) used[j] = mask.empty() ? 0 : mask.at<uchar>(u.index[j]);
    const std::string title =
        cv::format("BEEM (%s): %d inliers of %zu matches, %.2f ms", opt.detector.c_str(),
                   F.empty() ? 0 : report.inliers, u.index.size(), beem_sample::median(total));
    if (!beem_sample::writePicture(
            out, beem_sample::drawResult(opt.image1, opt.image2, u.points1, u.points2, used, F, title)))
        return 1;
    std::printf("\npicture: %s\n", out.c_str());
    return F.empty() ? 2 : 0;
}
