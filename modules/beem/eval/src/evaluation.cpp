// This file is part of the beem module. See README.md at the top of the repository.
#include "beem_eval/evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <numeric>
#include <opencv2/beem.hpp>
#include <opencv2/calib3d.hpp>
#include <ostream>

namespace cv {
namespace beem {

namespace {
const char* const kNames[METHOD_COUNT] = {"BEEM",        "USAC_DEFAULT", "USAC_ACCURATE", "USAC_MAGSAC",
                                          "USAC_PROSAC", "USAC_FAST",    "FM_RANSAC",     "FM_LMEDS"};
const int kFlags[METHOD_COUNT] = {0,           USAC_DEFAULT, USAC_ACCURATE, USAC_MAGSAC,
                                  USAC_PROSAC, USAC_FAST,    FM_RANSAC,     FM_LMEDS};

double median(std::vector<double> v) {
    if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
    const size_t m = v.size() / 2;
    std::nth_element(v.begin(), v.begin() + m, v.end());
    return v[m];
}
}  // namespace

bool isSuccess(const TwoViewCase& c, InputArray mask) {
    if (c.labels.empty()) CV_Error(Error::StsBadArg, "isSuccess: the case has no labels");
    const Mat m = mask.getMat();
    if (m.total() != c.labels.size() || m.channels() != 1)
        CV_Error(Error::StsUnmatchedSizes,
                 format("isSuccess: mask has %zu elements (%d channels), the case %zu labels", m.total(),
                        m.channels(), c.labels.size()));
    Mat accepted;
    compare(m.reshape(1, 1), 0, accepted, CMP_NE);

    // Integer counts keep the 75% / 50% boundaries exact.
    int inliers = 0, acceptedInliers = 0, outside = 0, acceptedOutside = 0;
    for (size_t i = 0; i < c.labels.size(); i++) {
        if (c.labels[i] == LABEL_OUTLIER) continue;
        const bool a = accepted.at<uchar>((int)i) != 0;
        inliers++;
        acceptedInliers += a;
        if (c.labels[i] == LABEL_INLIER) {
            outside++;
            acceptedOutside += a;
        }
    }
    return 4 * acceptedInliers >= 3 * inliers && 2 * acceptedOutside >= outside;
}

std::string methodName(int method) {
    CV_Assert(method >= 0 && method < METHOD_COUNT);
    return kNames[method];
}

int methodFromName(const std::string& name) {
    for (int m = 0; m < METHOD_COUNT; m++)
        if (name == kNames[m]) return m;
    return -1;
}

TwoViewCase usableSubset(const TwoViewCase& c, double ratioThreshold) {
    TwoViewCase u = c;
    u.keypoints1.clear();
    u.keypoints2.clear();
    u.ratios.clear();
    u.labels.clear();
    for (size_t i = 0; i < c.ratios.size(); i++) {
        if (!(c.ratios[i] <= ratioThreshold)) continue;
        u.keypoints1.push_back(c.keypoints1[i]);
        u.keypoints2.push_back(c.keypoints2[i]);
        u.ratios.push_back(c.ratios[i]);
        if (!c.labels.empty()) u.labels.push_back(c.labels[i]);
    }
    return u;
}

void methodInput(const TwoViewCase& c, double ratioThreshold, bool sortByRatio, std::vector<int>& index,
                 std::vector<Point2f>& points1, std::vector<Point2f>& points2) {
    index.clear();
    for (int i = 0; i < (int)c.ratios.size(); i++)
        if (c.ratios[i] <= ratioThreshold) index.push_back(i);
    // PROSAC draws from progressively larger sets of the top-ranked correspondences.
    if (sortByRatio)
        std::stable_sort(index.begin(), index.end(),
                         [&c](int a, int b) { return c.ratios[a] < c.ratios[b]; });
    points1.clear();
    points2.clear();
    for (int i : index) {
        points1.push_back(c.keypoints1[i].pt);
        points2.push_back(c.keypoints2[i].pt);
    }
}

namespace {
volatile uchar flushSum;  // the writes' sum, kept where the compiler must make them
}  // namespace

void flushCaches() {
    static std::vector<uchar> buffer(64u << 20);
    uchar sum = 0;
    for (size_t i = 0; i < buffer.size(); i += 64) sum = (uchar)(sum + ++buffer[i]);
    flushSum = sum;
}

MethodRun runMethod(const TwoViewCase& c, int method, double threshold, int maxIters, int seed,
                    double ratioThreshold, int priorDetector) {
    CV_Assert(method >= 0 && method < METHOD_COUNT);
    const int n = (int)c.ratios.size();
    MethodRun run;
    run.mask = Mat::zeros(n, 1, CV_8U);
    TickMeter tm;
    if (method == METHOD_BEEM) {
        BEEMParams params;
        params.threshold = threshold;
        params.maxIterations = maxIters;
        params.randomSeed = seed;
        params.ratioThreshold = ratioThreshold;
        params.detector = priorDetector;
        BEEMReport report;
        Mat mask;
        // BEEM's input made just before the call, as the other methods' points are by methodInput
        // (so that after a cache flush every method finds its own input in the caches, as a caller
        // who has just built it; with the case's own vectors BEEM alone read them cold).
        const std::vector<KeyPoint> keypoints1 = c.keypoints1, keypoints2 = c.keypoints2;
        const std::vector<float> ratios = c.ratios;
        tm.start();
        run.F = findFundamentalMatBEEM(keypoints1, keypoints2, ratios, mask, params, report);
        tm.stop();
        mask.copyTo(run.mask);
        run.iterations = report.iterations;
        run.estimatedInlierRate = report.estimatedInlierRate;
        run.stopReason = report.stopReason;
        run.milliseconds = tm.getTimeMilli();
        return run;
    }
    std::vector<int> index;
    std::vector<Point2f> p1, p2;
    methodInput(c, ratioThreshold, method == METHOD_USAC_PROSAC, index, p1, p2);
    const int minimum = method == METHOD_FM_LMEDS || method == METHOD_FM_RANSAC ? 8 : 7;
    if ((int)p1.size() < minimum) return run;
    theRNG().state = (uint64)(int64)seed ? (uint64)(int64)seed : 0xffffffffu;
    Mat mask;
    tm.start();
    try {
        run.F = findFundamentalMat(p1, p2, kFlags[method], threshold, 0.99, maxIters, mask);
    } catch (const cv::Exception&) {
        run.F.release();  // some flags throw on degenerate input instead of returning nothing
    }
    tm.stop();
    run.milliseconds = tm.getTimeMilli();
    if (run.F.rows > 3) run.F = run.F.rowRange(0, 3).clone();  // several 7-point solutions: keep the first
    if (run.F.empty()) return run;
    if (method == METHOD_FM_LMEDS) {
        // LMedS ignores the threshold; see runMethod's documentation.
        const Matx33d F(run.F);
        for (int i : index) {
            const double d = sampsonDistance(F, Point2d(c.keypoints1[i].pt), Point2d(c.keypoints2[i].pt));
            run.mask.at<uchar>(i) = d <= threshold ? 1 : 0;
        }
    } else if (!mask.empty()) {
        for (size_t j = 0; j < index.size(); j++)
            run.mask.at<uchar>(index[j]) = mask.at<uchar>((int)j) ? 1 : 0;
    }
    return run;
}

CaseScore scoreRun(const TwoViewCase& c, const MethodRun& run) {
    CV_Assert(!c.labels.empty() && c.labels.size() == c.ratios.size());
    // A run without a model may come without a mask; one with a model has one entry per correspondence.
    CV_Assert(run.mask.empty() ? run.F.empty() : run.mask.total() == c.labels.size());
    CaseScore s;
    const Mat mask = run.mask;
    if (!run.F.empty()) s.accepted = countNonZero(mask);
    int labelledInliers = 0;
    std::vector<double> errors;
    for (size_t i = 0; i < c.labels.size(); i++) {
        if (c.labels[i] == LABEL_OUTLIER) continue;
        labelledInliers++;
        const bool found = !run.F.empty() && mask.at<uchar>((int)i) != 0;
        s.inliersFound += found;
        s.nonDegenerateFound += found && c.labels[i] == LABEL_INLIER;
        if (!run.F.empty())
            errors.push_back(
                sampsonDistance(Matx33d(run.F), Point2d(c.keypoints1[i].pt), Point2d(c.keypoints2[i].pt)));
    }
    // isSuccess holds trivially without labelled inliers, where any F is wrong.
    s.success = labelledInliers == 0 ? run.F.empty() : !run.F.empty() && isSuccess(c, mask);
    s.medianInlierError =
        run.F.empty() || errors.empty() ? std::numeric_limits<double>::infinity() : median(errors);
    return s;
}

void EvaluationTable::addInlierRateError(const std::string& sceneSet, double absoluteError) {
    if (!cells_.count(sceneSet)) {
        order_.push_back(sceneSet);
        cells_[sceneSet];
    }
    rateErrors_[sceneSet].push_back(absoluteError);
}

double EvaluationTable::meanInlierRateError(const std::string& sceneSet) const {
    const auto it = rateErrors_.find(sceneSet);
    if (it == rateErrors_.end() || it->second.empty()) return -1;
    double sum = 0;
    for (double e : it->second) sum += e;
    return sum / it->second.size();
}

void EvaluationTable::add(const std::string& sceneSet, int method, const CaseScore& score,
                          double milliseconds) {
    if (!cells_.count(sceneSet)) order_.push_back(sceneSet);
    Cell& cell = cells_[sceneSet][method];
    cell.runs++;
    cell.successes += score.success;
    cell.accepted += score.accepted;
    cell.inliers += score.inliersFound;
    cell.nonDegenerate += score.nonDegenerateFound;
    cell.errors.push_back(score.medianInlierError);
    cell.times.push_back(milliseconds);
}

double EvaluationTable::successRate(const std::string& sceneSet, int method) const {
    auto s = cells_.find(sceneSet);
    if (s == cells_.end()) return -1;
    auto m = s->second.find(method);
    if (m == s->second.end() || m->second.runs == 0) return -1;
    return (double)m->second.successes / m->second.runs;
}

double EvaluationTable::medianMilliseconds(const std::string& sceneSet, int method) const {
    auto s = cells_.find(sceneSet);
    if (s == cells_.end() || !s->second.count(method)) return std::numeric_limits<double>::quiet_NaN();
    return median(s->second.at(method).times);
}

std::vector<std::string> EvaluationTable::sceneSets() const { return order_; }

void EvaluationTable::print(std::ostream& out) const {
    // The caller's stream keeps its own number format.
    const std::ios_base::fmtflags flags = out.flags();
    const std::streamsize precision = out.precision();
    out << "| scene set | method | runs | success | accepted | inliers | non-deg. inliers | median inlier "
           "err (px) "
           "| median ms | mean abs alpha-hat err |\n"
        << "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
    for (const std::string& set : order_)
        for (const auto& entry : cells_.at(set)) {
            const Cell& c = entry.second;
            out << "| " << set << " | " << methodName(entry.first) << " | " << c.runs << " | " << std::fixed
                << std::setprecision(0) << 100.0 * c.successes / c.runs << "% | " << std::setprecision(1)
                << c.accepted / c.runs << " | " << c.inliers / c.runs << " | " << c.nonDegenerate / c.runs
                << " | " << std::setprecision(2) << median(c.errors) << " | " << std::setprecision(3)
                << median(c.times) << " | ";
            const double rateError = entry.first == METHOD_BEEM ? meanInlierRateError(set) : -1;
            if (rateError >= 0)
                out << rateError;
            else
                out << "-";
            out << " |\n";
        }
    out.flags(flags);
    out.precision(precision);
}

}  // namespace beem
}  // namespace cv
