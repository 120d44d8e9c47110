// This file is part of the beem module. See README.md at the top of the repository.
//
// libFuzzer target over the public API: cv::findFundamentalMatBEEM with arbitrary keypoints, ratios
// (every layout and type an InputArray can carry) and BEEMParams, through all three overloads.
// Each input either throws a cv::Exception raised by the estimator's own checks (its message names
// findFundamentalMatBEEM) or returns a result that keeps the API's promises; anything else (a
// crash, a sanitizer finding, another exception, a broken promise) is a finding. See
// modules/beem/doc/bad-input.md and scripts/fuzz.sh.
#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <opencv2/beem.hpp>
#include <string>
#include <vector>

namespace {

[[noreturn]] void broken(const char* what) {
    std::fprintf(stderr, "fuzz_find_fundamental_beem: %s\n", what);
    std::abort();
}

// A float: mostly in [lo, hi], sometimes one of the values that break code (NaN, infinities,
// huge, tiny, negative zero), sometimes any bit pattern.
float value(FuzzedDataProvider& in, float lo, float hi) {
    switch (in.ConsumeIntegralInRange<int>(0, 15)) {
        case 0: {
            static const float special[] = {std::numeric_limits<float>::quiet_NaN(),
                                            std::numeric_limits<float>::infinity(),
                                            -std::numeric_limits<float>::infinity(),
                                            std::numeric_limits<float>::max(),
                                            -std::numeric_limits<float>::max(),
                                            std::numeric_limits<float>::denorm_min(),
                                            -0.0f,
                                            -1.0f,
                                            0.0f,
                                            1.0f,
                                            1e30f,
                                            -1e30f};
            return special[in.ConsumeIntegralInRange<size_t>(0, sizeof(special) / sizeof(special[0]) - 1)];
        }
        case 1: {
            const uint32_t bits = in.ConsumeIntegral<uint32_t>();
            float f;
            std::memcpy(&f, &bits, sizeof f);
            return f;
        }
        default:
            return in.ConsumeFloatingPointInRange<float>(lo, hi);
    }
}

double paramValue(FuzzedDataProvider& in, double defaultValue, double lo, double hi) {
    if (in.ConsumeBool()) return defaultValue;
    return value(in, (float)lo, (float)hi);
}

int intParam(FuzzedDataProvider& in, int defaultValue, int lo, int hi) {
    if (in.ConsumeBool()) return defaultValue;
    return in.ConsumeIntegralInRange<int>(lo, hi);
}

// Correspondences: each one either a match on a rectified pair (the same row, a disparity, the
// same size and angle, so that the search has a true F to find), a random pair, or arbitrary
// values; sometimes a copy of an earlier one.
void makeKeypoints(FuzzedDataProvider& in, int n, std::vector<cv::KeyPoint>& k1,
                   std::vector<cv::KeyPoint>& k2) {
    for (int i = 0; i < n && in.remaining_bytes() > 0; i++) {
        cv::KeyPoint a, b;
        const int kind = in.ConsumeIntegralInRange<int>(0, 7);
        if (kind == 7 && !k1.empty()) {
            const size_t j = in.ConsumeIntegralInRange<size_t>(0, k1.size() - 1);
            a = k1[j];
            b = k2[j];
        } else if (kind <= 3) {
            a.pt = cv::Point2f(in.ConsumeFloatingPointInRange<float>(0, 640),
                               in.ConsumeFloatingPointInRange<float>(0, 480));
            a.size = in.ConsumeFloatingPointInRange<float>(1, 20);
            a.angle = in.ConsumeFloatingPointInRange<float>(0, 360);
            b = a;
            b.pt.x -= in.ConsumeFloatingPointInRange<float>(0, 64);
        } else if (kind <= 5) {
            a.pt = cv::Point2f(in.ConsumeFloatingPointInRange<float>(0, 640),
                               in.ConsumeFloatingPointInRange<float>(0, 480));
            b.pt = cv::Point2f(in.ConsumeFloatingPointInRange<float>(0, 640),
                               in.ConsumeFloatingPointInRange<float>(0, 480));
            a.size = in.ConsumeFloatingPointInRange<float>(1, 20);
            b.size = in.ConsumeFloatingPointInRange<float>(1, 20);
            a.angle = in.ConsumeFloatingPointInRange<float>(0, 360);
            b.angle = in.ConsumeFloatingPointInRange<float>(0, 360);
        } else {
            a = cv::KeyPoint(value(in, -1000, 1000), value(in, -1000, 1000), value(in, 0, 50),
                             value(in, -1, 360));
            b = cv::KeyPoint(value(in, -1000, 1000), value(in, -1000, 1000), value(in, 0, 50),
                             value(in, -1, 360));
        }
        k1.push_back(a);
        k2.push_back(b);
    }
}

// The ratios in one of the layouts an InputArray can carry.
cv::Mat makeRatios(FuzzedDataProvider& in, size_t n, std::vector<float>& asFloat,
                   std::vector<double>& asDouble, int& layout) {
    std::vector<double> r(n);
    for (size_t i = 0; i < n; i++)
        r[i] = in.ConsumeIntegralInRange<int>(0, 31) == 0 ? (double)value(in, -1, 2)
                                                          : in.ConsumeFloatingPointInRange<double>(0, 1);
    layout = in.ConsumeIntegralInRange<int>(0, 7);
    if (n == 0 && layout >= 2) layout = 0;
    const int depth = in.ConsumeBool() ? CV_32F : CV_64F;
    cv::Mat m(1, (int)n, CV_64F, r.data());
    cv::Mat out;
    switch (layout) {
        case 0:
            asFloat.assign(r.begin(), r.end());
            break;
        case 1:
            asDouble = r;
            break;
        case 2:  // one row or one column
            m.convertTo(out, depth);
            if (in.ConsumeBool()) out = out.t();
            break;
        case 3: {  // a column of a wider matrix: not continuous
            cv::Mat wide((int)n, 3, depth, cv::Scalar::all(0.5));
            out = wide.col(1);
            cv::Mat(m.t()).convertTo(out, depth);  // in place: the same size and type
            break;
        }
        case 4: {  // 2-D with the right number of values
            m.convertTo(out, depth);
            if (n % 2 == 0 && n > 0) out = out.reshape(1, 2);
            break;
        }
        case 5:  // another type
            m.convertTo(out, in.PickValueInArray({CV_8U, CV_16S, CV_32S, CV_16F}));
            break;
        case 6:  // several channels
            if (n % 2 == 0 && n > 0) {
                m.convertTo(out, depth);
                out = out.reshape(2, 1);
            } else {
                m.convertTo(out, depth);
            }
            break;
        default: {  // the wrong length
            const int wrong = std::max(0, (int)n + in.ConsumeIntegralInRange<int>(-2, 2));
            out = cv::Mat(1, wrong, depth, cv::Scalar::all(0.5));
            break;
        }
    }
    return out;
}

void checkResult(const cv::Mat& F, const cv::Mat& mask, bool maskWanted, size_t n,
                 const cv::BEEMReport* report) {
    if (!F.empty()) {
        if (F.rows != 3 || F.cols != 3 || F.type() != CV_64F) broken("F is not 3x3 CV_64F");
        if (!cv::checkRange(F)) broken("F has a non-finite entry");
        if (cv::norm(F) == 0) broken("F is zero");
    }
    if (maskWanted) {
        if (n > 0 && (mask.rows != (int)n || mask.cols != 1 || mask.type() != CV_8U))
            broken("mask is not Nx1 CV_8U");
        const int inliers = n > 0 ? cv::countNonZero(mask) : 0;
        if (F.empty() && inliers != 0) broken("an empty F with inliers in the mask");
        if (!F.empty() && inliers < 8) broken("F with fewer than 8 inliers");
        if (report && report->inliers != inliers) broken("report.inliers differs from the mask");
    }
    if (report) {
        if (report->modelFound == F.empty()) broken("report.modelFound differs from the result");
        if (report->iterations < 0 || report->usedCorrespondences < 0 || report->usedCorrespondences > (int)n)
            broken("report counts out of range");
        if (!(report->modelQuality >= 0 && report->modelQuality <= 1))
            broken("report.modelQuality outside [0, 1]");
        if (report->stopReason == cv::BEEMReport::STOP_UNRELATED && (!F.empty() || report->iterations != 0))
            broken("STOP_UNRELATED with a model or with samples drawn");
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    FuzzedDataProvider in(data, size);
    cv::BEEMParams p;
    const int overload = in.ConsumeIntegralInRange<int>(0, 2);
    p.threshold = paramValue(in, p.threshold, 0, 10);
    p.confidence = paramValue(in, p.confidence, 0, 1);
    // Bounded so that one input stays well under the fuzzer's time limit on hopeless input.
    p.maxIterations = intParam(in, p.maxIterations, -2, 20000);
    p.randomSeed =
        intParam(in, p.randomSeed, std::numeric_limits<int>::min(), std::numeric_limits<int>::max());
    p.ratioThreshold = paramValue(in, p.ratioThreshold, 0, 1);
    p.pointOffset = paramValue(in, p.pointOffset, 0, 10);
    p.maxInnerSample = intParam(in, p.maxInnerSample, -2, 100);
    p.maxNoImprovement = intParam(in, p.maxNoImprovement, -2, 100);
    p.outlierSupportLimit = paramValue(in, p.outlierSupportLimit, 0, 1);
    p.cdfPoints = intParam(in, p.cdfPoints, -2, 200000);
    p.minPriorInlierRate = paramValue(in, p.minPriorInlierRate, 0, 1);
    p.adaptPrior = in.ConsumeBool();
    p.refineIterations = intParam(in, p.refineIterations, -2, 200000);
    p.screenLocalHypotheses = in.ConsumeBool();
    p.exploitSetsOnce = in.ConsumeBool();
    p.sweepIfDegenerate = in.ConsumeBool();
    p.exploitationRestartGain = paramValue(in, p.exploitationRestartGain, -1, 2);
    p.inlierRateByLikelihood = in.ConsumeBool();
    p.detector = intParam(in, p.detector, -2, 4);  // the shipped priors of SIFT, ORB, AKAZE, or invalid
    const bool maskWanted = in.ConsumeBool();
    const int n = in.ConsumeIntegralInRange<int>(0, 300);
    const bool otherLength = in.ConsumeIntegralInRange<int>(0, 31) == 0;

    std::vector<cv::KeyPoint> k1, k2;
    makeKeypoints(in, n, k1, k2);
    if (otherLength && !k2.empty()) k2.pop_back();
    std::vector<float> rf;
    std::vector<double> rd;
    int layout = 0;
    const cv::Mat rm = makeRatios(in, k1.size(), rf, rd, layout);
    const cv::_InputArray ratios = layout == 0   ? cv::_InputArray(rf)
                                   : layout == 1 ? cv::_InputArray(rd)
                                                 : cv::_InputArray(rm);

    // Read last, so that the corpus written before these parameters existed decodes as it did (an
    // input that ends before them keeps their defaults).
    if (in.remaining_bytes() > 0) p.unrelatedInlierRate = paramValue(in, p.unrelatedInlierRate, -0.1, 1.1);
    if (in.remaining_bytes() > 0) p.wholeSmallBestFit = in.ConsumeBool();
    if (in.remaining_bytes() > 0) p.planeAndParallax = in.ConsumeBool();
    if (in.remaining_bytes() > 0) p.countLocationsOnce = in.ConsumeBool();
    if (in.remaining_bytes() > 0) p.completeTwoPlanes = in.ConsumeBool();
    if (in.remaining_bytes() > 0) p.exploitUnlikelySupports = in.ConsumeBool();
    if (in.remaining_bytes() > 0) p.skipChanceSupports = in.ConsumeBool();

    cv::Mat F, mask;
    cv::BEEMReport report;
    try {
        cv::_OutputArray maskArg = maskWanted ? cv::_OutputArray(mask) : cv::_OutputArray(cv::noArray());
        if (overload == 0) {
            F = cv::findFundamentalMatBEEM(k1, k2, ratios, maskArg, p, report);
        } else if (overload == 1) {
            F = cv::findFundamentalMatBEEM(k1, k2, ratios, maskArg, p);
        } else {
            F = cv::findFundamentalMatBEEM(k1, k2, ratios, p.threshold, p.confidence, p.maxIterations,
                                           maskArg);
        }
    } catch (const cv::Exception& e) {
        // Bad input is refused by the estimator's checks, which name it; an exception from deeper
        // down (an OpenCV call or an assertion on the way) is a finding.
        if (e.msg.find("findFundamentalMatBEEM") == std::string::npos) {
            std::fprintf(stderr, "%s\n", e.what());
            broken("a cv::Exception that is not one of the input checks");
        }
        return 0;
    }
    checkResult(F, mask, maskWanted, k1.size(), overload == 0 ? &report : nullptr);
    return 0;
}
