// This file is part of the beem module. See README.md at the top of the repository.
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
      inlierRateByLikelihood(true),
      refineIterations(5),
      screenLocalHypotheses(true),
      exploitSetsOnce(true),
      sweepIfDegenerate(true),
      exploitationRestartGain(0.01) {}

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
      refineTime(0) {}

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
    if (p.cdfPoints < 1)
        CV_Error_(Error::StsOutOfRange, ("findFundamentalMatBEEM: cdfPoints = %d must be >= 1", p.cdfPoints));
    if (!(p.minPriorInlierRate >= 0 && p.minPriorInlierRate < 1))
        CV_Error_(Error::StsOutOfRange, ("findFundamentalMatBEEM: minPriorInlierRate = %g must be in [0, 1)",
                                         p.minPriorInlierRate));
    if (!(p.exploitationRestartGain >= 0 && p.exploitationRestartGain < 1))
        CV_Error_(Error::StsOutOfRange,
                  ("findFundamentalMatBEEM: exploitationRestartGain = %g must be in [0, 1)",
                   p.exploitationRestartGain));
    if (p.refineIterations < 0)
        CV_Error_(Error::StsOutOfRange,
                  ("findFundamentalMatBEEM: refineIterations = %d must be >= 0", p.refineIterations));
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

std::vector<float> readRatios(InputArray ratios, size_t n) {
    if (ratios.empty() && n == 0) return {};
    Mat r = ratios.getMat();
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

void writeMask(OutputArray mask, size_t n, const std::vector<int>& usedIndex,
               const std::vector<int>& inliers) {
    if (!mask.needed()) return;
    mask.create((int)n, 1, CV_8U);
    Mat m = mask.getMat();
    m.setTo(Scalar::all(0));
    for (int i : inliers) m.at<uchar>(usedIndex[i]) = 1;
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

    const Ptr<beem::RatioPrior> prior =
        params.ratioPrior ? params.ratioPrior : beem::RatioPrior::createDefault();
    const Ptr<beem::OutlierSupportDistribution> pom =
        params.outlierSupport ? params.outlierSupport : beem::OutlierSupportDistribution::createDefault();

    // C: the correspondences under the ratio threshold, with their four points and P_in, in an
    // order drawn from the seed, so that the search's sequential test can read C front to back as
    // a random sample (input order is often spatial: detectors emit keypoints by position).
    std::vector<int> usedIndex;
    for (size_t i = 0; i < n; i++)
        if (ratios[i] <= params.ratioThreshold) usedIndex.push_back((int)i);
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
        params.inlierRateByLikelihood
            ? prior->fitInlierRateEM(ratios, params.ratioThreshold, params.cdfPoints, params.adaptPrior)
            : prior->fitInlierRate(ratios, params.ratioThreshold, params.cdfPoints, params.adaptPrior);
    report.estimatedInlierRate = fit.alpha;
    report.priorScale = fit.scale;
    report.priorFitResidual = fit.residual;

    std::vector<int> inliers;
    Mat F;
    if (corr.size() >= 2) {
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
            beem::detail::refineFinalModel(corr, best.F, best.support, !report.degenerateSupport,
                                           params.threshold, params.refineIterations, Fe, inliers) &&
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
    report.inliers = (int)inliers.size();
    writeMask(mask, n, usedIndex, inliers);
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
