// This file is part of the beem module. See README.md at the top of the repository.
//
// Shared pieces of the accuracy tests: the one results table of a run of the suite, running every
// method on a case under the same settings, the checks that apply to every BEEM result, and the
// real cases, computed once per run because SIFT on the sample images is the slow part.
#ifndef OPENCV_BEEM_TEST_ACCURACY_COMMON_HPP
#define OPENCV_BEEM_TEST_ACCURACY_COMMON_HPP

#include <functional>

#include "test_precomp.hpp"

namespace opencv_test {

// The settings every method gets (issue #4): the paper's threshold and iteration cap.
const double kAccuracyThreshold = 1.5;
const int kAccuracyMaxIters = 10000;

/** All results of this run of the accuracy tests, printed as one Markdown table when the suite ends
    (and written to the file $BEEM_ACCURACY_TABLE when that is set). */
EvaluationTable& accuracyTable();

/** Runs every method on @p usable (a usableSubset) with seed @p seed, adds each score to
    accuracyTable() under @p sceneSet and checks BEEM's result with expectValidBeemResult.
    BEEM uses the shipped prior of @p priorDetector (BEEMParams::detector).
    @return the runs, indexed by EvaluatedMethod. */
std::vector<MethodRun> runAllMethods(const std::string& sceneSet, const TwoViewCase& usable, int seed,
                                     int priorDetector = DETECTOR_SIFT);
/** runAllMethods, and |alpha-hat - @p trueInlierRate| of BEEM's run added to the table. */
std::vector<MethodRun> runAllMethods(const std::string& sceneSet, const TwoViewCase& usable, int seed,
                                     double trueInlierRate, int priorDetector = DETECTOR_SIFT);

/** A result of findFundamentalMatBEEM on @p c: without a model the mask is empty of inliers; with
    one, F is 3x3 CV_64F of rank 2 and its mask holds exactly the usable correspondences (ratio <=
    @p ratioThreshold) whose centre is within @p inlierThreshold of F (Sampson distance), up to 1e-9 px
    either way. */
void expectValidBeemModel(const TwoViewCase& c, const Mat& F, const Mat& mask, double inlierThreshold,
                          double ratioThreshold = 0.8);

/** expectValidBeemModel of BEEM's run in runAllMethods (threshold kAccuracyThreshold). */
void expectValidBeemResult(const TwoViewCase& usable, const MethodRun& beem);

/** BEEM's success rate on @p sceneSet is not below the best USAC flag's by more than @p points. */
void expectBeemNotBehindUsac(const std::string& sceneSet, double points = 0.05);

/** A synthetic scene of @p kind (a SceneKind) with these fields of SyntheticSceneParams, the others
    at their defaults. */
TwoViewCase syntheticScene(int kind, double inlierRate, double degenerateShare, int n, uint64 seed);

/** @p f throws a cv::Exception whose message names @p name. */
void expectThrowNaming(const std::function<void()>& f, const std::string& name);

/** Fraction of the case's correspondences that are labelled inliers (label 1 or 2). */
double labelledInlierRate(const TwoViewCase& c);

/** "usable N a-b, inliers c-d%" over a scene set's cases: what the methods were given. */
std::string usableSummary(const std::vector<TwoViewCase>& usableCases);

/** Writes @p c to $BEEM_ACCURACY_CASES_DIR/<scene set>-<index>.yml.gz when that variable is set,
    so that a scene that fails can be rerun on its own with samples/beem_eval (a synthetic set's
    scene <index> ran with seed <index>: beem_eval --seed=<index>). */
void saveCaseIfRequested(const std::string& sceneSet, int index, const TwoViewCase& c);

/** The real cases, made on first use and kept for the rest of the run. */
const TwoViewCase& aloeCase();
const ChessboardRig& chessboardRig();

/** @brief A labelled real test pair: the case (all its matches), which of them its labelling left
ambiguous, and its inlier rate. */
struct LabelledRealCase {
    std::string name;  //!< e.g. "left03.jpg (x0.54, blur 1.3, noise 5.1, JPEG 38)"
    std::string kind;  //!< "aloe", "chessboard" or "graf" (a plane: no F, not in the accuracy table)
    TwoViewCase c;
    std::vector<uchar> ambiguous;
    double inlierRate = 0;  //!< labelled inliers among the matches with ratio <= 0.8, ambiguous left out
};

/** The labelled test pairs the default prior never saw: aloe, the chessboard rig's pairs, graf1 /
    graf3; with @p degraded, two copies of each with image 2 degraded (drawDegradation, seed 1401:
    the same copies for every detector). Matched with the features of @p detector (a
    beem::PriorDetector, matchImages). Made on first use. */
const std::vector<LabelledRealCase>& labelledTestCases(bool degraded, int detector = DETECTOR_SIFT);

/** alpha-hat of @p l with a prior learned from its own labelled matches (inliers and outliers with
    ratio <= 0.8, the ambiguous ones left out), fitted on them without a stretch: the floor of a fit
    of learned densities on that pair. NaN when either kind has fewer than ten ratios. */
double ownDensitiesEstimate(const LabelledRealCase& l);

}  // namespace opencv_test

#endif  // OPENCV_BEEM_TEST_ACCURACY_COMMON_HPP
