// This file is part of the beem module. See LICENSE and README.md at the top of the repository.
#ifndef OPENCV_BEEM_PRIOR_HPP
#define OPENCV_BEEM_PRIOR_HPP

#include <opencv2/core.hpp>

namespace cv {
namespace beem {

//! @addtogroup beem_prior
//! @{

/** @brief The detectors (and descriptors) whose priors the module ships, learned with the module's
own matchers from the training images of doc/priors.md. The prior of a detector describes its ratios
and the chance supports of its keypoints: Hamming ratios of binary descriptors are distributed
otherwise than SIFT's L2 ratios. createPriorFeatures() (opencv2/beem/matching.hpp) makes each detector
with the settings it was learned with. */
enum PriorDetector {
    DETECTOR_SIFT = 0,  //!< cv::SIFT::create(), matched by matchDescriptors (FLANN kd-trees, L2)
    DETECTOR_ORB = 1,   //!< cv::ORB::create(5000), matched by ratioMatch (LSH, Hamming)
    DETECTOR_AKAZE = 2  //!< cv::AKAZE::create(), matched by ratioMatch (LSH, Hamming)
};

/** "SIFT", "ORB" or "AKAZE"; throws cv::Exception for any other value. */
CV_EXPORTS String priorDetectorName(int detector);
/** The PriorDetector of a name as priorDetectorName writes it (any case), or -1. */
CV_EXPORTS int priorDetectorFromName(const String& name);

/** @brief Result of fitting the inlier rate alpha of a mixture of ratio distributions. */
struct CV_EXPORTS InlierRateFit {
    double alpha = 0;     //!< alpha-hat, in [0, 1]
    double scale = 1;     //!< scale c of the inlier ratios (r = c * r_learned); 1 = as learned
    double residual = 0;  //!< RMS residual of the N_R CDF equations
};

/** @brief Inlier and outlier distance-ratio distributions (Section III of the paper).

Holds the two samples S_in and S_out of distance ratios, estimates f_in and f_out by Gaussian kernel
density estimation (Silverman's bandwidth, reflected at 0 and 1), fits the inlier rate of a set of
ratios by least squares on the empirical CDFs, and turns ratios into inlier probabilities with
Bayes' rule (eq. 2). The samples are swappable: learn them from your own labelled image pairs
(samples/beem_learn_prior) and load them with load().
*/
class CV_EXPORTS_W RatioPrior {
public:
    /** @param inlierRatios S_in, ratios of known inliers in [0, 1] (at least 10)
        @param outlierRatios S_out, ratios of known outliers in [0, 1] (at least 10) */
    CV_WRAP RatioPrior(const std::vector<float>& inlierRatios, const std::vector<float>& outlierRatios);

    /** The samples shipped with the module for @p detector (a PriorDetector), learned from the
        training images of opencv-doc (doc/priors.md); one shared instance per detector. */
    CV_WRAP static Ptr<RatioPrior> createDefault(int detector = DETECTOR_SIFT);
    /** Reads `inlier_ratios` and `outlier_ratios` from a FileStorage file (YAML, JSON or XML, as
        beem_learn_prior and save() write it; other nodes, such as P_om's, are ignored). */
    CV_WRAP static Ptr<RatioPrior> load(const String& filename);
    CV_WRAP void save(const String& filename) const;
    /** Writes `inlier_ratios`, `outlier_ratios` and `inlier_stretch_range` (which load() reads
        when present). */
    void write(FileStorage& fs) const;

    /** The range [lo, hi] of the inlier density's stretch that fitInlierRateEM searches, 0 < lo <= hi
        (lo = hi: that stretch alone). Default [0.7, 2.5], chosen for SIFT on the training warps; each
        shipped prior has the range chosen for its detector on the training data (doc/priors.md).
        Throws on a shipped prior (createDefault()): it is shared by every call of the process;
        change a copy, RatioPrior(p->inlierSamples(), p->outlierSamples()). */
    CV_WRAP void setInlierStretchRange(double lo, double hi);
    CV_WRAP Vec2d inlierStretchRange() const { return Vec2d(stretchLo_, stretchHi_); }

    CV_WRAP const std::vector<float>& inlierSamples() const { return inliers_; }
    CV_WRAP const std::vector<float>& outlierSamples() const { return outliers_; }

    /** f_in(r / scale) / scale: the KDE of S_in, stretched by @p scale. */
    double inlierDensity(double r, double scale = 1) const;
    /** f_out(r): the KDE of S_out. */
    double outlierDensity(double r) const;
    /** Empirical CDF of S_in at r / scale. */
    double inlierCdf(double r, double scale = 1) const;
    /** Empirical CDF of S_out at r. */
    double outlierCdf(double r) const;

    /** @brief Fits alpha by least squares on N_R CDF equations
        F_r(rho_j) = alpha F_in(rho_j) + (1 - alpha) F_out(rho_j), rho_j = j r_thresh / (N_R + 1).

    The CDFs are conditioned on r <= r_thresh, so alpha is the inlier rate among the ratios used.
    With @p adaptScale, a scale of the inlier ratios is fitted too, and kept when it explains the
    data clearly better than the learned densities (a blurred or noisy pair, another detector).
    @param ratios the ratios of the correspondences used (those above ratioThreshold are ignored)
    */
    InlierRateFit fitInlierRate(const std::vector<float>& ratios, double ratioThreshold, int cdfPoints,
                                bool adaptScale) const;

    /** @brief Fits alpha by maximum likelihood of the mixture
        alpha f_in(r / s) / s + (1 - alpha) f_out(r) over the ratios r <= r_thresh, both densities
        conditioned on r <= r_thresh.

    The outlier density is fixed; with @p adaptScale the inlier density's stretch s is free over
    inlierStretchRange() (41 steps even in log, searched coarse to fine; one step when the range is
    one value), else s = 1. At each s, alpha
    maximises the likelihood (the EM fixed point, found by safeguarded Newton steps on the ratios
    binned at r_thresh / 250); the s of the largest likelihood is kept. The residual reported is that of the
    N_R = @p cdfPoints CDF equations of fitInlierRate at the fitted alpha and s, so that both fits report the
    same measure. Of a pair that follows neither density (a blurred or textureless pair) this is less biased
    than the least-squares fit: doc/priors.md has the errors of both. */
    InlierRateFit fitInlierRateEM(const std::vector<float>& ratios, double ratioThreshold, int cdfPoints,
                                  bool adaptScale) const;

    /** The image files (of Debian's opencv-doc) that the default priors of @p detector were learned
        from. */
    static std::vector<String> defaultTrainingImages(int detector = DETECTOR_SIFT);

    /** P_in(r) of eq. (2), alpha being the inlier rate among the ratios <= @p ratioThreshold and
        both densities conditioned on that. */
    double inlierProbability(double r, double alpha, double scale = 1, double ratioThreshold = 1) const;
    /** inlierProbability of every ratio at once: the conditioning on r <= @p ratioThreshold is
        computed once for all of them. */
    std::vector<double> inlierProbabilities(const std::vector<float>& ratios, double alpha, double scale,
                                            double ratioThreshold) const;

private:
    static Ptr<RatioPrior> shippedPrior(const Ptr<RatioPrior>& prior);  // marks it shipped
    double densityFromTable(const std::vector<float>& table, double r) const;
    // Bayes' rule given the two CDFs at the ratio threshold, which condition the densities.
    double inlierProbability(double r, double alpha, double scale, double inlierMass,
                             double outlierMass) const;
    std::vector<float> inliers_, outliers_;          // sorted
    std::vector<float> inlierTable_, outlierTable_;  // KDE tabulated on a fine grid over [0, 1]
    // For the cells of a grid over [0, 2), the number of samples below each cell: the empirical
    // CDFs in O(1), exactly (the scale fit evaluates them about 1300 times per call).
    std::vector<int> inlierCells_, outlierCells_;
    double stretchLo_ = 0.7, stretchHi_ = 2.5;
    bool shipped_ = false;  // a createDefault() instance, shared: not to be changed
};

/** @brief P_om: the distribution of the support of outlier models (Section V).

Holds samples of the fraction of correspondences that support a 2-SIFT-NSC model fitted to two
wrong matches, beyond the two sampled correspondences themselves (they support their own model by
construction), recorded on unrelated image pairs. cdf() is the empirical CDF with one more
sample placed at the support limit, so P_om reaches 1 only at the limit or beyond.
*/
class CV_EXPORTS_W OutlierSupportDistribution {
public:
    CV_WRAP explicit OutlierSupportDistribution(const std::vector<float>& supportFractions);
    /** The samples shipped with the module for @p detector (a PriorDetector), learned on unrelated
        training pairs with that detector's keypoints; one shared instance per detector. */
    CV_WRAP static Ptr<OutlierSupportDistribution> createDefault(int detector = DETECTOR_SIFT);
    /** Reads `outlier_support_fractions` from a FileStorage file (other nodes are ignored, so one
        file may hold a whole prior). */
    CV_WRAP static Ptr<OutlierSupportDistribution> load(const String& filename);
    CV_WRAP void save(const String& filename) const;
    void write(FileStorage& fs) const;
    CV_WRAP const std::vector<float>& samples() const { return samples_; }

    /** P_om(fraction): probability that an outlier model has at most this fraction of chance
        supporters; 1 at and above @p supportLimit. The large-|C| form: see supportCdf(). */
    double cdf(double fraction, double supportLimit) const;

    /** P_om for a finite set: the probability that an outlier model has at most @p supporters chance
        supporters among @p candidates correspondences. The learned fractions are taken as the
        rates of outlier models (with the one extra at @p supportLimit), and the count of a model
        of rate f is Binomial(candidates, f): for thousands of candidates this is cdf() of the
        fraction, for tens it is not, as two chance supporters out of 50 already pass a limit of
        0.035. It is 1 when even a model at the limit rate would have more supporters with
        probability below 1/1000, the finite-set form of the paper's "beyond the limit". */
    double supportCdf(int supporters, int candidates, double supportLimit) const;

private:
    std::vector<float> samples_;       // sorted
    std::vector<float> rates_;         // the distinct samples
    std::vector<double> rateWeights_;  // and their shares of samples + 1
};

/** @brief P_q = P_om(N_best)^I, the probability that the best model is not an outlier model.

Supports are counted beyond the two correspondences of a 2-SIFT sample, as P_om is: P_om is
OutlierSupportDistribution::supportCdf(N_best - 1 - 2, N - 2), the probability that an outlier
model has fewer chance supporters than the best model (N_best - 2 beyond its sample).
@param pom P_om
@param bestSupport N_best, support of the best model
@param numCorrespondences N = |C|
@param iterations I, exploration samples drawn so far
@param supportLimit where P_om reaches 1 (BEEMParams::outlierSupportLimit)
*/
CV_EXPORTS double modelQuality(const OutlierSupportDistribution& pom, int bestSupport, int numCorrespondences,
                               int iterations, double supportLimit);

/** @brief P_om(N_best), the factor of modelQuality that does not change with I (0 when the best
model has no support beyond its sample). A search computes it again only when N_best changes. */
CV_EXPORTS double bestModelPom(const OutlierSupportDistribution& pom, int bestSupport, int numCorrespondences,
                               double supportLimit);

/** @brief P_q = bestModelPom^I: 1 when P_om is 1, whatever I. */
CV_EXPORTS double modelQuality(double bestModelPom, int iterations);

/** @brief The stopping rule of Section VI.

The search ends once, in the last |C| - |S_best| exploration samples, S_best was not updated and P_q
was 1. Feed it one exploration sample at a time.
*/
class CV_EXPORTS BEEMTermination {
public:
    explicit BEEMTermination(int numCorrespondences) : n_(numCorrespondences) {}
    /** Records one exploration sample, after which S_best has @p bestSupport members and P_q is
        @p modelQuality; @p bestUpdated tells whether that sample (or the exploitation it led to)
        updated S_best. */
    void update(bool bestUpdated, double modelQuality, int bestSupport);
    /** Whether the criterion is met. */
    bool done() const { return stable_ > 0 && stable_ >= n_ - best_; }
    /** Samples in a row without an update of S_best at P_q = 1. */
    int stableSamples() const { return stable_; }

private:
    int n_;
    int best_ = 0;
    int stable_ = 0;
};

//! @}
}  // namespace beem
}  // namespace cv

#endif  // OPENCV_BEEM_PRIOR_HPP
