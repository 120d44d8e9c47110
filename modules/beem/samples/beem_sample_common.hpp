// This file is part of the beem module. See LICENSE and README.md at the top of the repository.
//
// What the samples beem_two_view and beem_vs_usac share: finding and reading the image pair,
// detection and ratio matching (cv::beem::ratioMatch), the matches every method gets, the Sampson
// error of a result and the picture of a result. Only the public library and OpenCV.
#ifndef BEEM_SAMPLE_COMMON_HPP
#define BEEM_SAMPLE_COMMON_HPP

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <opencv2/beem.hpp>
#include <opencv2/beem/geometry.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

namespace beem_sample {

//! The command-line keys both samples take.
static const char* const commonKeys =
    "{help h    |           | print this message}"
    "{@image1   | aloeL.jpg | first image (a name alone is also looked for in the data folder)}"
    "{@image2   | aloeR.jpg | second image}"
    "{detector  | sift      | sift, orb or akaze}"
    "{threshold | 1.5       | inlier threshold: Sampson distance in px}"
    "{runs      | 1         | timed calls of each estimator (the times printed are their median)}";

//! Registers the folder of the sample images with cv::samples::findFile: $BEEM_DATA_DIR, else
//! $BEEM_CACHE_DIR/data, else ~/.cache/beem/data (where scripts/setup.sh puts them).
inline void addDataSearchPath() {
    const char* dir = std::getenv("BEEM_DATA_DIR");
    const char* cache = std::getenv("BEEM_CACHE_DIR");
    const char* home = std::getenv("HOME");
    if (dir && *dir)
        cv::samples::addSamplesDataSearchPath(dir);
    else if (cache && *cache)
        cv::samples::addSamplesDataSearchPath(std::string(cache) + "/data");
    else if (home && *home)
        cv::samples::addSamplesDataSearchPath(std::string(home) + "/.cache/beem/data");
}

//! The images, the detector, the threshold and the number of runs of the command line, checked.
struct Options {
    std::string path1, path2, detector;
    cv::Mat image1, image2;  // colour
    double threshold = 1.5;
    int runs = 1;
};

//! Parses and checks the common keys and reads both images. On a bad value or an image that is
//! missing or unreadable it prints what is wrong and the usage to stderr and returns false.
inline bool readOptions(cv::CommandLineParser& parser, Options& o) {
    o.path1 = parser.get<std::string>("@image1");
    o.path2 = parser.get<std::string>("@image2");
    o.detector = parser.get<std::string>("detector");
    o.threshold = parser.get<double>("threshold");
    o.runs = parser.get<int>("runs");
    std::string error;
    if (!parser.check()) {
        parser.printErrors();
        error = "invalid arguments";
    } else if (o.detector != "sift" && o.detector != "orb" && o.detector != "akaze") {
        error = "unknown --detector '" + o.detector + "' (sift, orb or akaze)";
    } else if (!(o.threshold > 0) || !std::isfinite(o.threshold)) {
        error = "--threshold must be a positive number of pixels";
    } else if (o.runs < 1) {
        error = "--runs must be at least 1";
    } else {
        addDataSearchPath();
        std::string* paths[2] = {&o.path1, &o.path2};
        cv::Mat* images[2] = {&o.image1, &o.image2};
        for (int i = 0; i < 2 && error.empty(); i++) {
            const std::string found = cv::samples::findFile(*paths[i], false, true);
            if (!found.empty()) *images[i] = cv::imread(found, cv::IMREAD_COLOR);
            if (images[i]->empty()) {
                error = "cannot read the image '" + *paths[i] + "'" +
                        (found.empty() ? " (no such file, here or in the data folder)" : " (not an image)");
                if (found.empty() && (*paths[i] == "aloeL.jpg" || *paths[i] == "aloeR.jpg"))
                    error += "; scripts/setup.sh puts the sample images in ~/.cache/beem/data";
            } else {
                *paths[i] = found;
            }
        }
    }
    if (error.empty()) return true;
    std::fprintf(stderr, "error: %s\n\n", error.c_str());
    std::fflush(stderr);
    parser.printMessage();
    return false;
}

//! Keypoints, descriptors and the ratio matches of an image pair.
struct PairMatches {
    std::vector<cv::KeyPoint> keypoints1, keypoints2;  // all detected
    // ratioMatch's output: entry i is keypoints1[matches[i].queryIdx] <-> keypoints2[matches[i].trainIdx]
    std::vector<cv::KeyPoint> matched1, matched2;
    std::vector<float> ratios;
    std::vector<cv::DMatch> matches;
    double detectMs = 0, matchMs = 0;
};

inline cv::Ptr<cv::Feature2D> createDetector(const std::string& name) {
    if (name == "orb") return cv::ORB::create(5000);
    if (name == "akaze") return cv::AKAZE::create();
    return cv::SIFT::create();
}

//! Detects with @p detector on the grey images and matches with cv::beem::ratioMatch.
inline PairMatches detectAndMatch(const Options& o) {
    PairMatches m;
    cv::Ptr<cv::Feature2D> detector = createDetector(o.detector);
    cv::Mat gray1, gray2, d1, d2;
    cv::cvtColor(o.image1, gray1, cv::COLOR_BGR2GRAY);
    cv::cvtColor(o.image2, gray2, cv::COLOR_BGR2GRAY);
    cv::TickMeter tm;
    tm.start();
    detector->detectAndCompute(gray1, cv::noArray(), m.keypoints1, d1);
    detector->detectAndCompute(gray2, cv::noArray(), m.keypoints2, d2);
    tm.stop();
    m.detectMs = tm.getTimeMilli();
    tm.reset();
    tm.start();
    cv::beem::ratioMatch(m.keypoints1, d1, m.keypoints2, d2, m.matched1, m.matched2, m.ratios, m.matches);
    tm.stop();
    m.matchMs = tm.getTimeMilli();
    return m;
}

//! The matches that cv::findFundamentalMat gets: those BEEM uses too (ratio <= @p ratioThreshold),
//! as points, with their indices into PairMatches::ratios.
struct UsedMatches {
    std::vector<cv::Point2f> points1, points2;
    std::vector<int> index;
};

inline UsedMatches usedMatches(const PairMatches& m, double ratioThreshold) {
    UsedMatches u;
    for (size_t i = 0; i < m.ratios.size(); i++)
        if (m.ratios[i] <= ratioThreshold) {
            u.points1.push_back(m.matched1[i].pt);
            u.points2.push_back(m.matched2[i].pt);
            u.index.push_back(static_cast<int>(i));
        }
    return u;
}

//! RMS Sampson distance (px) of the correspondences that @p mask marks; NaN when it marks none.
inline double sampsonRms(const cv::Mat& F, const std::vector<cv::Point2f>& p1,
                         const std::vector<cv::Point2f>& p2, const std::vector<uchar>& mask) {
    if (F.empty()) return NAN;
    const cv::Matx33d f(F.ptr<double>());
    double sum = 0;
    int n = 0;
    for (size_t i = 0; i < p1.size(); i++)
        if (mask[i]) {
            const double d = cv::beem::sampsonDistance(f, p1[i], p2[i]);
            sum += d * d;
            n++;
        }
    return n ? std::sqrt(sum / n) : NAN;
}

//! Median of the times, in ms.
inline double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? NAN : v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

// The part of the line a x + b y + c = 0 inside a w x h image, shifted by @p offset; false if
// it misses the image.
inline bool lineInImage(const cv::Vec3d& l, cv::Size size, cv::Point offset, cv::Point& a, cv::Point& b) {
    const double big = 4.0 * (size.width + size.height);
    cv::Point2d p0, p1;
    if (std::abs(l[1]) > std::abs(l[0])) {  // not steep: intersect x = -big and x = +big
        p0 = cv::Point2d(-big, -(l[2] - l[0] * big) / l[1]);
        p1 = cv::Point2d(big, -(l[2] + l[0] * big) / l[1]);
    } else if (std::abs(l[0]) > 0) {
        p0 = cv::Point2d(-(l[2] - l[1] * big) / l[0], -big);
        p1 = cv::Point2d(-(l[2] + l[1] * big) / l[0], big);
    } else {
        return false;
    }
    a = cv::Point(cvRound(p0.x), cvRound(p0.y));
    b = cv::Point(cvRound(p1.x), cvRound(p1.y));
    if (!cv::clipLine(cv::Rect(0, 0, size.width, size.height), a, b)) return false;
    a += offset;
    b += offset;
    return true;
}

/** The picture of a result: both images side by side, the inliers as green dots joined by thin
lines (every k-th of them, so that about 60 are joined), the outliers among @p p1 / @p p2 as small
red dots, and for about 12 inliers spread over the set the epipolar lines in both images (F x1 in
image 2, F^T x2 in image 1), each pair in its own colour and through its circled points; a title
line on top. F may be empty: then only the matches are drawn. */
inline cv::Mat drawResult(const cv::Mat& image1, const cv::Mat& image2, const std::vector<cv::Point2f>& p1,
                          const std::vector<cv::Point2f>& p2, const std::vector<uchar>& mask,
                          const cv::Mat& F, const std::string& title) {
    // Text and dots in proportion to the picture (aloe side by side is 2564 px wide).
    const double fontScale = std::max(0.6, (image1.cols + image2.cols) / 1800.0);
    const int banner = cvRound(40 * fontScale);
    const int width = image1.cols + image2.cols, height = std::max(image1.rows, image2.rows) + banner;
    cv::Mat canvas(height, width, CV_8UC3, cv::Scalar::all(255));
    image1.copyTo(canvas(cv::Rect(0, banner, image1.cols, image1.rows)));
    image2.copyTo(canvas(cv::Rect(image1.cols, banner, image2.cols, image2.rows)));
    const cv::Point o1(0, banner), o2(image1.cols, banner);
    std::vector<int> inliers;
    for (size_t i = 0; i < p1.size(); i++) {
        if (mask[i]) {
            inliers.push_back(static_cast<int>(i));
        } else {
            cv::circle(canvas, cv::Point(p1[i]) + o1, 2, cv::Scalar(0, 0, 255), cv::FILLED, cv::LINE_AA);
            cv::circle(canvas, cv::Point(p2[i]) + o2, 2, cv::Scalar(0, 0, 255), cv::FILLED, cv::LINE_AA);
        }
    }
    const size_t joinStep = std::max<size_t>(1, inliers.size() / 60);
    for (size_t j = 0; j < inliers.size(); j++) {
        const int i = inliers[j];
        const cv::Point a = cv::Point(p1[i]) + o1, b = cv::Point(p2[i]) + o2;
        if (j % joinStep == 0) cv::line(canvas, a, b, cv::Scalar(60, 160, 60), 1, cv::LINE_AA);
        cv::circle(canvas, a, 2, cv::Scalar(0, 200, 0), cv::FILLED, cv::LINE_AA);
        cv::circle(canvas, b, 2, cv::Scalar(0, 200, 0), cv::FILLED, cv::LINE_AA);
    }
    if (!F.empty() && !inliers.empty()) {
        const cv::Matx33d f(F.ptr<double>());
        const int lines = std::min<int>(12, static_cast<int>(inliers.size()));
        for (int k = 0; k < lines; k++) {
            const int i = inliers[(static_cast<size_t>(k) * inliers.size()) / lines];
            cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(180 * k / lines, 255, 230)), bgr;
            cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
            const cv::Vec3b c = bgr.at<cv::Vec3b>(0, 0);
            const cv::Scalar colour(c[0], c[1], c[2]);
            const cv::Vec3d x1(p1[i].x, p1[i].y, 1), x2(p2[i].x, p2[i].y, 1);
            cv::Point a, b;
            if (lineInImage(f * x1, image2.size(), o2, a, b)) cv::line(canvas, a, b, colour, 1, cv::LINE_AA);
            if (lineInImage(f.t() * x2, image1.size(), o1, a, b))
                cv::line(canvas, a, b, colour, 1, cv::LINE_AA);
            cv::circle(canvas, cv::Point(p1[i]) + o1, 6, colour, 2, cv::LINE_AA);
            cv::circle(canvas, cv::Point(p2[i]) + o2, 6, colour, 2, cv::LINE_AA);
        }
    }
    cv::putText(canvas, title, cv::Point(8, banner - cvRound(12 * fontScale)), cv::FONT_HERSHEY_SIMPLEX,
                fontScale, cv::Scalar::all(0), fontScale > 1 ? 2 : 1, cv::LINE_AA);
    return canvas;
}

//! Writes @p image to @p path; prints an error and returns false when that fails.
inline bool writePicture(const std::string& path, const cv::Mat& image) {
    bool ok = false;
    try {
        ok = cv::imwrite(path, image);
    } catch (const cv::Exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
    }
    if (!ok) std::fprintf(stderr, "error: cannot write the picture '%s'\n", path.c_str());
    return ok;
}

}  // namespace beem_sample

#endif
