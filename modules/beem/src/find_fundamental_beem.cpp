// This file is part of the beem module. See README.md at the top of the repository.
#include "precomp.hpp"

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
      refineIterations(5) {}

BEEMReport::BEEMReport()
    : iterations(0),
      globalExplorations(0),
      localExplorations(0),
      exploitations(0),
      estimatedInlierRate(0),
      priorScale(1),
      priorFitResidual(0),
      usedCorrespondences(0),
      bestSupport(0),
      inliers(0),
      modelQuality(0),
      stopReason(STOP_NONE),
      modelFound(false) {}

Mat findFundamentalMatBEEM(const std::vector<KeyPoint>&, const std::vector<KeyPoint>&, InputArray,
                           OutputArray, const BEEMParams&, BEEMReport&) {
    CV_Error(Error::StsNotImplemented, "findFundamentalMatBEEM: the estimator is not implemented yet");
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
