// This file is part of the beem module. See LICENSE and README.md at the top of the repository.
#ifndef BEEM_EVAL_EVALUATION_HPP
#define BEEM_EVAL_EVALUATION_HPP

#include <iosfwd>
#include <map>
#include <opencv2/beem/two_view_case.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace cv {
struct BEEMReport;
namespace beem {

/** @brief The success rule of the paper's Table II: the accepted correspondences include at least
75% of all labelled inliers and at least 50% of the inliers outside the degenerate configuration
(label 1; the second condition holds trivially when there are none). */
bool isSuccess(const TwoViewCase& c, InputArray mask);

/** @brief The estimators compared on two-view cases. */
enum EvaluatedMethod {
    METHOD_BEEM = 0,       //!< cv::findFundamentalMatBEEM
    METHOD_USAC_DEFAULT,   //!< cv::findFundamentalMat with cv::USAC_DEFAULT
    METHOD_USAC_ACCURATE,  //!< ... cv::USAC_ACCURATE
    METHOD_USAC_MAGSAC,    //!< ... cv::USAC_MAGSAC
    METHOD_USAC_PROSAC,    //!< ... cv::USAC_PROSAC, the points sorted by increasing ratio
    METHOD_USAC_FAST,      //!< ... cv::USAC_FAST
    METHOD_FM_RANSAC,      //!< ... cv::FM_RANSAC
    METHOD_FM_LMEDS,       //!< ... cv::FM_LMEDS
    METHOD_COUNT
};

/** The name used in tables, e.g. "BEEM", "USAC_DEFAULT". */
std::string methodName(int method);
/** The method of a name (as methodName), or -1. */
int methodFromName(const std::string& name);

/** @brief One estimate: F (empty if none), the N x 1 CV_8U mask over all correspondences of the
    case, the time of the call alone, and BEEM's report (BEEM only). */
struct MethodRun {
    Mat F;
    Mat mask;
    double milliseconds = 0;
    int iterations = -1;              //!< samples drawn (BEEM only; -1 otherwise)
    double estimatedInlierRate = -1;  //!< BEEMReport::estimatedInlierRate (BEEM only; -1 otherwise)
    int stopReason = -1;              //!< BEEMReport::stopReason (BEEM only; -1 otherwise)
};

/** @brief The point correspondences a cv::findFundamentalMat method is given: the keypoint centres
    of the correspondences with ratio <= @p ratioThreshold, in increasing ratio when @p sortByRatio
    (what USAC_PROSAC requires), else in their order; @p index maps them back to the case. */
void methodInput(const TwoViewCase& c, double ratioThreshold, bool sortByRatio, std::vector<int>& index,
                 std::vector<Point2f>& points1, std::vector<Point2f>& points2);

/** @brief Runs one method on a case with the same settings for all: correspondences with a ratio
    above @p ratioThreshold are withheld from every method (mask 0), @p threshold (px) and
    @p maxIters are passed to each, confidence 0.99. @p seed seeds BEEM and cv::theRNG() (for
    FM_RANSAC and FM_LMEDS), so that runs repeat exactly. The USAC flags seed their own generator
    with a fixed state: their runs repeat whatever the seed.

    FM_LMEDS has no threshold: its own mask keeps every point under a multiple of the median error,
    which is most of the points once more than half are outliers. Its mask here is therefore the
    consensus set of its F at @p threshold (Sampson distance of the points), as BEEM's is.

    @p priorDetector: BEEMParams::detector of BEEM's run (the shipped prior it uses; a
    beem::PriorDetector), whatever features the case has. */
MethodRun runMethod(const TwoViewCase& c, int method, double threshold, int maxIters, int seed,
                    double ratioThreshold = 0.8, int priorDetector = 0);

/** @brief Evicts this thread's code and data from the caches before a timed call: one byte of every
    cache line of a 64 MiB buffer (twice a 32 MiB last-level cache) is written, as the feature
    detection and matching between two estimations in a pipeline would. */
void flushCaches();

/** @brief How good an estimate is on a labelled case. */
struct CaseScore {
    /** isSuccess, and a model was returned; on a case without labelled inliers (an unrelated pair)
        the one right answer is no model, so there success means an empty F. */
    bool success = false;
    int accepted = 0;              //!< non-zero mask entries, right or wrong
    int inliersFound = 0;          //!< labelled inliers in the mask
    int nonDegenerateFound = 0;    //!< label-1 inliers in the mask
    double medianInlierError = 0;  //!< median Sampson distance (px) of the labelled inliers; inf without F
};

/** Scores @p run on the labelled case @p c. */
CaseScore scoreRun(const TwoViewCase& c, const MethodRun& run);

/** The correspondences with ratio <= @p ratioThreshold: what the methods are given. */
TwoViewCase usableSubset(const TwoViewCase& c, double ratioThreshold = 0.8);

/** @brief Per scene set and method: success rate, mean accepted correspondences, mean inliers and
    non-degenerate inliers found, median (over runs) of the median inlier error and median time,
    and for BEEM the mean |alpha-hat - alpha| where the inlier rate alpha is known;
    printed as one Markdown table, scene sets in the order they were first added. */
class EvaluationTable {
public:
    void add(const std::string& sceneSet, int method, const CaseScore& score, double milliseconds);
    /** Records |alpha-hat - alpha| of one BEEM run on @p sceneSet: the table's last column, mean
        over the runs, in the BEEM row ("-" where none was recorded). */
    void addInlierRateError(const std::string& sceneSet, double absoluteError);
    /** Mean of the recorded inlier-rate errors of a scene set; -1 if none. */
    double meanInlierRateError(const std::string& sceneSet) const;
    /** Success rate in [0, 1] of a method on a scene set; -1 if no run was added. */
    double successRate(const std::string& sceneSet, int method) const;
    double medianMilliseconds(const std::string& sceneSet, int method) const;
    std::vector<std::string> sceneSets() const;
    void print(std::ostream& out) const;

private:
    struct Cell {
        int runs = 0, successes = 0;
        double accepted = 0, inliers = 0, nonDegenerate = 0;
        std::vector<double> errors, times;
    };
    std::vector<std::string> order_;
    std::map<std::string, std::map<int, Cell>> cells_;
    std::map<std::string, std::vector<double>> rateErrors_;
};

}  // namespace beem
}  // namespace cv

#endif  // BEEM_EVAL_EVALUATION_HPP
