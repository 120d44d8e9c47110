// This file is part of the beem module. See README.md at the top of the repository.
#include <cstring>

#include "beem_search.hpp"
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
      adaptPrior(true),
      refineIterations(5),
      screenLocalHypotheses(true),
      exploitSetsOnce(true),
      sweepIfDegenerate(true) {}

BEEMReport::BEEMReport()
    : iterations(0),
      globalExplorations(0),
      localExplorations(0),
      exploitations(0),
      sprtRejections(0),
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
      duplicates(0) {}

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
        // The 2-SIFT hypothesis needs each keypoint's scale and orientation; a detector without
        // them (FAST, GFTT, ...) leaves size 0 or angle -1 (doc/bad-input.md).
        if (p.angle == -1.f || p.size == 0.f)
            CV_Error_(Error::StsBadArg,
                      ("findFundamentalMatBEEM: %s[%d] has no %s (%s = %g): BEEM needs "
                       "keypoints with a size > 0 and an angle, as SIFT gives them",
                       name, (int)i, p.size == 0.f ? "scale" : "orientation",
                       p.size == 0.f ? "size" : "angle", p.size == 0.f ? (double)p.size : (double)p.angle));
    }
}

// For each correspondence the first one with the same keypoints in both images (location, size and
// angle): itself, unless it is a copy. Copies would count a match more than once in every support
// and make chance models look significant.
std::vector<int> firstOfCopies(const std::vector<KeyPoint>& k1, const std::vector<KeyPoint>& k2) {
    const size_t n = k1.size();
    const auto key = [&](size_t i) {
        const KeyPoint &a = k1[i], &b = k2[i];
        // + 0.f: -0 and 0 are the same value, and hash alike.
        const float v[8] = {a.pt.x + 0.f, a.pt.y + 0.f, b.pt.x + 0.f,  b.pt.y + 0.f,
                            a.size + 0.f, b.size + 0.f, a.angle + 0.f, b.angle + 0.f};
        uint64 h = 1469598103934665603ull;
        for (float f : v) {
            uint32_t bits;
            std::memcpy(&bits, &f, sizeof bits);
            h = (h ^ bits) * 1099511628211ull;
        }
        return h;
    };
    const auto same = [&](size_t i, size_t j) {
        const KeyPoint &a = k1[i], &b = k2[i], &c = k1[j], &d = k2[j];
        return a.pt == c.pt && b.pt == d.pt && a.size == c.size && b.size == d.size && a.angle == c.angle &&
               b.angle == d.angle;
    };
    std::vector<std::pair<uint64, int> > byKey(n);
    for (size_t i = 0; i < n; i++) byKey[i] = std::make_pair(key(i), (int)i);
    std::sort(byKey.begin(), byKey.end());  // equal keys in index order
    std::vector<int> first(n);
    for (size_t i = 0; i < n; i++) first[i] = (int)i;
    for (size_t a = 0; a < n;) {
        size_t b = a + 1;
        while (b < n && byKey[b].first == byKey[a].first) b++;
        for (size_t x = a + 1; x < b; x++)  // a run of one key is almost always one correspondence
            for (size_t y = a; y < x; y++)
                if (first[byKey[y].second] == byKey[y].second && same(byKey[x].second, byKey[y].second)) {
                    first[byKey[x].second] = byKey[y].second;
                    break;
                }
        a = b;
    }
    return first;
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
    // Checked in double so that a CV_64F value just outside [0, 1] is not rounded into it.
    Mat rd;
    r.reshape(1, 1).convertTo(rd, CV_64F);
    std::vector<float> v(n);
    for (size_t i = 0; i < n; i++) {
        const double value = rd.at<double>((int)i);
        if (!(value >= 0 && value <= 1))
            CV_Error_(Error::StsOutOfRange,
                      ("findFundamentalMatBEEM: ratios[%d] = %g is outside [0, 1] (or NaN)", (int)i, value));
        v[i] = (float)value;
    }
    return v;
}

// The mask over all N, where a copy gets the value of the correspondence it copies; returns its
// non-zero entries (BEEMReport::inliers).
int writeMask(OutputArray mask, const std::vector<int>& first, const std::vector<int>& usedIndex,
              const std::vector<int>& inliers) {
    const int n = (int)first.size();
    std::vector<uchar> in(n, 0);
    for (int i : inliers) in[usedIndex[i]] = 1;
    int count = 0;
    for (int i = 0; i < n; i++) count += in[i] = in[first[i]];
    if (mask.needed()) Mat(n, 1, CV_8U, in.data()).copyTo(mask);
    return count;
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
    const std::vector<int> first = firstOfCopies(keypoints1, keypoints2);
    const Ptr<beem::RatioPrior> prior =
        params.ratioPrior ? params.ratioPrior : beem::RatioPrior::createDefault();
    const Ptr<beem::OutlierSupportDistribution> pom =
        params.outlierSupport ? params.outlierSupport : beem::OutlierSupportDistribution::createDefault();

    // C: the correspondences under the ratio threshold, with their four points and P_in, in an
    // order drawn from the seed, so that the search's sequential test can read C front to back as
    // a random sample (input order is often spatial: detectors emit keypoints by position).
    // Copies are left out of everything (the prior fit too): the result is that of the input
    // without them, and the mask gives each copy its original's value.
    std::vector<int> usedIndex;
    std::vector<float> distinctRatios;
    distinctRatios.reserve(n);
    for (size_t i = 0; i < n; i++) {
        if (first[i] != (int)i) {
            report.duplicates++;
            continue;
        }
        distinctRatios.push_back(ratios[i]);
        if (ratios[i] <= params.ratioThreshold) usedIndex.push_back((int)i);
    }
    RNG orderRng((uint64)(int64)params.randomSeed ^ 0x9e3779b97f4a7c15ULL);
    for (size_t j = 0; j + 1 < usedIndex.size(); j++)
        std::swap(usedIndex[j], usedIndex[j + orderRng.uniform(0, (int)(usedIndex.size() - j))]);
    int64 tick = getTickCount();
    // Milliseconds since the last call, for the stage times of the report.
    const auto lap = [&tick]() {
        const int64 now = getTickCount();
        const double ms = 1000.0 * (double)(now - tick) / getTickFrequency();
        tick = now;
        return ms;
    };
    std::vector<beem::detail::SiftCorrespondence> corr;
    corr.reserve(usedIndex.size());
    for (int i : usedIndex)
        corr.push_back(beem::detail::makeSiftCorrespondence(keypoints1[i], keypoints2[i], params.threshold,
                                                            params.pointOffset));
    report.usedCorrespondences = (int)corr.size();
    report.pointsTime = lap();

    const beem::InlierRateFit fit =
        prior->fitInlierRate(distinctRatios, params.ratioThreshold, params.cdfPoints, params.adaptPrior);
    report.estimatedInlierRate = fit.alpha;
    report.priorScale = fit.scale;
    report.priorFitResidual = fit.residual;

    std::vector<int> inliers;
    Mat F;
    // Fewer than the eight-point minimum cannot give a model (one needs 8 inliers): no search.
    if (corr.size() >= kMinimumInliers) {
        // A collapsed alpha-hat would make every P_in nearly equal to zero and the priors silent;
        // the floor keeps their ordering and relative weights meaningful.
        const double alpha = std::max(fit.alpha, params.minPriorInlierRate);
        std::vector<float> used(corr.size());
        for (size_t j = 0; j < corr.size(); j++) used[j] = ratios[usedIndex[j]];
        const std::vector<double> pin =
            prior->inlierProbabilities(used, alpha, fit.scale, params.ratioThreshold);
        report.priorTime = lap();

        beem::detail::BEEMSearch search(corr, pin, params, *pom);
        const beem::detail::Model best = search.run(report);
        report.searchTime = lap();
        Eigen::Matrix3d Fe;
        // A model confirmed by fewer inliers than the eight-point minimum is not determined by its
        // support; at small |C| the fraction limit of P_om admits such chance models.
        if (report.modelQuality >= params.confidence && best.support.size() >= 2 &&
            beem::detail::refineFinalModel(corr, best.F, best.support, params.threshold,
                                           params.refineIterations, Fe, inliers) &&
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
    report.inliers = writeMask(mask, first, usedIndex, inliers);
    return F;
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
