// This file is part of the beem module. See LICENSE and README.md at the top of the repository.
#ifndef OPENCV_BEEM_PRIOR_HPP
#define OPENCV_BEEM_PRIOR_HPP

#include <opencv2/core.hpp>

namespace cv {
namespace beem {

//! @addtogroup beem_prior
//! @{

/** @brief The detectors (and descriptors) whose priors the module ships.

They were learned with the module's own matchers from the training images of @ref beem_priors. The
prior of a detector describes its ratios and the chance supports of its keypoints: Hamming ratios of
binary descriptors are distributed otherwise than SIFT's L2 ratios. createPriorFeatures()
(opencv2/beem/matching.hpp) makes each detector with the settings it was learned with. */
enum PriorDetector {
    DETECTOR_SIFT = 0,  //!< cv::SIFT::create(), matched by matchDescriptors (FLANN kd-trees, L2)
    DETECTOR_ORB = 1,   //!< cv::ORB::create(5000), matched by ratioMatch (LSH, Hamming)
    DETECTOR_AKAZE = 2  //!< cv::AKAZE::create(), matched by ratioMatch (LSH, Hamming)
};

/** @brief The name of a PriorDetector.
    @param detector a PriorDetector.
    @return "SIFT", "ORB" or "AKAZE"; throws cv::Exception for any other value. */
CV_EXPORTS String priorDetectorName(int detector);
/** @brief The PriorDetector of a name.
    @param name a name as priorDetectorName writes it, in any case.
    @return the PriorDetector, or -1 for an unknown name. */
CV_EXPORTS int priorDetectorFromName(const String& name);

/** @brief Result of fitting the inlier rate alpha of a mixture of ratio distributions
(RatioPrior::fitInlierRate, RatioPrior::fitInlierRateEM). */
struct CV_EXPORTS InlierRateFit {
    double alpha = 0;     //!< alpha-hat, in [0, 1]
    double scale = 1;     //!< scale c of the inlier ratios (r = c * r_learned); 1 = as learned
    double residual = 0;  //!< RMS residual of the N_R CDF equations
};

/** @brief Inlier and outlier distance-ratio distributions (Section III of @cite Goshen2008BEEM).

Holds the two samples S_in and S_out of distance ratios, estimates f_in and f_out by Gaussian kernel
density estimation (Silverman's bandwidth @cite Silverman1986Density, reflected at 0 and 1), fits
the inlier rate of a set of ratios (by least squares on the empirical CDFs as the paper does, or by
maximum likelihood), and turns ratios into inlier probabilities with Bayes' rule (eq. 2). The
samples are swappable: learn them from your own labelled image pairs (samples/beem_learn_prior) and
load them with load(); @ref beem_priors describes the shipped ones.
*/
class CV_EXPORTS_W RatioPrior {
public:
    /** @brief Builds the densities from two labelled samples.
        @param inlierRatios S_in, ratios of known inliers in [0, 1] (at least 10)
        @param outlierRatios S_out, ratios of known outliers in [0, 1] (at least 10) */
    CV_WRAP RatioPrior(const std::vector<float>& inlierRatios, const std::vector<float>& outlierRatios);

    /** @brief The samples shipped with the module for @p detector, learned from the training images
        of Debian's opencv-doc (@ref beem_priors).
        @param detector a PriorDetector. Default DETECTOR_SIFT.
        @return one shared instance per detector. */
    CV_WRAP static Ptr<RatioPrior> createDefault(int detector = DETECTOR_SIFT);
    /** @brief Reads `inlier_ratios` and `outlier_ratios` from a FileStorage file.
        @param filename a file that save() or samples/beem_learn_prior wrote (YAML, JSON or XML, by
            extension); other nodes, such as P_om's, are ignored.
        @return the prior; throws cv::Exception when the file cannot be opened, a node is missing or a
            sample is invalid. */
    CV_WRAP static Ptr<RatioPrior> load(const String& filename);
    /** @brief Writes both samples to a FileStorage file that load() reads.
        @param filename the file (YAML, XML or JSON, by extension). */
    CV_WRAP void save(const String& filename) const;
    /** @brief Writes `inlier_ratios`, `outlier_ratios` and `inlier_stretch_range` (which load()
        reads when present) to an open FileStorage.
        @param fs the storage, open for writing. */
    void write(FileStorage& fs) const;

    /** @brief Sets the range [lo, hi] of the inlier density's stretch that fitInlierRateEM searches.

        Default [0.7, 2.5], chosen for SIFT on the training warps; each shipped prior has the range
        chosen for its detector on the training data (@ref beem_priors_per_detector). Throws on a
        shipped prior (createDefault()): it is shared by every call of the process; change a copy,
        RatioPrior(p->inlierSamples(), p->outlierSamples()).
        @param lo the smallest stretch, > 0.
        @param hi the largest stretch, >= lo (lo = hi: that stretch alone). */
    CV_WRAP void setInlierStretchRange(double lo, double hi);
    /** @brief The range of the inlier density's stretch. @return [lo, hi]. */
    CV_WRAP Vec2d inlierStretchRange() const { return Vec2d(stretchLo_, stretchHi_); }

    /** @brief S_in, sorted. @return the inlier ratios the prior was built from. */
    CV_WRAP const std::vector<float>& inlierSamples() const { return inliers_; }
    /** @brief S_out, sorted. @return the outlier ratios the prior was built from. */
    CV_WRAP const std::vector<float>& outlierSamples() const { return outliers_; }

    /** @brief f_in(r / scale) / scale: the KDE of S_in, stretched by @p scale.
        @param r a ratio.
        @param scale the stretch s of the inlier ratios. Default 1 (as learned).
        @return the density at r. */
    double inlierDensity(double r, double scale = 1) const;
    /** @brief f_out(r): the KDE of S_out.
        @param r a ratio.
        @return the density at r. */
    double outlierDensity(double r) const;
    /** @brief Empirical CDF of S_in at r / scale.
        @param r a ratio.
        @param scale the stretch s of the inlier ratios. Default 1 (as learned).
        @return the share of S_in at or below r / scale. */
    double inlierCdf(double r, double scale = 1) const;
    /** @brief Empirical CDF of S_out at r.
        @param r a ratio.
        @return the share of S_out at or below r. */
    double outlierCdf(double r) const;

    /** @brief Fits alpha by least squares on N_R CDF equations
        F_r(rho_j) = alpha F_in(rho_j) + (1 - alpha) F_out(rho_j), rho_j = j r_thresh / (N_R + 1).

    The CDFs are conditioned on r <= r_thresh, so alpha is the inlier rate among the ratios used.
    With @p adaptScale, a scale of the inlier ratios is fitted too, and kept when it explains the
    data clearly better than the learned densities (a blurred or noisy pair, another detector).
    @param ratios the ratios of the correspondences used (those above ratioThreshold are ignored)
    @param ratioThreshold r_thresh (BEEMParams::ratioThreshold, default 0.8)
    @param cdfPoints N_R (BEEMParams::cdfPoints, default 20)
    @param adaptScale also fit the stretch of the inlier ratios (BEEMParams::adaptPrior, default true)
    @return alpha-hat, the stretch and the RMS residual of the CDF equations
    */
    InlierRateFit fitInlierRate(const std::vector<float>& ratios, double ratioThreshold, int cdfPoints,
                                bool adaptScale) const;

    /** @brief Fits alpha by maximum likelihood of the mixture
        alpha f_in(r / s) / s + (1 - alpha) f_out(r) over the ratios r <= r_thresh, both densities
        conditioned on r <= r_thresh.

    The outlier density is fixed; with @p adaptScale the inlier density's stretch s is free over
    inlierStretchRange() (41 steps even in log, searched coarse to fine: every eighth, then 4, 2 and
    1 steps either side of the best so far; one step when the range is one value), else s = 1. At each s,
    alpha maximises the likelihood (the EM fixed point, found by safeguarded Newton steps on the
    ratios binned at r_thresh / 125); the s of the largest likelihood is kept. The residual reported
    is that of the N_R = @p cdfPoints CDF equations of fitInlierRate at the fitted alpha and s, so
    that both fits report the same measure. Of a pair that follows neither density (a blurred or
    textureless pair) this is less biased than the least-squares fit: @ref beem_priors has the
    errors of both.
    @param ratios the ratios of the correspondences used (those above ratioThreshold are ignored)
    @param ratioThreshold r_thresh (BEEMParams::ratioThreshold, default 0.8)
    @param cdfPoints N_R of the reported residual (BEEMParams::cdfPoints, default 20)
    @param adaptScale free stretch s over inlierStretchRange() ([0.7, 2.5] for the SIFT prior,
           [0.7, 1.6] for ORB's; BEEMParams::adaptPrior, default true); else s = 1
    @return alpha-hat, the stretch and the RMS residual of the CDF equations */
    InlierRateFit fitInlierRateEM(const std::vector<float>& ratios, double ratioThreshold, int cdfPoints,
                                  bool adaptScale) const;

    /** @brief The image files (of Debian's opencv-doc) that the default priors of @p detector were
        learned from.
        @param detector a PriorDetector. Default DETECTOR_SIFT.
        @return their file names, as the shipped data records them. */
    static std::vector<String> defaultTrainingImages(int detector = DETECTOR_SIFT);

    /** @brief P_in(r) of eq. (2), alpha being the inlier rate among the ratios <= @p ratioThreshold
        and both densities conditioned on that.
        @param r a ratio.
        @param alpha the inlier rate.
        @param scale the stretch s of the inlier ratios. Default 1 (as learned).
        @param ratioThreshold r_thresh. Default 1 (no conditioning).
        @return the probability that a match of ratio r is an inlier. */
    double inlierProbability(double r, double alpha, double scale = 1, double ratioThreshold = 1) const;
    /** @brief inlierProbability of every ratio at once: the conditioning on r <= @p ratioThreshold is
        computed once for all of them.
        @param ratios the ratios.
        @param alpha the inlier rate.
        @param scale the stretch s of the inlier ratios (1: as learned).
        @param ratioThreshold r_thresh.
        @return P_in of each ratio, in order. */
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
    // CDFs in O(1), exactly (fitInlierRate's stretch search evaluates them up to ~500 times a call
    // at N_R = 20).
    std::vector<int> inlierCells_, outlierCells_;
    double stretchLo_ = 0.7, stretchHi_ = 2.5;
    bool shipped_ = false;  // a createDefault() instance, shared: not to be changed
};

/** @brief P_om: the distribution of the support of outlier models (Section V of
@cite Goshen2008BEEM).

Holds samples of the fraction of correspondences that support a 2-SIFT-NSC model fitted to two
wrong matches, beyond the two sampled correspondences themselves (they support their own model by
construction), recorded on unrelated image pairs. cdf() is the empirical CDF with one more
sample placed at the support limit, so P_om reaches 1 only at the limit or beyond.
*/
class CV_EXPORTS_W OutlierSupportDistribution {
public:
    /** @brief Builds the distribution from recorded support fractions.
        @param supportFractions chance-support fractions of outlier models, in [0, 1]. */
    CV_WRAP explicit OutlierSupportDistribution(const std::vector<float>& supportFractions);
    /** @brief The fractions shipped with the module for @p detector, learned on unrelated training
        pairs with that detector's keypoints (@ref beem_priors) at a threshold of 1.5 px.
        @param detector a PriorDetector. Default DETECTOR_SIFT.
        @return one shared instance per detector. */
    CV_WRAP static Ptr<OutlierSupportDistribution> createDefault(int detector = DETECTOR_SIFT);
    /** @brief Reads `outlier_support_fractions` from a FileStorage file.
        @param filename a file that save() or samples/beem_learn_prior wrote (YAML, XML or JSON, by
            extension); other nodes are ignored, so one file may hold a whole prior.
        @return the distribution; throws cv::Exception when the file cannot be opened or the node is
            missing or invalid. */
    CV_WRAP static Ptr<OutlierSupportDistribution> load(const String& filename);
    /** @brief Writes the fractions to a FileStorage file that load() reads.
        @param filename the file (YAML, XML or JSON, by extension). */
    CV_WRAP void save(const String& filename) const;
    /** @brief Writes `outlier_support_fractions` to an open FileStorage.
        @param fs the storage, open for writing. */
    void write(FileStorage& fs) const;
    /** @brief The recorded fractions, sorted. @return the samples. */
    CV_WRAP const std::vector<float>& samples() const { return samples_; }

    /** @brief P_om(fraction): probability that an outlier model has at most this fraction of chance
        supporters; 1 at and above @p supportLimit. The large-|C| form: see supportCdf().
        @param fraction a support fraction.
        @param supportLimit where P_om reaches 1 (BEEMParams::outlierSupportLimit, default 0.035).
        @return the empirical CDF, with one extra sample at @p supportLimit. */
    double cdf(double fraction, double supportLimit) const;

    /** @brief P_om for a finite set: the probability that an outlier model has at most @p supporters chance
        supporters among @p candidates correspondences. The learned fractions are taken as the
        rates of outlier models (with the one extra at @p supportLimit), and the count of a model
        of rate f is Binomial(candidates, f): for thousands of candidates this is cdf() of the
        fraction, for tens it is not, as two chance supporters out of 50 already pass a limit of
        0.035. It is 1 when even a model at the limit rate would have more supporters with
        probability below 1/1000, the finite-set form of the paper's "beyond the limit".
        @param supporters a count of chance supporters.
        @param candidates the correspondences they are counted among.
        @param supportLimit the rate where P_om reaches 1 (BEEMParams::outlierSupportLimit).
        @return P_om, in [0, 1]. */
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
@return P_q, in [0, 1].
*/
CV_EXPORTS double modelQuality(const OutlierSupportDistribution& pom, int bestSupport, int numCorrespondences,
                               int iterations, double supportLimit);

/** @brief P_om(N_best), the factor of modelQuality that does not change with I (0 when the best
model has no support beyond its sample). A search computes it again only when N_best changes.
@param pom P_om
@param bestSupport N_best, support of the best model
@param numCorrespondences N = |C|
@param supportLimit where P_om reaches 1 (BEEMParams::outlierSupportLimit)
@return P_om(N_best), in [0, 1]. */
CV_EXPORTS double bestModelPom(const OutlierSupportDistribution& pom, int bestSupport, int numCorrespondences,
                               double supportLimit);

/** @brief P_q = bestModelPom^I: 1 when P_om is 1, whatever I.
@param bestModelPom P_om(N_best), from bestModelPom()
@param iterations I, exploration samples drawn so far
@return P_q, in [0, 1]. */
CV_EXPORTS double modelQuality(double bestModelPom, int iterations);

/** @brief The stopping rule of Section VI of @cite Goshen2008BEEM.

The search ends once, in the last |C| - |S_best| exploration samples, S_best was not updated and P_q
was 1. Feed it one exploration sample at a time.
*/
class CV_EXPORTS BEEMTermination {
public:
    /** @brief A rule for a search over @p numCorrespondences correspondences, no sample recorded.
        @param numCorrespondences |C|. */
    explicit BEEMTermination(int numCorrespondences) : n_(numCorrespondences) {}
    /** @brief Records one exploration sample, after which S_best has @p bestSupport members and P_q is
        @p modelQuality; @p bestUpdated tells whether that sample (or the exploitation it led to)
        updated S_best.
        @param bestUpdated whether S_best changed with this sample.
        @param modelQuality P_q after the sample.
        @param bestSupport |S_best| after the sample. */
    void update(bool bestUpdated, double modelQuality, int bestSupport);
    /** @brief Whether the criterion is met.
        @return true once |C| - |S_best| samples in a row at P_q = 1 left S_best unchanged. */
    bool done() const { return stable_ > 0 && stable_ >= n_ - best_; }
    /** @brief Samples in a row without an update of S_best at P_q = 1.
        @return the count. */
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
