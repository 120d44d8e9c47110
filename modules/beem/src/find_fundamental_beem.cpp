// This file is part of the beem module. See README.md at the top of the repository.
#include <cstring>

#include "beem_search.hpp"
#include "call_workspace.hpp"
#include "final_refinement.hpp"
#include "precomp.hpp"
#include "sift_correspondences.hpp"

namespace cv {

BEEMParams::BEEMParams()
    : threshold(1.5),
      confidence(0.99),
      maxIterations(10000),
      randomSeed(0),
      ratioThreshold(0.8),
      pointOffset(2.625),
      maxInnerSample(14),
      maxNoImprovement(10),
      outlierSupportLimit(0.035),
      cdfPoints(20),
      minPriorInlierRate(0.05),
      unrelatedInlierRate(0.05),
      adaptPrior(true),
      inlierRateByLikelihood(true),
      refineIterations(5),
      screenLocalHypotheses(true),
      exploitSetsOnce(true),
      sweepIfDegenerate(true),
      exploitationRestartGain(0.01),
      exploitationSettledSamples(2),
      qualityFromGlobalSamples(true),
      wholeSmallBestFit(true),
      planeAndParallax(true),
      completeTwoPlanes(true),
      exploitUnlikelySupports(true),
      skipChanceSupports(true),
      globalSamplesInSweep(true),
      countLocationsOnce(true),
      detector(beem::DETECTOR_SIFT) {}

Ptr<beem::RatioPrior> BEEMParams::usedRatioPrior() const {
    return ratioPrior ? ratioPrior : beem::RatioPrior::createDefault(detector);
}

Ptr<beem::OutlierSupportDistribution> BEEMParams::usedOutlierSupport() const {
    return outlierSupport ? outlierSupport : beem::OutlierSupportDistribution::createDefault(detector);
}

BEEMReport::BEEMReport()
    : sampleKind(SAMPLE_2SIFT),
      iterations(0),
      globalExplorations(0),
      localExplorations(0),
      exploitations(0),
      sprtRejections(0),
      chanceSupports(0),
      estimatedInlierRate(0),
      priorScale(1),
      priorFitResidual(0),
      usedCorrespondences(0),
      bestSupport(0),
      inliers(0),
      modelQuality(0),
      stopReason(STOP_NONE),
      modelFound(false),
      planarFraction(0),
      supportSpread(1),
      degenerateSupport(false),
      priorTime(0),
      pointsTime(0),
      searchTime(0),
      refineTime(0),
      duplicates(0),
      sameLocation(0) {}

namespace {

const size_t kMinimumInliers = 8;

void checkParams(const BEEMParams& p) {
    if (!(p.threshold > 0) || !std::isfinite(p.threshold))
        CV_Error_(Error::StsOutOfRange, ("findFundamentalMatBEEM: threshold = %g must be > 0", p.threshold));
    if (!(p.confidence > 0 && p.confidence < 1))
        CV_Error_(Error::StsOutOfRange,
                  ("findFundamentalMatBEEM: confidence = %g must be in (0, 1)", p.confidence));
    if (p.maxIterations < 1)
        CV_Error_(Error::StsOutOfRange,
                  ("findFundamentalMatBEEM: maxIterations = %d must be >= 1", p.maxIterations));
    if (!(p.ratioThreshold > 0 && p.ratioThreshold <= 1))
        CV_Error_(Error::StsOutOfRange,
                  ("findFundamentalMatBEEM: ratioThreshold = %g must be in (0, 1]", p.ratioThreshold));
    if (!(p.pointOffset > 0) || !std::isfinite(p.pointOffset))
        CV_Error_(Error::StsOutOfRange,
                  ("findFundamentalMatBEEM: pointOffset = %g must be > 0", p.pointOffset));
    if (p.maxInnerSample < 8)
        CV_Error_(Error::StsOutOfRange,
                  ("findFundamentalMatBEEM: maxInnerSample = %d must be >= 8", p.maxInnerSample));
    if (p.maxNoImprovement < 1)
        CV_Error_(Error::StsOutOfRange,
                  ("findFundamentalMatBEEM: maxNoImprovement = %d must be >= 1", p.maxNoImprovement));
    if (!(p.outlierSupportLimit > 0 && p.outlierSupportLimit <= 1))
        CV_Error_(Error::StsOutOfRange, ("findFundamentalMatBEEM: outlierSupportLimit = %g must be in (0, 1]",
                                         p.outlierSupportLimit));
    if (p.cdfPoints < 1 || p.cdfPoints > 10000)
        CV_Error_(Error::StsOutOfRange,
                  ("findFundamentalMatBEEM: cdfPoints = %d must be in [1, 10000]", p.cdfPoints));
    if (!(p.minPriorInlierRate >= 0 && p.minPriorInlierRate < 1))
        CV_Error_(Error::StsOutOfRange, ("findFundamentalMatBEEM: minPriorInlierRate = %g must be in [0, 1)",
                                         p.minPriorInlierRate));
    if (!(p.unrelatedInlierRate >= 0 && p.unrelatedInlierRate < 1))
        CV_Error_(Error::StsOutOfRange, ("findFundamentalMatBEEM: unrelatedInlierRate = %g must be in [0, 1)",
                                         p.unrelatedInlierRate));
    if (!(p.exploitationRestartGain >= 0 && p.exploitationRestartGain < 1))
        CV_Error_(Error::StsOutOfRange,
                  ("findFundamentalMatBEEM: exploitationRestartGain = %g must be in [0, 1)",
                   p.exploitationRestartGain));
    if (p.exploitationSettledSamples < 0)
        CV_Error_(
            Error::StsOutOfRange,
            ("findFundamentalMatBEEM: exploitationSettledSamples = %d must be >= 0 (0: the paper's rule)",
             p.exploitationSettledSamples));
    if (p.detector < beem::DETECTOR_SIFT || p.detector > beem::DETECTOR_AKAZE)
        CV_Error_(Error::StsOutOfRange,
                  ("findFundamentalMatBEEM: detector = %d must be a beem::PriorDetector (DETECTOR_SIFT = 0, "
                   "DETECTOR_ORB = 1, DETECTOR_AKAZE = 2)",
                   p.detector));
    if (p.refineIterations < 0 || p.refineIterations > 1000)
        CV_Error_(Error::StsOutOfRange,
                  ("findFundamentalMatBEEM: refineIterations = %d must be in [0, 1000]", p.refineIterations));
}

void checkKeypoints(const std::vector<KeyPoint>& k, const char* name) {
    for (size_t i = 0; i < k.size(); i++) {
        const KeyPoint& p = k[i];
        if (!std::isfinite(p.pt.x) || !std::isfinite(p.pt.y))
            CV_Error_(Error::StsBadArg, ("findFundamentalMatBEEM: %s[%d].pt is not finite", name, (int)i));
        if (!std::isfinite(p.angle))
            CV_Error_(Error::StsBadArg, ("findFundamentalMatBEEM: %s[%d].angle is not finite", name, (int)i));
        if (!(p.size >= 0) || !std::isfinite(p.size))
            CV_Error_(Error::StsBadArg, ("findFundamentalMatBEEM: %s[%d].size = %g must be finite and >= 0",
                                         name, (int)i, (double)p.size));
    }
}

// The mix of firstOfEqual's keys: each 64-bit word multiplied by its own odd constant and the
// products combined (independent multiplies; FNV-1a's chain of eight dependent ones was a sixth of
// the call's own time outside the estimate), then mixed once more.
uint64 mixWords(const uint64* w, int count) {
    static const uint64 kOdd[4] = {0x9e3779b97f4a7c15ull, 0xc2b2ae3d27d4eb4full, 0x165667b19e3779f9ull,
                                   0xd6e8feb86659fd93ull};
    uint64 h = 0;
    for (int k = 0; k < count; k++) h ^= w[k] * kOdd[k];
    h ^= h >> 32;
    return h * 0x9e3779b97f4a7c15ull;
}

// For each of @p n items the first one equal to it (@p same), by @p key (a hash of the item):
// itself, unless an earlier one is equal.
template <typename Key, typename Same>
std::vector<int> firstOfEqual(size_t n, const Key& key, const Same& same) {
    // An open-addressing table of the first ones seen so far, by key (O(n); the sort it replaces
    // was 8% of a call on aloe at 1/2 scale). Items come in index order, so the first one stays.
    // A slot holds the key's high half and its index together, in 8 bytes: one cache miss a
    // lookup, not two, and half the fresh memory of a table of 64-bit keys (same() decides).
    struct Slot {
        uint32_t key;
        int index;
    };
    size_t size = 16;
    while (size < 2 * n) size *= 2;
    std::vector<Slot> slot(size, Slot{0, -1});
    std::vector<int> first(n);
    for (size_t i = 0; i < n; i++) {
        const uint64 h = key(i);
        size_t s = (size_t)(h ^ (h >> 29)) & (size - 1);
        first[i] = (int)i;
        for (; slot[s].index >= 0; s = (s + 1) & (size - 1))
            if (slot[s].key == (uint32_t)(h >> 32) && same(i, (size_t)slot[s].index)) {
                first[i] = slot[s].index;
                break;
            }
        if (slot[s].index < 0) slot[s] = Slot{(uint32_t)(h >> 32), (int)i};
    }
    return first;
}

// For each correspondence the first one with the same keypoints in both images (location, size and
// angle): itself, unless it is a copy. Copies would count a match more than once in every support
// and make chance models look significant. A copy shares its locations: only the earlier members of
// its group in @p atLocation (firstAtLocation) are compared, so that the one table of firstOfEqual
// serves both (a second one for the copies was 4% of a call at |C| = 2500).
std::vector<int> firstOfCopies(const std::vector<KeyPoint>& k1, const std::vector<KeyPoint>& k2,
                               const std::vector<int>& atLocation) {
    const size_t n = atLocation.size();
    std::vector<int> first(n), previous(n, -1), last(n, -1);  // each group's members, latest first
    for (size_t i = 0; i < n; i++) {
        const int g = atLocation[i];
        first[i] = (int)i;
        for (int j = last[g]; j >= 0; j = previous[j])
            if (k1[i].size == k1[j].size && k2[i].size == k2[j].size && k1[i].angle == k1[j].angle &&
                k2[i].angle == k2[j].angle) {
                first[i] = first[j];
                break;
            }
        previous[i] = last[g];
        last[g] = (int)i;
    }
    return first;
}

// For each correspondence the first one at the same two locations (whatever their sizes and angles).
std::vector<int> firstAtLocation(const std::vector<KeyPoint>& k1, const std::vector<KeyPoint>& k2) {
    const auto key = [&](size_t i) {
        const float v[4] = {k1[i].pt.x + 0.f, k1[i].pt.y + 0.f, k2[i].pt.x + 0.f, k2[i].pt.y + 0.f};
        uint64 w[2];
        std::memcpy(w, v, sizeof w);
        return mixWords(w, 2);
    };
    const auto same = [&](size_t i, size_t j) { return k1[i].pt == k1[j].pt && k2[i].pt == k2[j].pt; };
    return firstOfEqual(k1.size(), key, same);
}

std::vector<int> firstAtLocation(const std::vector<Point2d>& p1, const std::vector<Point2d>& p2) {
    const auto key = [&](size_t i) {
        const double v[4] = {p1[i].x + 0.0, p1[i].y + 0.0, p2[i].x + 0.0, p2[i].y + 0.0};
        uint64 w[4];
        std::memcpy(w, v, sizeof w);
        return mixWords(w, 4);
    };
    const auto same = [&](size_t i, size_t j) { return p1[i] == p1[j] && p2[i] == p2[j]; };
    return firstOfEqual(p1.size(), key, same);
}

// The correspondence that stands for each one (BEEMParams::countLocationsOnce): of those that are
// not copies (@p first, firstOfCopies) at its two locations (@p atLocation, firstAtLocation), the one
// of smallest ratio, the first of them on a tie (or without @p ratios), so that a location whose
// first correspondence fails the ratio test and another passes it is still used.
std::vector<int> locationStandIns(const std::vector<int>& first, const std::vector<int>& atLocation,
                                  const std::vector<float>& ratios) {
    const size_t n = first.size();
    std::vector<int> best(n, -1);  // by the location's first correspondence
    for (size_t i = 0; i < n; i++) {
        if (first[i] != (int)i) continue;
        int& b = best[atLocation[i]];
        if (b < 0 || (!ratios.empty() && ratios[i] < ratios[b])) b = (int)i;
    }
    std::vector<int> standIn(n);
    for (size_t i = 0; i < n; i++) standIn[i] = best[atLocation[i]];
    return standIn;
}

std::vector<float> readRatios(InputArray ratios, size_t n) {
    if (ratios.empty() && n == 0) return {};
    Mat r = ratios.getMat();
    if (!r.isContinuous()) r = r.clone();  // a column of a larger matrix
    if (r.channels() != 1 || (r.depth() != CV_32F && r.depth() != CV_64F))
        CV_Error(Error::StsUnsupportedFormat,
                 "findFundamentalMatBEEM: ratios must be single-channel CV_32F or CV_64F");
    if (r.total() != n || (r.rows != 1 && r.cols != 1))
        CV_Error_(Error::StsUnmatchedSizes,
                  ("findFundamentalMatBEEM: ratios must be a vector of %d values (one per "
                   "correspondence), got %dx%d",
                   (int)n, r.rows, r.cols));
    // Read in place and checked before any narrowing, so that a CV_64F value just outside [0, 1]
    // is not rounded into it (the CV_64F copy this replaces cost 0.3% of a call's instructions at
    // N = 300-1000).
    std::vector<float> v(n);
    const auto take = [&](size_t i, double value) {
        if (!(value >= 0 && value <= 1))
            CV_Error_(Error::StsOutOfRange,
                      ("findFundamentalMatBEEM: ratios[%d] = %g is outside [0, 1] (or NaN)", (int)i, value));
        v[i] = (float)value;
    };
    if (r.depth() == CV_32F)
        for (size_t i = 0; i < n; i++) take(i, r.ptr<float>()[i]);
    else
        for (size_t i = 0; i < n; i++) take(i, r.ptr<double>()[i]);
    return v;
}

// The mask over all N, where every correspondence gets the value of the one that stands for it
// (@p standIn: itself, or one that stands for itself; a copy's original, or with countLocationsOnce
// its location's match); returns its non-zero entries (BEEMReport::inliers).
int writeMask(OutputArray mask, const std::vector<int>& standIn, const std::vector<int>& usedIndex,
              const std::vector<int>& inliers) {
    const int n = (int)standIn.size();
    std::vector<uchar> in(n, 0);
    for (int i : inliers) in[usedIndex[i]] = 1;
    int count = 0;
    for (int i = 0; i < n; i++) count += in[i] = in[standIn[i]];
    if (!mask.needed()) return count;
    // Written straight into a Mat or vector that is one block: Mat::copyTo's general path is
    // OpenCV code that every call read cold (beem_ab_timing: 1-3% of a call at N = 300, 70%
    // inliers). A UMat, or a view into a larger Mat, goes through copyTo.
    if (mask.isMat() || mask.isVector()) {
        mask.create(n, 1, CV_8U);
        Mat m = mask.getMat();
        if (m.isContinuous()) {
            std::copy(in.begin(), in.end(), m.ptr<uchar>());
            return count;
        }
    }
    Mat(n, 1, CV_8U, in.data()).copyTo(mask);
    return count;
}

}  // namespace

namespace {

// A keypoint without orientation (OpenCV's angle -1) or size has no SIFT points.
bool hasSiftPoints(const KeyPoint& k) { return k.angle >= 0 && k.size > 0; }

// A point correspondence in the scorer's form: the three extra points are the centre (l = 0) and
// share its threshold, so that the four-point test is the centre test.
beem::detail::SiftCorrespondence makePointCorrespondence(const Point2d& p1, const Point2d& p2,
                                                         double threshold) {
    beem::detail::SiftCorrespondence c;
    c.v1.x = p1.x;
    c.v1.y = p1.y;
    c.v2.x = p2.x;
    c.v2.y = p2.y;
    c.offThreshold2 = threshold * threshold;
    return c;
}

// The used correspondences (ratio <= ratioThreshold; all of them without ratios), in an order drawn
// from the seed, so that the search's sequential test can read C front to back as a random sample
// (input order is often spatial: detectors emit keypoints by position). Copies (first[i] != i) are
// left out of everything, the prior fit too (@p fitRatios): the result is that of the input without
// them. The other correspondences that another one stands for (@p standIn: with countLocationsOnce,
// those at the locations of another) are left out of C but not of the fit. The mask gives each of
// them the value of the one that stands for it.
std::vector<int> usedCorrespondences(const std::vector<float>& ratios, bool haveRatios,
                                     const std::vector<int>& first, const std::vector<int>& standIn,
                                     const BEEMParams& params, std::vector<float>& fitRatios,
                                     BEEMReport& report) {
    std::vector<int> usedIndex;
    usedIndex.reserve(first.size());
    fitRatios.clear();
    if (haveRatios) fitRatios.reserve(first.size());
    for (size_t i = 0; i < first.size(); i++) {
        if (first[i] != (int)i) {
            report.duplicates++;
            continue;
        }
        // Location twins are matches of their own (each orientation's descriptor matched): the prior's
        // densities were learned from SIFT's matches with them, so the fit reads them too.
        if (haveRatios) fitRatios.push_back(ratios[i]);
        if (standIn[i] != (int)i) {
            report.sameLocation++;
            continue;
        }
        if (!haveRatios || ratios[i] <= params.ratioThreshold) usedIndex.push_back((int)i);
    }
    RNG orderRng((uint64)(int64)params.randomSeed ^ 0x9e3779b97f4a7c15ULL);
    for (size_t j = 0; j + 1 < usedIndex.size(); j++)
        std::swap(usedIndex[j], usedIndex[j + orderRng.uniform(0, (int)(usedIndex.size() - j))]);
    return usedIndex;
}

// Milliseconds since the last call, for the stage times of the report.
struct Lap {
    int64 tick = getTickCount();
    double operator()() {
        const int64 now = getTickCount();
        const double ms = 1000.0 * (double)(now - tick) / getTickFrequency();
        tick = now;
        return ms;
    }
};

/** The prior, the search and the final refit on C (@p corr, @p usedIndex into the input of @p n
    correspondences). Without @p havePrior (no ratios), every P_in is equal. */
Mat estimate(const std::vector<beem::detail::SiftCorrespondence>& corr, const std::vector<int>& usedIndex,
             const std::vector<int>& standIn, const std::vector<float>& ratios,
             const std::vector<float>& fitRatios, bool havePrior, bool pointSamples, const BEEMParams& params,
             Lap& lap, OutputArray mask, BEEMReport& report) {
    report.sampleKind = pointSamples ? BEEMReport::SAMPLE_POINTS : BEEMReport::SAMPLE_2SIFT;
    report.usedCorrespondences = (int)corr.size();
    const Ptr<beem::RatioPrior> prior = params.usedRatioPrior();
    // The learned P_om is of chance supports of 2-SIFT hypotheses; point samples use the paper's
    // limit alone (a distribution without samples).
    const Ptr<beem::OutlierSupportDistribution> pom =
        pointSamples ? makePtr<beem::OutlierSupportDistribution>(std::vector<float>())
                     : params.usedOutlierSupport();

    beem::InlierRateFit fit;
    if (havePrior) {
        fit = params.inlierRateByLikelihood ? prior->fitInlierRateEM(fitRatios, params.ratioThreshold,
                                                                     params.cdfPoints, params.adaptPrior)
                                            : prior->fitInlierRate(fitRatios, params.ratioThreshold,
                                                                   params.cdfPoints, params.adaptPrior);
        report.estimatedInlierRate = fit.alpha;
        report.priorScale = fit.scale;
        report.priorFitResidual = fit.residual;
    } else {
        report.estimatedInlierRate = -1;
    }

    std::vector<int> inliers;
    Mat F;
    // Fewer than the eight-point minimum cannot give a model (one needs 8 inliers): no search.
    // Nor when the prior says that the images are unrelated.
    const bool enough = corr.size() >= kMinimumInliers;
    const bool unrelated = enough && havePrior && fit.alpha < params.unrelatedInlierRate;
    if (unrelated) report.stopReason = BEEMReport::STOP_UNRELATED;
    if (enough && !unrelated) {
        std::vector<double> pin;
        if (havePrior) {
            // A collapsed alpha-hat would make every P_in nearly equal to zero and the priors
            // silent; the floor keeps their ordering and relative weights meaningful.
            const double alpha = std::max(fit.alpha, params.minPriorInlierRate);
            std::vector<float> used(corr.size());
            for (size_t j = 0; j < corr.size(); j++) used[j] = ratios[usedIndex[j]];
            pin = prior->inlierProbabilities(used, alpha, fit.scale, params.ratioThreshold);
        } else {
            pin.assign(corr.size(), 0.5);  // no prior: every correspondence equally likely
        }
        report.priorTime = lap();

        beem::detail::BEEMSearch search(corr, pin, params, *pom, pointSamples,
                                        &beem::detail::callWorkspace().scorerStorage);
        const beem::detail::Model best = search.run(report);
        report.searchTime = lap();
        Eigen::Matrix3d Fe;
        beem::detail::CentresFit supportFit;
        // A model confirmed by fewer inliers than the eight-point minimum is not determined by its
        // support; at small |C| the fraction limit of P_om admits such chance models.
        const bool refine = report.modelQuality >= params.confidence && best.support.size() >= 2;
        // The search's fit of S_best's centres, which the refinement would otherwise compute again
        // (below kWellPosedSupport that fit is cheap, and moving the search's moments to S_best can
        // cost more: at N = 300 and 10% inliers with a plane, 0.5% of a call).
        const bool haveSupportFit = refine && best.support.size() >= beem::detail::kWellPosedSupport &&
                                    search.supportFit(best.support, supportFit);
        if (refine &&
            beem::detail::refineFinalModel(corr, best.F, best.support, !report.degenerateSupport,
                                           params.threshold, params.refineIterations, Fe, inliers,
                                           !pointSamples, params.planeAndParallax,
                                           haveSupportFit ? &supportFit : nullptr) &&
            inliers.size() >= kMinimumInliers) {
            F.create(3, 3, CV_64F);
            for (int r = 0; r < 3; r++)
                for (int c = 0; c < 3; c++) F.at<double>(r, c) = Fe(r, c);
            report.modelFound = true;
        } else {
            inliers.clear();
        }
        report.refineTime = lap();
    } else {
        report.priorTime = lap();
    }
    report.inliers = writeMask(mask, standIn, usedIndex, inliers);
    return F;
}

// N points of @p name as doubles: N x 2 or N x 1 / 1 x N 2-channel, CV_32F or CV_64F.
std::vector<Point2d> readPoints(InputArray points, const char* name) {
    if (points.empty()) return {};
    Mat m = points.getMat();
    if (m.depth() != CV_32F && m.depth() != CV_64F)
        CV_Error_(Error::StsUnsupportedFormat,
                  ("findFundamentalMatBEEM: %s must be CV_32F or CV_64F points", name));
    const int count = m.checkVector(2);
    if (count < 0)
        CV_Error_(Error::StsBadSize,
                  ("findFundamentalMatBEEM: %s must be N x 2, N x 1 2-channel or a vector of points, got "
                   "%dx%d with %d channels",
                   name, m.rows, m.cols, m.channels()));
    Mat d;
    m.reshape(2, count).convertTo(d, CV_64FC2);  // continuous, one point per row
    std::vector<Point2d> out(count);
    for (int i = 0; i < count; i++) {
        out[i] = d.at<Point2d>(i);
        if (!std::isfinite(out[i].x) || !std::isfinite(out[i].y))
            CV_Error_(Error::StsBadArg, ("findFundamentalMatBEEM: %s[%d] is not finite", name, i));
    }
    return out;
}

}  // namespace

Mat findFundamentalMatBEEM(const std::vector<KeyPoint>& keypoints1, const std::vector<KeyPoint>& keypoints2,
                           InputArray ratiosArray, OutputArray mask, const BEEMParams& params,
                           BEEMReport& report) {
    report = BEEMReport();
    if (keypoints1.size() != keypoints2.size())
        CV_Error_(Error::StsUnmatchedSizes,
                  ("findFundamentalMatBEEM: keypoints1 (%d) and keypoints2 (%d) must have "
                   "the same size",
                   (int)keypoints1.size(), (int)keypoints2.size()));
    const size_t n = keypoints1.size();
    const std::vector<float> ratios = readRatios(ratiosArray, n);
    checkKeypoints(keypoints1, "keypoints1");
    checkKeypoints(keypoints2, "keypoints2");
    checkParams(params);

    // C with the four points of each correspondence; if any lacks its SIFT points (no orientation
    // or size), the whole call runs on point samples.
    const std::vector<int> atLocation = firstAtLocation(keypoints1, keypoints2);
    const std::vector<int> first = firstOfCopies(keypoints1, keypoints2, atLocation);
    const std::vector<int> standIn =
        params.countLocationsOnce ? locationStandIns(first, atLocation, ratios) : first;
    std::vector<float> fitRatios;
    const std::vector<int> usedIndex =
        usedCorrespondences(ratios, true, first, standIn, params, fitRatios, report);
    Lap lap;
    bool pointSamples = false;
    for (int i : usedIndex) pointSamples |= !hasSiftPoints(keypoints1[i]) || !hasSiftPoints(keypoints2[i]);
    std::vector<beem::detail::SiftCorrespondence>& corr = beem::detail::callWorkspace().correspondences;
    if (pointSamples) {
        corr.clear();
        corr.reserve(usedIndex.size());
        for (int i : usedIndex)
            corr.push_back(makePointCorrespondence(Point2d(keypoints1[i].pt), Point2d(keypoints2[i].pt),
                                                   params.threshold));
    } else {
        beem::detail::makeSiftCorrespondences(keypoints1, keypoints2, usedIndex, params.threshold,
                                              params.pointOffset, corr);
    }
    report.pointsTime = lap();
    return estimate(corr, usedIndex, standIn, ratios, fitRatios, true, pointSamples, params, lap, mask,
                    report);
}

Mat findFundamentalMatBEEM(InputArray points1, InputArray points2, InputArray ratiosArray, OutputArray mask,
                           const BEEMParams& params, BEEMReport& report) {
    report = BEEMReport();
    const std::vector<Point2d> p1 = readPoints(points1, "points1");
    const std::vector<Point2d> p2 = readPoints(points2, "points2");
    if (p1.size() != p2.size())
        CV_Error_(
            Error::StsUnmatchedSizes,
            ("findFundamentalMatBEEM: points1 (%d) and points2 (%d) must have the same number of points",
             (int)p1.size(), (int)p2.size()));
    const size_t n = p1.size();
    const std::vector<float> ratios = ratiosArray.empty() ? std::vector<float>() : readRatios(ratiosArray, n);
    checkParams(params);

    // Points carry no size or angle to tell a copy from a match at the same place: none is a copy,
    // and with countLocationsOnce all of those at two places count once (BEEMReport::sameLocation).
    std::vector<int> first(n);
    for (size_t i = 0; i < n; i++) first[i] = (int)i;
    const std::vector<int> standIn =
        params.countLocationsOnce ? locationStandIns(first, firstAtLocation(p1, p2), ratios) : first;
    std::vector<float> fitRatios;
    const std::vector<int> usedIndex =
        usedCorrespondences(ratios, !ratiosArray.empty(), first, standIn, params, fitRatios, report);
    Lap lap;
    std::vector<beem::detail::SiftCorrespondence>& corr = beem::detail::callWorkspace().correspondences;
    corr.clear();
    corr.reserve(usedIndex.size());
    for (int i : usedIndex) corr.push_back(makePointCorrespondence(p1[i], p2[i], params.threshold));
    report.pointsTime = lap();
    return estimate(corr, usedIndex, standIn, ratios, fitRatios, !ratiosArray.empty(), true, params, lap,
                    mask, report);
}

Mat findFundamentalMatBEEM(InputArray points1, InputArray points2, InputArray ratios, OutputArray mask,
                           const BEEMParams& params) {
    BEEMReport report;
    return findFundamentalMatBEEM(points1, points2, ratios, mask, params, report);
}

Mat findFundamentalMatBEEM(const std::vector<KeyPoint>& keypoints1, const std::vector<KeyPoint>& keypoints2,
                           InputArray ratios, OutputArray mask, const BEEMParams& params) {
    BEEMReport report;
    return findFundamentalMatBEEM(keypoints1, keypoints2, ratios, mask, params, report);
}

Mat findFundamentalMatBEEM(const std::vector<KeyPoint>& keypoints1, const std::vector<KeyPoint>& keypoints2,
                           InputArray ratios, double threshold, double confidence, int maxIters,
                           OutputArray mask) {
    BEEMParams params;
    params.threshold = threshold;
    params.confidence = confidence;
    params.maxIterations = maxIters;
    return findFundamentalMatBEEM(keypoints1, keypoints2, ratios, mask, params);
}

}  // namespace cv
