// This file is part of the beem module. See LICENSE and README.md at the top of the repository.
/**
@file beem_vs_usac.cpp
@brief BEEM against every USAC flag of cv::findFundamentalMat on one image pair: detects and
ratio-matches features, gives every method the same matches and threshold, prints one table
(inliers, Sampson RMS, time) and writes one picture per method.

Usage: beem_vs_usac [img1 img2] [--out=beem_vs_usac] [--detector=sift|orb|akaze] [--threshold=px]
                    [--runs=1]
*/
#include <numeric>
#include <opencv2/calib3d.hpp>

#include "beem_sample_common.hpp"

using namespace cv;

namespace {

struct Method {
    const char* name;
    int flag;  // of cv::findFundamentalMat; -1 for BEEM
};

// OpenCV 4.6's USAC flags for a fundamental matrix. USAC_PROSAC is given the matches sorted by
// ratio (best first), as PROSAC assumes.
const Method methods[] = {{"BEEM", -1},
                          {"USAC_DEFAULT", USAC_DEFAULT},
                          {"USAC_PARALLEL", USAC_PARALLEL},
                          {"USAC_FM_8PTS", USAC_FM_8PTS},
                          {"USAC_FAST", USAC_FAST},
                          {"USAC_ACCURATE", USAC_ACCURATE},
                          {"USAC_PROSAC", USAC_PROSAC},
                          {"USAC_MAGSAC", USAC_MAGSAC}};

}  // namespace

int main(int argc, char** argv) {
    const std::string keys = std::string(beem_sample::commonKeys) +
                             "{out       | beem_vs_usac | the pictures are <out>_<method>.png}";
    CommandLineParser parser(argc, argv, keys);
    parser.about(
        "Compares BEEM (cv::findFundamentalMatBEEM) with every USAC flag of cv::findFundamentalMat on\n"
        "the same matches of an image pair: one table, one picture per method.\n"
        "Without images it takes aloeL.jpg and aloeR.jpg of $BEEM_DATA_DIR (default ~/.cache/beem/data).\n"
        "'inliers' is the method's own mask; 'at thr' counts the used matches within the threshold\n"
        "(Sampson distance) of the F returned, the same rule for every method; 'RMS' is the Sampson\n"
        "RMS of the mask's inliers. Exit status: 0, or 1 on bad arguments or an unreadable image.");
    if (parser.has("help")) {
        parser.printMessage();
        return 0;
    }
    beem_sample::Options opt;
    if (!beem_sample::readOptions(parser, opt)) return 1;
    const std::string out = parser.get<std::string>("out");

    const beem_sample::PairMatches m = beem_sample::detectAndMatch(opt);
    BEEMParams params;
    params.threshold = opt.threshold;
    const beem_sample::UsedMatches u = beem_sample::usedMatches(m, params.ratioThreshold);
    std::printf(
        "%s <-> %s\n%s: %zu / %zu keypoints, %zu matches, %zu with ratio <= %.2f (every method gets those)\n",
        opt.path1.c_str(), opt.path2.c_str(), opt.detector.c_str(), m.keypoints1.size(), m.keypoints2.size(),
        m.ratios.size(), u.index.size(), params.ratioThreshold);
    if (u.index.size() < 8) {
        std::fprintf(stderr, "error: %zu matches are too few for a fundamental matrix (8 at least)\n",
                     u.index.size());
        return 1;
    }
    // PROSAC's order: by ratio, best first.
    std::vector<int> byRatio(u.index.size());
    std::iota(byRatio.begin(), byRatio.end(), 0);
    std::stable_sort(byRatio.begin(), byRatio.end(),
                     [&](int a, int b) { return m.ratios[u.index[a]] < m.ratios[u.index[b]]; });
    std::vector<Point2f> sorted1, sorted2;
    for (int i : byRatio) {
        sorted1.push_back(u.points1[i]);
        sorted2.push_back(u.points2[i]);
    }

    std::printf(
        "\n| method | F | inliers | at %.1f px | Sampson RMS (px) | time (ms, median of %d) | picture |\n",
        opt.threshold, opt.runs);
    std::printf("| --- | --- | ---: | ---: | ---: | ---: | --- |\n");
    for (const Method& method : methods) {
        Mat F;
        std::vector<uchar> mask(u.index.size(), 0);
        std::vector<double> times;
        for (int r = 0; r < opt.runs; r++) {
            Mat mk;
            TickMeter tm;
            if (method.flag < 0) {
                tm.start();
                F = findFundamentalMatBEEM(m.matched1, m.matched2, m.ratios, mk, params);
                tm.stop();
                for (size_t j = 0; j < u.index.size(); j++) mask[j] = mk.at<uchar>(u.index[j]);
            } else {
                const bool prosac = method.flag == USAC_PROSAC;
                tm.start();
                F = findFundamentalMat(prosac ? sorted1 : u.points1, prosac ? sorted2 : u.points2,
                                       method.flag, params.threshold, params.confidence, params.maxIterations,
                                       mk);
                tm.stop();
                std::fill(mask.begin(), mask.end(), 0);
                if (!F.empty())
                    for (size_t j = 0; j < mask.size(); j++)
                        mask[prosac ? byRatio[j] : j] = mk.at<uchar>(static_cast<int>(j));
            }
            times.push_back(tm.getTimeMilli());
        }
        if (!F.empty() && (F.rows != 3 || F.cols != 3)) F = F.rowRange(0, 3).clone();  // first of several
        int atThreshold = 0;
        if (!F.empty()) {
            const Matx33d f(F.ptr<double>());
            for (size_t j = 0; j < u.index.size(); j++)
                atThreshold += beem::sampsonDistance(f, u.points1[j], u.points2[j]) <= opt.threshold;
        }
        const int inliers = F.empty() ? 0 : countNonZero(mask);
        const double rms = beem_sample::sampsonRms(F, u.points1, u.points2, mask);
        const std::string picture = out + "_" + method.name + ".png";
        const std::string title = cv::format("%s: %d inliers of %zu matches, %.2f ms", method.name, inliers,
                                             u.index.size(), beem_sample::median(times));
        if (!beem_sample::writePicture(picture, beem_sample::drawResult(opt.image1, opt.image2, u.points1,
                                                                        u.points2, mask, F, title)))
            return 1;
        std::printf("| %s | %s | %d | %d | %s | %.3f | %s |\n", method.name, F.empty() ? "none" : "found",
                    inliers, atThreshold, F.empty() ? "-" : cv::format("%.3f", rms).c_str(),
                    beem_sample::median(times), picture.c_str());
        std::fflush(stdout);
    }
    return 0;
}
