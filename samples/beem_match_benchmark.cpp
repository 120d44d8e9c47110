// This file is part of the beem module. See README.md at the top of the repository.
//
// Measures beem::ratioMatch against exact 2-NN search (cv::BFMatcher) on one image pair: time per
// call (the fastest of --runs, index build included) and the share of the matches that exact search
// accepts at ratio 0.8 which ratioMatch keeps (same train keypoint, ratio at most 0.8). SIFT descriptors
// over a grid of kd-tree parameters, ORB descriptors over a grid of LSH parameters. Prints Markdown tables
// (modules/beem/doc/matching.md).
//
//   beem_match_benchmark [image1 image2] [--features=5000] [--runs=7] [--threads=N] [--homography=H.xml]
#include <algorithm>
#include <cstdio>
#include <opencv2/beem.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>

#include "beem_eval/real_scenes.hpp"

using namespace cv;

namespace {

struct Exact {
    std::vector<int> train;     // nearest train descriptor of each query, -1 where the ratio is above 0.8
    std::vector<bool> correct;  // with --homography: the accepted match is within 3 px of H's mapping
    int accepted = 0, acceptedCorrect = 0;
    double ms = 0;
};

template <typename F>
double fastestMs(int runs, F f) {
    double best = 1e300;
    for (int r = 0; r < runs; r++) {
        TickMeter tm;
        tm.start();
        f();
        tm.stop();
        best = std::min(best, tm.getTimeMilli());
    }
    return best;
}

Exact exactSearch(const std::vector<KeyPoint>& k1, const Mat& d1, const std::vector<KeyPoint>& k2,
                  const Mat& d2, int normType, const Matx33d& H, int runs) {
    Exact e;
    std::vector<std::vector<DMatch>> knn;
    e.ms = fastestMs(runs, [&] {
        knn.clear();  // knnMatch appends
        BFMatcher(normType).knnMatch(d1, d2, knn, 2);
    });
    e.train.assign(d1.rows, -1);
    e.correct.assign(d1.rows, false);
    for (const std::vector<DMatch>& l : knn) {
        const float ratio = l[1].distance > 0 ? l[0].distance / l[1].distance : 1.f;
        if (ratio > 0.8f) continue;
        e.train[l[0].queryIdx] = l[0].trainIdx;
        e.accepted++;
        if (H == Matx33d::zeros()) continue;
        const Vec3d p = H * Vec3d(k1[l[0].queryIdx].pt.x, k1[l[0].queryIdx].pt.y, 1);
        const bool correct = norm(Point2d(p[0] / p[2], p[1] / p[2]) - Point2d(k2[l[0].trainIdx].pt)) < 3;
        e.correct[l[0].queryIdx] = correct;
        e.acceptedCorrect += correct;
    }
    return e;
}

void row(const char* name, const std::vector<KeyPoint>& k1, const Mat& d1, const std::vector<KeyPoint>& k2,
         const Mat& d2, const beem::RatioMatcherParams& params, const Exact& exact, int runs) {
    std::vector<KeyPoint> m1, m2;
    std::vector<float> ratios;
    std::vector<DMatch> matches;
    const double ms =
        fastestMs(runs, [&] { beem::ratioMatch(k1, d1, k2, d2, m1, m2, ratios, matches, params); });
    int kept = 0, keptCorrect = 0;
    for (size_t i = 0; i < matches.size(); i++) {
        const bool k = ratios[i] <= 0.8f && exact.train[matches[i].queryIdx] == matches[i].trainIdx;
        kept += k;
        keptCorrect += k && exact.correct[matches[i].queryIdx];
    }
    std::printf("| %s | %.1f | %.1fx | %d of %d | %.2f%% |", name, ms, exact.ms / ms, kept, exact.accepted,
                100.0 * kept / std::max(1, exact.accepted));
    if (exact.acceptedCorrect > 0)
        std::printf(" %d of %d | %.2f%% |", keptCorrect, exact.acceptedCorrect,
                    100.0 * keptCorrect / exact.acceptedCorrect);
    std::printf("\n");
}

void header(const char* what, const Exact& exact, int n1, int n2) {
    std::printf("\n%s, %d x %d descriptors; cv::BFMatcher 2-NN: %.1f ms, %d matches at ratio <= 0.8\n\n",
                what, n1, n2, exact.ms, exact.accepted);
    std::printf(
        "| ratioMatch | ms | faster than BFMatcher | kept | retention |%s\n| --- | ---: | ---: | ---: | ---: "
        "|%s\n",
        exact.acceptedCorrect > 0 ? " correct kept | correct retention |" : "",
        exact.acceptedCorrect > 0 ? " ---: | ---: |" : "");
}

}  // namespace

int main(int argc, char** argv) {
    const String keys =
        "{help h | | print this help}"
        "{@image1 | | first image (default: aloeL.jpg of the data folder)}"
        "{@image2 | | second image (default: aloeR.jpg)}"
        "{features | 5000 | SIFT and ORB features per image}"
        "{runs | 7 | timed calls per row; the fastest is reported}"
        "{threads | -1 | cv::setNumThreads (-1: OpenCV's default)}"
        "{homography | | 3x3 homography from image 1 to image 2 (e.g. H1to3p.xml for graf1/graf3): also "
        "count "
        "the correct matches (within 3 px)}";
    CommandLineParser parser(argc, argv, keys);
    parser.about(
        "Times beem::ratioMatch against cv::BFMatcher and measures how many exact matches it keeps.");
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
    const int features = parser.get<int>("features"), runs = std::max(1, parser.get<int>("runs"));
    Matx33d H = Matx33d::zeros();
    if (!parser.get<std::string>("homography").empty()) {
        FileStorage fs(parser.get<std::string>("homography"), FileStorage::READ);
        Mat h;
        if (fs.isOpened()) fs.getFirstTopLevelNode() >> h;
        if (h.size() != Size(3, 3)) {
            std::fprintf(stderr, "no 3x3 matrix in %s\n", parser.get<std::string>("homography").c_str());
            return 1;
        }
        h.convertTo(h, CV_64F);
        H = Matx33d(h);
    }
    if (parser.get<int>("threads") >= 0) setNumThreads(parser.get<int>("threads"));
    std::printf("%s <-> %s, %d threads, fastest of %d calls\n", p1.c_str(), p2.c_str(), getNumThreads(),
                runs);

    std::vector<KeyPoint> k1, k2;
    Mat d1, d2;
    SIFT::create(features)->detectAndCompute(im1, noArray(), k1, d1);
    SIFT::create(features)->detectAndCompute(im2, noArray(), k2, d2);
    Exact exact = exactSearch(k1, d1, k2, d2, NORM_L2, H, runs);
    header("SIFT", exact, d1.rows, d2.rows);
    const beem::RatioMatcherParams defaults;
    for (int trees : {1, 2, 4})
        for (int checks : {16, 24, 28, 32, 48, 64, 128}) {
            beem::RatioMatcherParams p;
            p.trees = trees;
            p.checks = checks;
            const bool isDefault = trees == defaults.trees && checks == defaults.checks;
            row(format("trees %d, checks %d%s", trees, checks, isDefault ? " (default)" : "").c_str(), k1, d1,
                k2, d2, p, exact, runs);
        }

    ORB::create(features)->detectAndCompute(im1, noArray(), k1, d1);
    ORB::create(features)->detectAndCompute(im2, noArray(), k2, d2);
    exact = exactSearch(k1, d1, k2, d2, NORM_HAMMING, H, runs);
    header("ORB", exact, d1.rows, d2.rows);
    for (int tables : {4, 8, 12})
        for (int key : {12, 16, 20})
            for (int level : {1, 2}) {
                beem::RatioMatcherParams p;
                p.lshTables = tables;
                p.lshKeySize = key;
                p.lshMultiProbeLevel = level;
                const bool isDefault = tables == defaults.lshTables && key == defaults.lshKeySize &&
                                       level == defaults.lshMultiProbeLevel;
                row(format("LSH %d tables, %d-bit keys, probe level %d%s", p.lshTables, p.lshKeySize, level,
                           isDefault ? " (default)" : "")
                        .c_str(),
                    k1, d1, k2, d2, p, exact, runs);
            }
    return 0;
}
