// This file is part of the beem module. See LICENSE and README.md at the top of the repository.
#ifndef OPENCV_BEEM_HPP
#define OPENCV_BEEM_HPP

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <type_traits>

#include "opencv2/beem/matching.hpp"
#include "opencv2/beem/prior.hpp"

/**
@defgroup beem Balanced Exploration and Exploitation Model search (BEEM)

Robust estimation of the fundamental matrix from SIFT correspondences, after L. Goshen and
I. Shimshoni, "Balanced Exploration and Exploitation Model Search for Efficient Epipolar Geometry
Estimation" @cite Goshen2008BEEM. The estimator uses the keypoints' scale and orientation (a
hypothesis from two SIFT correspondences @cite Lowe2004SIFT), each match's nearest/second-nearest
distance ratio (an inlier prior), and a search that balances global exploration, local exploration
around the best model and LO-RANSAC exploitation @cite Chum2003LORANSAC. It is meant for scenes
where the USAC estimators of cv::findFundamentalMat @cite Raguram2013USAC fail: few inliers
(10-30%) and most of them on a plane or in one small region.

Like PROSAC @cite Chum2005PROSAC, BEEM lets the quality of a match guide the sampling, but it draws
by an inlier probability learned from the ratio rather than in the ratio's order. This
implementation changes the paper's Algorithm 1 in a few places, each on by default and each with a
switch back to the paper's rule, among them: the final sweep runs only when the best support looks
degenerate (a homography test on the support, in the spirit of DEGENSAC @cite Chum2005DEGENSAC;
BEEMParams::sweepIfDegenerate), hypotheses after the best model is certain are screened by a
sequential probability ratio test @cite Matas2005SPRT (BEEMParams::screenLocalHypotheses), and
exploitation runs once per support set (BEEMParams::exploitSetsOnce).

The entry point is cv::findFundamentalMatBEEM, with cv::BEEMParams and cv::BEEMReport; its inputs
come from cv::beem::ratioMatch (descriptors) or cv::beem::fromKnnMatches (the output of
cv::DescriptorMatcher::knnMatch). The pages: @ref tutorial_table_of_content_beem,
@ref beem_migration, @ref beem_method, @ref beem_priors, @ref beem_benchmark, @ref beem_bad_input.

@{
  @defgroup beem_prior Inlier priors: ratio densities and the outlier-model support distribution
  @defgroup beem_geometry Minimal solvers and point generation used by the estimator
  @defgroup beem_data Two-view cases: descriptor matching and case files
@}
*/

namespace cv {
namespace beem {
class RatioPrior;
class OutlierSupportDistribution;
}  // namespace beem

//! @addtogroup beem
//! @{

/** @brief Parameters of findFundamentalMatBEEM.

Every constant of the paper @cite Goshen2008BEEM is a field; the defaults are the paper's unless
said otherwise. The defaults suit SIFT keypoints in images of a few hundred to a few thousand
pixels across; the threshold is the one to look at first (@ref tutorial_beem_two_view).
*/
struct CV_EXPORTS_W_SIMPLE BEEMParams {
    /** @brief Every field at its default (the value each field's description ends with). */
    CV_WRAP BEEMParams();

    /** @brief Sampson distance (px) @cite Hartley2004MVG under which a keypoint's centre point is
        consistent with a model.

        The three other points of a keypoint use `threshold * sqrt(s1 * s2)`, s1 and s2 half the
        KeyPoint::size of its two keypoints. Default 1.5. */
    CV_PROP_RW double threshold;
    /** @brief Confidence: a model is returned only when the probability P_q that it is not an
        outlier model reaches it.

        Also used in the standard RANSAC bound (eq. 1) @cite Fischler1981RANSAC that ends a search whose
        best model never reaches P_q = 1. Without a certain model (P_q < 1) after 100 global samples,
        the search also ends at eq. (1)'s bound for the smallest support whose P_q would be 1 (then
        no model it could return exists, with this confidence; BEEMReport::STOP_RANSAC_BOUND), and
        screens its global hypotheses by the sequential test @cite Matas2005SPRT against that
        support rate (BEEMReport::sprtRejections), so that random matches cost about what a
        solvable input of the same size does (@ref beem_bounded_cost). Default 0.99. */
    CV_PROP_RW double confidence;
    /** @brief Hard cap on all samples drawn (global, local exploration and exploitation). Default 10000. */
    CV_PROP_RW int maxIterations;
    /** @brief Seed of the estimator's own random generator; cv::theRNG() is not touched.

        Same seed and same input give the same output. Default 0. */
    CV_PROP_RW int randomSeed;
    /** @brief Correspondences with a distance ratio above it are not used (mask 0), r_thresh.
        Lowe's 0.8 @cite Lowe2004SIFT. Default 0.8. */
    CV_PROP_RW double ratioThreshold;
    /** @brief Offset l of the three extra points from the keypoint centre, in KeyPoint::size units:
        l = 7/8 * w/2 with OpenCV SIFT's descriptor window w = 4 bins * 3 sigma = 6 * size.
        Default 2.625. */
    CV_PROP_RW double pointOffset;
    /** @brief N_F, the largest sample of the exploitation (LO-RANSAC @cite Chum2003LORANSAC) inner
        sampling; local exploration draws N_F - 1 from the best support. Default 14. */
    CV_PROP_RW int maxInnerSample;
    /** @brief I_LO, exploitation iterations without improvement before leaving the state
        (LO-RANSAC @cite Chum2003LORANSAC). Default 10. */
    CV_PROP_RW int maxNoImprovement;
    /** @brief Support rate |S|/|C| above which a model cannot be an outlier model (the paper's 0.035).

        P_om = 1 once even an outlier model of this rate would have fewer chance supporters than
        the best model but for a 1/1000 chance (at large |C|, just above the rate; at small |C|,
        a few more supporters). A limit at the learned rates instead (the default P_om's largest is
        0.0084) lets small scenes reach P_q = 1 sooner, but with fewer successes: on the search's
        training sets (`beem_search_training --scale=12 --limit=`) 0.035 succeeds in 4478 of 4560
        runs in 110 samples on average, 0.02 in 4472 (65 samples), 0.012 in 4460 (60) and 0.0084 in
        4463 (59), the losses at N = 100 (no degeneracy 474 -> 464-473, a dominant plane 430 ->
        423-425 of 480). Default 0.035. */
    CV_PROP_RW double outlierSupportLimit;
    /** @brief N_R, the number of CDF equations of the inlier-rate least-squares fit, 1 to 10000.
        Default 20. */
    CV_PROP_RW int cdfPoints;
    /** @brief Lower bound on the inlier rate used in Bayes' rule, so that a collapsed alpha-hat
        cannot turn the priors off. At the default unrelatedInlierRate (the same 0.05) a call with
        an alpha-hat below it is not searched, so the floor acts only when that is lowered.
        Default 0.05. */
    CV_PROP_RW double minPriorInlierRate;
    /** @brief alpha-hat below which the two images are taken to be unrelated: no search, an empty
        Mat, BEEMReport::STOP_UNRELATED (0 turns the rule off).

        The paper (section 3.1) reads an alpha-hat close to zero as two images that are probably not
        related. Without this rule only P_q and the eight-inlier minimum stand between a chance model
        and the caller, and on unrelated pairs with repeated texture both let models through: on the
        prior's unrelated training pairs (beem::priorTrainingUnrelatedPairs, both directions, seeds
        0-9; `beem_search_training --real-pairs --unrelated=0`) the search returns a model in 26 of
        240 runs (board / rubberwhale1 with a support of 20 of 68, aero3 / squirrel_cls with 8-10 of
        65, building / starry_night), 20 before wholeSmallBestFit and the refinement's pencil for
        small supports; alpha-hat is at most 0.043 on those pairs, and with the rule no run returns
        a model. Only with ratios (the prior fit); set 0 to search every input (then also consider
        wholeSmallBestFit = false). A related pair whose alpha-hat collapses below it gets no model:
        the ORB prior on graf's ORB matches (alpha 0.21, alpha-hat 0.01); none of the SIFT prior's
        test pairs, clean or degraded. Default 0.05. */
    CV_PROP_RW double unrelatedInlierRate;
    /** @brief When the ratios do not fit the prior's mixture (a blurred or noisy pair shifts the
        inlier ratios up), fit a scale of the inlier ratio density together with alpha. Default true. */
    CV_PROP_RW bool adaptPrior;
    /** @brief Fit alpha by maximum likelihood of the two-component mixture of ratios instead of the
        paper's least squares.

        The outlier density fixed, the inlier density stretched over the prior's
        inlierStretchRange() with adaptPrior (beem::RatioPrior::fitInlierRateEM), instead of the least
        squares on cdfPoints CDF equations (beem::RatioPrior::fitInlierRate). Chosen on the SIFT
        prior's training warps, each image left out of the prior it is fitted with (@ref beem_priors):
        mean |alpha-hat - alpha|
        0.035 against 0.040 on sharp warps, 0.060 against 0.062 degraded, 0.23 against 0.36 tilted
        by 37-63 degrees, 0.11 against 0.15 tilted and degraded. Default true. */
    CV_PROP_RW bool inlierRateByLikelihood;
    /** @brief Most iterations minimising the Sampson error of the final rank-2 refit.

        They stop earlier
        once one lowers that error by less than a relative 1e-4. 0 to 1000. Default 5. */
    CV_PROP_RW int refineIterations;
    /** @brief Once P_q = 1, screen each hypothesis with a sequential probability ratio test before
        scoring it on all correspondences.

        Each hypothesis (of local exploration, and of the global samples that
        confirm a non-degenerate S_best, see sweepIfDegenerate) is tested by a sequential probability
        ratio test (Wald @cite Wald1947Sequential; the SPRT of Chum and Matas @cite Matas2005SPRT
        @cite Chum2008OptimalRANSAC) of its support rate against the bar of exploitation
        (the largest support local exploration has found) before scoring it on all
        correspondences. A hypothesis that would pass the bar is rejected with probability at most
        1/1000, and most of the |C| - |S_best| samples of the final phase are decided after a few
        correspondences instead of |C|. Default true. */
    CV_PROP_RW bool screenLocalHypotheses;
    /** @brief Run the exploitation state at most once on each support set.

        A run that reaches a set on
        which an earlier run of the search ended (I_LO inner samples in a row without improvement)
        stops there; that set is no larger than S_best. This counts I_LO per support set and search
        instead of per run, a change to Algorithm 1: there, each return to the set draws I_LO more
        inner samples from it. Most exploitation runs of the paper's rule climb back to S_best
        itself (measured at |C| = 183 and 49% inliers: 63% of the inner samples were drawn from a
        set already exploited), so this removes most of the exploitation work. Measured with and
        without: the same success on the accuracy tests, and on the chessboard rig 260 of 260 runs
        with 147.3 against 147.4 inliers on average. Default true. */
    CV_PROP_RW bool exploitSetsOnce;
    /** @brief Run the final sweep only when S_best is degenerate.

        Once P_q = 1, Algorithm 1 explores locally until |C| - |S_best| samples in a row (each a sample
        of S_best plus one correspondence from outside it) have not changed S_best. That sweep is what
        finds the inliers off a plane or off a small region, and it costs |C| hypotheses. With this on,
        it runs only while S_best looks degenerate (a dominant-plane test on the support, as DEGENSAC
        @cite Chum2005DEGENSAC tests its samples): a homography maps all but fewer than eight of its
        centres (within twice the threshold), or at least 85% of them and the others are no more than
        chance gives a wrong model (their P_om, as step 4 of Algorithm 1 computes it for a support,
        is below 1), or 85% of them lie in a region under 0.3 of the radius that holds 85% of C
        (BEEMReport::planarFraction, BEEMReport::supportSpread). An
        S_best that is neither is confirmed by global exploration instead, until eq. (1)'s bound for
        2-SIFT samples drawn by P_in (w = the share of the P_in mass that S_best holds), and the search
        ends there (BEEMReport::STOP_NOT_DEGENERATE); a new S_best is assessed again. While it is being
        confirmed, an exploitation run ends as soon as its support lies wholly inside S_best and is
        no larger (S_best's model found again). This is a change to Algorithm 1's stopping rule;
        false gives the paper's. Measured on the benchmark grid: the
        same success in every cell, and 2-6x less time from N = 300 up (at N = 10000, 70% inliers, 1359
        samples became 16); on the accuracy tests and the chessboard rig the same success. Default true. */
    CV_PROP_RW bool sweepIfDegenerate;
    /** @brief The share of |S| by which exploitation's support must grow to restart its count of I_LO
        samples without improvement (at least one member).

        A smaller gain is kept without restarting the count. In Algorithm 1 (and in LO-RANSAC
        @cite Chum2003LORANSAC) every gain restarts the count (0 gives that rule). At large
        |S| most gains are a few correspondences at the threshold's edge: on aloe at 1/2 scale
        (|C| = 3170) the run grew 2761 -> 2785 -> 2795 -> 2799 in 18 inner samples, 10 of them
        after the last gain; with 0.01 it ends at the same support after 11. Below 100 members
        every gain restarts the count, as in the paper. Default 0.01. */
    CV_PROP_RW double exploitationRestartGain;
    /** @brief Exploitation of a support S that is not degenerate also ends after this many inner
        samples in a row that settle back on S: each one's re-fitted support is S itself or, where
        exploitationRestartGain of |S| is more than one member, of a size within that gain of |S|.

        Such samples cannot restart the count of I_LO (maxNoImprovement), and after a few of them the
        others rarely do: S is then a fixed point of the re-fit. Only an S that is not degenerate
        ends this way (the test of sweepIfDegenerate, when the count is reached, and again whenever S
        has changed since): from a plane or a small region, later samples can still reach the
        inliers off it. This is a change
        to exploitation's rule; 0 gives the paper's (only I_LO samples without improvement end a
        run). Chosen on the 4560 training scenes of samples/beem_search_training (`--scale=12`):
        successes 4478 with 0, 4467 with 1 (10 of the 11 lost on repeated structure, whose wrong
        support is not degenerate either), 4477 with 2 or 3, 4480 with 4 or 6; mean samples per
        call on its set of easy scenes (N = 1000, 50-90% inliers) 15.5 with 0, 7.5, 8.4 and 9.5 with
        2, 3 and 4. 2 is the smallest value that loses nothing: measured again on 2026-12-22 (with
        qualityFromGlobalSamples) on those scenes with four sets of searches (`--search-seed=0`,
        7000, 13000, 29000), 17912 successes of 18240 with 2 against 17913 with 3 (repeated
        structure 1822 of 1920 with both), and 3-5% less time at 70% inliers (N = 1000-10000, the
        benchmark's scenes). On the accuracy table's repeated-structure set (a test set, checked
        after the choice) 19 of 20 runs succeed with 2 and 20 with 3. Default 2. */
    CV_PROP_RW int exploitationSettledSamples;
    /** @brief Count only global samples in the model quality P_q = P_om^I.

        Algorithm 1 counts every sample in I. A local sample is drawn from S_best itself (half of it
        and one correspondence from outside), so it is not an independent chance of an outlier
        model, yet each one lowered P_q: a model found early and kept fell below the return gate
        (P_q >= confidence) as the search went on, and raising maxIterations could turn a found,
        correct F into no model (at N = 100 and 10% inliers, 5 of 200 runs between 5000 and 20000
        iterations; none with this on). On the search's training sets (`beem_search_training
        --scale=12`, 2026-12-22) 4481 successes of 4560 against 4478, 6 runs without a model against
        8, 117 samples against 110 on average; the accuracy tests and their table unchanged; N = 100
        at 10% inliers, seeds 1-200 and 1000-1099 (not training sets, measured after the choice),
        257 of 300 against 249 without a plane and 259 against 258 with one. false gives the paper's
        count. Default true. */
    CV_PROP_RW bool qualityFromGlobalSamples;
    /** @brief While S_best has fewer than maxInnerSample members, local exploration also fits all of
        S_best and its extra correspondence (the four points of each, without the rank-2 constraint)
        and exploits that model when it has more support than S_best.

        A change to Algorithm 1, whose local sample holds half of S_best: on the small supports of
        a low-rate scene with small keypoints, fits on half of the set do not generalise, and S_best
        stops short of its inliers. Only from the 50th sample on (a search that has grown S_best
        past maxInnerSample by then does not need it), only in 2-SIFT searches, and not once S_best
        has been assessed degenerate (a plane or a small region), where whole fits also grew chance
        supports past the true one. Chosen on training data: at N = 100 and 10% inliers on scene seeds
        300000-300999 (which no test uses), 951 of 1000 successes against 904 without a plane,
        894 against 901 with one; on the search's training sets (`beem_search_training
        --scale=12`, search seeds 0, 7000, 13000 and 29000) 17938 of 18240 against 17925. With the
        refinement's pencil for small supports, added with it, the N = 100 training sets need about
        half the samples (no degeneracy 147 -> 69, a dominant plane 174 -> 108). With
        unrelatedInlierRate at 0, both rules also grow chance models on unrelated pairs with
        repeated texture (see there): turn this off too when searching every input. false gives
        the paper's local exploration (with planeAndParallax false too). Default true. */
    CV_PROP_RW bool wholeSmallBestFit;
    /** @brief Completes a small S_best off the plane of its members (plane and parallax, as
        DEGENSAC @cite Chum2005DEGENSAC does for a planar sample): the homography that holds most
        of them, four or more.

        Every F that holds a plane with homography H is [e']_x H, and two correspondences off the
        plane fix the epipole e'. A 2-SIFT local sample (half of S_best and one extra
        correspondence) cannot: the extra's four points lie a few pixels apart and fix e' along one
        line only, and a rank-2 least-squares fit of such a support can drop its members off the
        plane. With this on, a 2-SIFT search tries, once per S_best of fewer than 16 members (assessed
        degenerate, or smaller than maxInnerSample from the 50th sample on), the e' on which the
        lines of most correspondences off the plane meet (pairs among the first 16 of S_best's members
        off the plane and then of C \ S_best by P_in), and exploits that model when it has more support
        than S_best; the final refinement of such a support also tries the model of its own plane.
        A change to Algorithm 1 and to the refinement. Chosen on training data: at N = 100, 10%
        inliers and a dominant plane on scene seeds 300000-300999 (which no test uses) 983 of 1000
        successes against 894 without, 962 against 951 without a plane; on the search's training
        sets (`beem_search_training --scale=12`, search seeds 0, 7000, 13000 and 29000) 18026 of
        18240 against 17938 (the dominant-plane set at N = 100 1830 of 1920 against 1745), none
        lower; on the prior's unrelated training pairs with unrelatedInlierRate 0, chance models
        in 26 of 240 runs, as without it (and as with wholeSmallBestFit false). The epipoles tried are counted
       on at most 64 candidates, which bounds the cost on random matches at large N. false gives the paper's
       local exploration (with wholeSmallBestFit false). Default true. */
    CV_PROP_RW bool planeAndParallax;
    /** @brief Completes an S_best that looks like two planes off the first (as planeAndParallax does
        for a small one) before confirming it.

        Wrong matches on a plane's repeated texture join a point to a copy of its match one period
        away: they lie on a second homography, and with the plane's right matches they make one
        F (its epipole where the lines joining each match to its copy meet). Such an S_best reaches
        P_q = 1 and is not degenerate, and the global samples that confirm it rarely draw a pair of
        right matches whose 2-SIFT model reveals the larger true support. With this on, an S_best
        that is not degenerate, of which a plane holds half or more and a second homography half
        or more of the members off that plane and at least five of them (any four lie on a
        homography), these fewer than a support no chance model has (P_om < 1 for their count),
        is completed off its plane once before it is confirmed, as planeAndParallax completes a
        small one (the homography that holds most of S_best, and the e' on which the lines of most
        correspondences off it meet, among its members off the plane and then C \ S_best by P_in),
        and the completion is exploited when its model has more support than S_best. A change to
        Algorithm 1; only in 2-SIFT searches, with planeAndParallax and sweepIfDegenerate. Chosen
        on training data (`beem_search_training --scale=12`, search seeds 0, 7000, 13000 and 29000):
        18086 of 18240 successes against 18026 (repeated structure 1879 of 1920 against 1822, none
        lower), with location twins (`--twins=0.12`) 18068 against 18019. A variant without the
        second-plane test (a plane of half of S_best, and fewer members off it than P_om = 1 needs)
        reached 18096, at 1.5 times the time or more of the benchmark's N = 300, 10% inlier,
        dominant-plane cell, where this rule's completion adds no instructions on the benchmark's
        scenes (12% on other scenes of that cell, seeds 300000-300049). The second-plane test
        itself adds 1-3% to a call at N = 300 with a dominant plane, at most 1.5% elsewhere; see
        @ref beem_method for its effect on the test sets. false gives confirmation by global samples
        alone. Default true. */
    CV_PROP_RW bool completeTwoPlanes;
    /** @brief While a small S_best is confirmed, also exploits the global hypotheses whose support
        chance would hardly give, not only the one with the largest support so far.

        Algorithm 1 exploits a hypothesis only when its support is the largest of its state. The
        supports of global hypotheses are raw 2-SIFT supports, a few members even for a sample of
        two right matches, and the one that produced S_best may have been a sample whose model
        happened to generalise well. While a non-degenerate S_best is confirmed by global samples
        (sweepIfDegenerate), a right hypothesis of a larger, different model then may not beat
        that bar: with every confirming hypothesis exploited, 36 of the 81 exploitations that grew
        S_best on the training sets (search seed 0) came from hypotheses whose raw supports, of
        3-18 members, were below it. With this on, a confirming hypothesis whose support has
        P_om >= 0.99 (at most one chance model in 100 has as many supporters) and lies less than
        90% inside S_best is exploited too, while S_best has fewer than 64 members (it must still
        pass the sequential test of screenLocalHypotheses against the largest support, as every
        confirming hypothesis does); so is one of the global samples that globalSamplesInSweep
        draws in a degenerate S_best's sweep, whatever the size of S_best. A change to
        Algorithm 1, chosen on training data (`beem_search_training --scale=12`, search seeds 0,
        7000, 13000 and 29000): 18107 of 18240 successes against 18086 (repeated structure 1896 of
        1920 against 1879, none lower); exploiting every confirming hypothesis gave the same at
        16-48% more instructions a call at N = 300-3000 and 10-20% inliers. Its cost
        (instructions, the benchmark's scenes): 13% more a call at N = 300, 10% inliers and a
        dominant plane, 0-3% at N = 100-300 and 10-20% inliers otherwise, none at N >= 1000 or at
        40-70% inliers; see @ref beem_method for its effect on the test sets. Default true. */
    CV_PROP_RW bool exploitUnlikelySupports;
    /** @brief Until S_best is confirmed, does not exploit a global hypothesis whose support chance
        gives.

        Algorithm 1 exploits a global hypothesis whenever its support is the largest of the global
        state. At large |C| the first samples' raw 2-SIFT supports are often those of chance
        models, of three or four members, and each is still the largest so far: its exploitation
        draws up to I_LO inner samples, each scored on all of C, and creeps up by a member or two
        (at N = 10000 and 10% inliers, on one scene of the benchmark's ten, runs of 13 and 10
        samples from supports of 3 and 4: the search took 53 samples, 26 with this rule). With
        this on, before P_q = 1 a global hypothesis of 3-7 supporters (more than its own two, fewer
        than the eight-point minimum) whose P_om is under 0.9 (more than one chance model in ten
        has as many supporters) is neither exploited nor taken as the global state's largest
        (BEEMReport::chanceSupports counts them). Up to |C| of about 330 P_om(3) is 0.9 or more,
        and nothing changes. A support of two (P_om 0 at any |C|) is exploited as before: its run
        is one refit, and at small |C| it pays (skipped too, the dominant-plane training set at
        N = 100 took 104.7 samples a search instead of 89.3). 2-SIFT searches only. A change to
        Algorithm 1, chosen on training data (`beem_search_training --scale=12`, search seeds 0,
        7000, 13000 and 29000): 18108 of 18240 successes, as without it, in fewer samples at
        N = 1000 (several regions 49.8 a search instead of 53.0); with a bar of 0.95 (which P_om(3)
        at |C| = 150 is under) 18100, with 0.99 18092; the location twins (18088) and the prior's
        real training pairs unchanged. On the benchmark's scenes (instructions a call, callgrind)
        at 10% inliers: N = 10000 -32% (-24% with a dominant plane), N = 3000 -10% (+2%),
        N = 1000 -2% (-3%); at 20%: N = 10000 -3% (-9%), N = 3000 -13% (+1%), N = 1000 -1% (-9%);
        0-3% less at 40% and 70%, nothing at N <= 300. Of 160 searches of the benchmark's grid
        (N = 100-3000, seeds 1-5) 16 draw other samples, most of them fewer, and none returns
        another F or inlier count. See @ref beem_method for its effect on the test sets. Default
        true. */
    CV_PROP_RW bool skipChanceSupports;
    /** @brief While a degenerate S_best is swept at P_q = 1 (sweepIfDegenerate), draws every
        other sample globally, until the global samples reach eq. (1)'s bound at S_best's share of
        the P_in mass.

        In Algorithm 1, at P_q = 1 every sample is local: half of S_best and one correspondence
        outside it, which finds the inliers off a plane or a small region that holds S_best. But a
        degenerate S_best need not be part of the right model: a plane of repeated texture, or
        wrong matches gathered in one region, is a large support that chance could not give (P_om
        = 1), and local samples drawn from it do not leave it. A non-degenerate S_best is confirmed
        by global samples up to that bound (sweepIfDegenerate); with this on, a degenerate one gets
        the same global samples, interleaved with the sweep's local ones, and their hypotheses are
        treated as confirming ones (S_best's own model found again, 90% inside it, is not
        exploited; exploitUnlikelySupports applies, whatever the size of S_best; a run ends inside
        S_best). The sweep's local samples end the search as before, after |C| - |S_best| samples
        without an update. A change to Algorithm 1, chosen on training data
        (`beem_search_training --scale=12`, search seeds 0, 7000, 13000 and 29000): 18140 of 18240
        successes against 18107 (repeated structure 1918 of 1920 against 1895, the dominant plane
        at N = 100 1840 against 1831; one set lower, the dominant plane at N = 300, 1908 against
        1909), with location twins 18108 against 18087. Its cost (instructions a call, the
        benchmark's scenes): from -8.9% (N = 100, 20% inliers, a dominant plane) to +1.4% (N = 300,
        20%, a plane), none without a plane; see @ref beem_method for its effect on the test sets.
        false gives the paper's sweep. Default true. */
    CV_PROP_RW bool globalSamplesInSweep;
    /** @brief Counts the correspondences at the same two keypoint locations once.

        SIFT gives a keypoint one copy per dominant orientation of its neighbourhood (another angle,
        the same location and size), and when two such keypoints correspond, their copies match each
        other too: right matches and wrong ones alike, since a wrong match joins two places that look
        alike, and so do their other orientations. On the prior's real training pairs 9-14% of the
        usable matches are such twins, on the chessboard rig's pairs 8-21%, as many among the wrong
        matches as among the right ones; the prior's unrelated pairs, from which P_om is learned, have
        1.7%. A twin of a sample's match supports the sample's model wherever the match does, so
        with twins a chance model's support grows past what P_om expects of it, and P_q trusts it.
        With this on, the search sees one correspondence per location pair, the one of smallest
        ratio, and the mask gives the others its value (BEEMReport::sameLocation); the prior fit
        reads them all, as the prior's densities were learned from SIFT's matches, twins included.
        Without twins nothing changes. A change to the paper's C. Chosen on training data: on the search's
        training sets with twins added at the real pairs' share (`beem_search_training --scale=12
        --twins=0.12`, beem::addLocationTwins; search seeds 0, 7000, 13000 and 29000) 18019 of
        18240 successes and 108 samples a search on average, against 17646 and 295 without the rule
        (18026 and 96 without twins); the one of smallest ratio rather than the first stands for its
        location: 18019 against 17991. false gives the paper's rule: every correspondence counts.
        Default true. */
    CV_PROP_RW bool countLocationsOnce;

    /** @brief The detector of the keypoints and descriptors (a beem::PriorDetector:
        beem::DETECTOR_SIFT, DETECTOR_ORB or DETECTOR_AKAZE), whose shipped priors are used where
        ratioPrior or outlierSupport is empty.

        The ratios of binary descriptors (Hamming distance) are distributed otherwise than SIFT's,
        and their keypoints' chance supports too: @ref beem_priors_per_detector has both, and what a
        mismatched prior costs. Default beem::DETECTOR_SIFT. */
    CV_PROP_RW int detector;

    /** @brief Ratio densities; empty (the default) means the shipped prior of `detector`
        (beem::RatioPrior::createDefault(detector)).

        beem::RatioPrior::load reads one that samples/beem_learn_prior learned
        (@ref beem_priors_calibration). In Python: setRatioPrior() and usedRatioPrior(). Default
        empty. */
    Ptr<beem::RatioPrior> ratioPrior;
    /** @brief P_om; empty (the default) means the shipped distribution of `detector`
        (beem::OutlierSupportDistribution::createDefault(detector)).

        beem::OutlierSupportDistribution::load reads it from the same file as the ratio densities.
        In Python: setOutlierSupport() and usedOutlierSupport(). Default empty. */
    Ptr<beem::OutlierSupportDistribution> outlierSupport;

    /** @brief Sets ratioPrior (Python's way to it: the binding cannot hand out an empty Ptr).
        @param prior the ratio densities; empty for the shipped prior of `detector`. */
    CV_WRAP void setRatioPrior(const Ptr<beem::RatioPrior>& prior) { ratioPrior = prior; }
    /** @brief Sets outlierSupport.
        @param pom the distribution; empty for the shipped one of `detector`. */
    CV_WRAP void setOutlierSupport(const Ptr<beem::OutlierSupportDistribution>& pom) { outlierSupport = pom; }
    /** @brief The ratio densities a call with these parameters uses.
        @return ratioPrior, or when it is empty the shipped prior of `detector`; never empty. */
    CV_WRAP Ptr<beem::RatioPrior> usedRatioPrior() const;
    /** @brief The P_om a call with 2-SIFT samples uses.
        @return outlierSupport, or when it is empty the shipped one of `detector`. */
    CV_WRAP Ptr<beem::OutlierSupportDistribution> usedOutlierSupport() const;
};

/** @brief What findFundamentalMatBEEM did: the counts of each state of the search, the prior fit,
whether the support is degenerate, and each stage's time. */
struct CV_EXPORTS_W_SIMPLE BEEMReport {
    /** @brief An empty report: every count 0, priorScale 1, sampleKind SAMPLE_2SIFT, stopReason
        STOP_NONE, modelFound false. */
    CV_WRAP BEEMReport();
    /** @brief Why the search stopped (BEEMReport::stopReason). */
    enum StopReason {
        STOP_NONE = 0,            //!< the search did not run (too few usable correspondences)
        STOP_CONVERGED = 1,       //!< the paper's criterion: |C| - |S_best| samples without update at P_q = 1
        STOP_RANSAC_BOUND = 2,    //!< eq. (1) for 2-SIFT samples, at S_best's or a certain model's rate
        STOP_MAX_ITERATIONS = 3,  //!< BEEMParams::maxIterations samples were drawn
        STOP_NOT_DEGENERATE = 4,  //!< P_q = 1 and S_best is not degenerate (BEEMParams::sweepIfDegenerate)
        STOP_UNRELATED = 5        //!< no search: alpha-hat < BEEMParams::unrelatedInlierRate
    };
    /** @brief The hypotheses the search drew (BEEMReport::sampleKind). */
    enum SampleKind {
        SAMPLE_2SIFT = 0,  //!< hypotheses from two SIFT correspondences (keypoints with size and angle)
        SAMPLE_POINTS = 1  //!< hypotheses from seven point correspondences (points only, or keypoints
                           //!< without orientation or size)
    };
    CV_PROP_RW int sampleKind;              //!< the SampleKind of the search's samples
    CV_PROP_RW int iterations;              //!< all samples drawn
    CV_PROP_RW int globalExplorations;      //!< global exploration samples (the paper's parenthesised count)
    CV_PROP_RW int localExplorations;       //!< local exploration samples
    CV_PROP_RW int exploitations;           //!< times the exploitation state was entered
    CV_PROP_RW int sprtRejections;          //!< hypotheses rejected early by the sequential test
    CV_PROP_RW int chanceSupports;          //!< chance supports not exploited (skipChanceSupports)
    CV_PROP_RW double estimatedInlierRate;  //!< alpha-hat from the prior fit; -1 without ratios (no prior)
    CV_PROP_RW double priorScale;           //!< scale of the inlier ratio density (1 = as learned)
    CV_PROP_RW double priorFitResidual;     //!< RMS residual of the CDF fit
    CV_PROP_RW int usedCorrespondences;     //!< |C|: correspondences with ratio <= ratioThreshold
    CV_PROP_RW int bestSupport;             //!< |S_best| at the end of the search (all four points)
    CV_PROP_RW int inliers;                 //!< non-zero entries of the returned mask
    CV_PROP_RW double modelQuality;         //!< P_q of the best model when the search stopped
    CV_PROP_RW int stopReason;              //!< a StopReason
    CV_PROP_RW bool modelFound;             //!< false when an empty Mat was returned
    /** @brief The largest share of S_best's centres (a random subset of up to 128) that one
        homography maps within twice the threshold: near 1 when F rests on one plane and is not
        unique (the dominant-plane case of DEGENSAC @cite Chum2005DEGENSAC).

        Centres on one line in each view (within twice the threshold) count as mapped: no four of
        them determine a homography, but one maps them. Below 0.25 of the subset the homography's
        share is that of its best four-point fit, without the least-squares refit of larger shares;
        no verdict depends on a share that low. */
    CV_PROP_RW double planarFraction;
    /** @brief The radius around their median that holds 85% of S_best's centres (view 1; of its
        first 128 members, as planarFraction), over the same radius for the first 128 of C (a random
        subset: C is in random order): small when S_best sits in one region. */
    CV_PROP_RW double supportSpread;
    /** @brief Fewer than 8 members off the plane, planarFraction >= 0.85 with no more members off
        the plane than chance gives (P_om < 1), or supportSpread < 0.3: S_best alone may not
        determine F.

        False does not prove the scene has depth. When every match is on one plane (graf1 /
        graf3), the search keeps the epipole of the family F = [e']x H that also holds the most
        wrong matches, and those keep planarFraction at 0.70-0.91: degenerateSupport was true in
        2 of 10 seeds there. planarFraction alone does not tell such a scene from one with depth:
        on aloe (a scene with depth, whose F is found) 80-86% of the inliers are within 3 px of
        one homography. */
    CV_PROP_RW bool degenerateSupport;
    // The time of each stage of the call, in milliseconds (cv::getTickCount).
    CV_PROP_RW double priorTime;   //!< ms: the inlier-rate fit and P_in of every correspondence
    CV_PROP_RW double pointsTime;  //!< ms: the four points of every keypoint
    CV_PROP_RW double searchTime;  //!< ms: the search of Algorithm 1, with the scorer's set-up
    CV_PROP_RW double refineTime;  //!< ms: the final rank-2 refit
    /** @brief Correspondences left out as copies of an earlier one (the same keypoints, location,
        size and angle, in both images).

        The result is that of the input without them, and the mask gives each copy the value of the
        correspondence it copies. */
    CV_PROP_RW int duplicates;
    /** @brief Correspondences left out because another one at the same two locations stands for them
        (BEEMParams::countLocationsOnce): keypoints with another size or angle, or, in the points-only
        overload, the same points.

        The mask gives each the value of the one that stands for it. 0 with countLocationsOnce
        false. */
    CV_PROP_RW int sameLocation;
};

/** @brief Estimates the fundamental matrix from SIFT correspondences with BEEM.

The method of Goshen and Shimshoni @cite Goshen2008BEEM, with the changes that BEEMParams lists.

@param keypoints1 keypoints of the first image; keypoints1[i] corresponds to keypoints2[i].
       KeyPoint::pt, KeyPoint::size (diameter, px) and KeyPoint::angle (degrees) are used.
@param keypoints2 keypoints of the second image, same length.
@param ratios N distance ratios (nearest / second-nearest descriptor distance) in [0, 1], CV_32F or
       CV_64F. Correspondences above BEEMParams::ratioThreshold are not used.
@param mask optional N x 1 CV_8U output, 1 for the inliers of the returned model (centre point
       within BEEMParams::threshold, Sampson distance), like cv::findFundamentalMat's. Default
       noArray() (not written).
@param params the parameters. Default BEEMParams() (every field at its default).
@return a 3x3 CV_64F rank-2 F with x2^T F x1 = 0, or an empty Mat (mask all zeros) when there are
        fewer than eight usable correspondences (the search does not run), or no model with support
        above chance (P_q below BEEMParams::confidence, or fewer than 8 inliers, the eight-point
        minimum, in the mask). BEEMReport::degenerateSupport says when F is not unique (S_best on
        one plane, on one line or in one small region).

Bad input (sizes that differ, ratios outside [0, 1] or NaN, non-finite coordinates, sizes or angles,
negative size, an invalid BEEMParams field) throws cv::Exception naming the argument.
Correspondences that repeat an earlier one (the same keypoints in both images) are left out, and
the mask gives them their original's value (BEEMReport::duplicates); so are, by default, all but
one of those at the same two locations with other sizes or angles (BEEMParams::countLocationsOnce,
BEEMReport::sameLocation). Every case, with what it gets:
@ref beem_bad_input. The function is reentrant: calls from several threads at once give the results
of the same calls one after another. Each calling thread keeps its two largest buffers (the four
points of every usable correspondence and their single-precision copy, 156 bytes a correspondence:
16 MB at 100000) from call to call until it ends, so that repeated calls do not touch fresh memory
(page faults cost a call at |C| = 8261 30% of its time).

Keypoints without orientation or size: a correspondence whose keypoint (in either image) has
KeyPoint::angle < 0 (OpenCV's -1, "not computed") or KeyPoint::size <= 0 has no SIFT points. If any
used correspondence (ratio <= BEEMParams::ratioThreshold) lacks them, the whole call runs as the
points-only overload below on the keypoint centres, with the ratios as the prior
(BEEMReport::sampleKind = SAMPLE_POINTS); otherwise every hypothesis is a 2-SIFT one (SAMPLE_2SIFT).
*/
CV_EXPORTS_W Mat findFundamentalMatBEEM(const std::vector<KeyPoint>& keypoints1,
                                        const std::vector<KeyPoint>& keypoints2, InputArray ratios,
                                        OutputArray mask = noArray(),
                                        const BEEMParams& params = BEEMParams());

/** @overload
@brief Estimates the fundamental matrix from SIFT correspondences with BEEM, and reports what the
search did.

In Python this overload is findFundamentalMatBEEMWithReport, so that `params` can be passed by
keyword there and here alike.
@param keypoints1 keypoints of the first image; keypoints1[i] corresponds to keypoints2[i].
@param keypoints2 keypoints of the second image, same length.
@param ratios N distance ratios in [0, 1], CV_32F or CV_64F.
@param mask optional N x 1 CV_8U output, 1 for the inliers of the returned model; noArray() for none.
@param params the parameters (BEEMParams() for the defaults).
@param report output: the counts, the prior fit, the degeneracy measures and the stage times.
@return F as the overload above returns it.
*/
CV_EXPORTS_AS(findFundamentalMatBEEMWithReport)
Mat findFundamentalMatBEEM(const std::vector<KeyPoint>& keypoints1, const std::vector<KeyPoint>& keypoints2,
                           InputArray ratios, OutputArray mask, const BEEMParams& params,
                           CV_OUT BEEMReport& report);

/** @overload
@brief The shape of cv::findFundamentalMat(points1, points2, method, ransacReprojThreshold,
confidence, maxIters, mask): the other parameters keep their defaults.
@param keypoints1 keypoints of the first image; keypoints1[i] corresponds to keypoints2[i].
@param keypoints2 keypoints of the second image, same length.
@param ratios N distance ratios in [0, 1], CV_32F or CV_64F.
@param threshold BEEMParams::threshold (px; findFundamentalMat's ransacReprojThreshold).
@param confidence BEEMParams::confidence.
@param maxIters BEEMParams::maxIterations.
@param mask optional N x 1 CV_8U output, 1 for the inliers of the returned model. Default noArray().
@return F as the first overload returns it.
*/
CV_EXPORTS_W Mat findFundamentalMatBEEM(const std::vector<KeyPoint>& keypoints1,
                                        const std::vector<KeyPoint>& keypoints2, InputArray ratios,
                                        double threshold, double confidence, int maxIters,
                                        OutputArray mask = noArray());

/** @brief Estimates the fundamental matrix from point correspondences alone with BEEM's search.

The search of the keypoint overload with point samples: global exploration draws seven
correspondences by P_in (the seven-point algorithm @cite Hartley2004MVG), local exploration at least
six of S_best plus one from outside it, exploitation's inner samples at least seven; the stopping
bound of eq. (1) is for seven-point samples (w^7). With BEEMParams::sweepIfDegenerate, S_best at P_q
= 1 is confirmed by global samples whether it is degenerate or not (a local sample of six coplanar
points and one other cannot leave the plane); the search ends after Algorithm 1's |C| - |S_best|
samples without an update of S_best, or, for an S_best that is not degenerate, at eq. (1)'s bound if
that comes first. Consistency is the centre test (Sampson distance under BEEMParams::threshold). The
learned P_om (BEEMParams::outlierSupport) describes chance supports of 2-SIFT hypotheses, not of
seven-point ones, and is not used: a model is trusted (P_om = 1) only once its support beyond its
seven sample members exceeds the rate BEEMParams::outlierSupportLimit but for a 1/1000 binomial
chance (below that, P_om is the binomial CDF at that rate). The final refit has no four-point start.
BEEMParams::pointOffset is not used.

@param points1 N points of the first image: N x 2 or N x 1 2-channel (or 1 x N 2-channel) CV_32F or
       CV_64F, or std::vector<Point2f> / std::vector<Point2d>, as for cv::findFundamentalMat.
@param points2 the N corresponding points of the second image, same layout.
@param ratios optional N distance ratios as in the keypoint overload (the prior, and
       BEEMParams::ratioThreshold applies). noArray() means no prior: every correspondence is used and
       equally likely an inlier (BEEMReport::estimatedInlierRate = -1).
@param mask optional N x 1 CV_8U output, 1 for the inliers of the returned model. Default noArray()
       (not written).
@param params the parameters. Default BEEMParams(); BEEMParams::pointOffset and
       BEEMParams::outlierSupport are not used.
@return a 3x3 CV_64F rank-2 F with x2^T F x1 = 0, or an empty Mat (mask all zeros) when there are
        fewer than eight usable correspondences (the search does not run: a model needs eight
        inliers) or no model with support above chance.

Points of different counts or of another layout or depth, ratios of another length, and non-finite
coordinates or ratios throw cv::Exception naming the argument. Correspondences of the same two
points (keypoint twins, or copies: points cannot tell them apart) count once, the one of smallest
ratio, and the mask gives the others its value (BEEMParams::countLocationsOnce,
BEEMReport::sameLocation).
*/
CV_EXPORTS_W Mat findFundamentalMatBEEM(InputArray points1, InputArray points2, InputArray ratios,
                                        OutputArray mask = noArray(),
                                        const BEEMParams& params = BEEMParams());

/** @overload
@brief Estimates F from point correspondences alone, and reports what the search did
(BEEMReport::sampleKind = SAMPLE_POINTS).

In Python: findFundamentalMatBEEMWithReport.
@param points1 N points of the first image (N x 2, N x 1 2-channel, or a vector of points).
@param points2 the N corresponding points of the second image, same layout.
@param ratios optional N distance ratios; noArray() for no prior.
@param mask optional N x 1 CV_8U output, 1 for the inliers of the returned model; noArray() for none.
@param params the parameters (BEEMParams() for the defaults).
@param report output: the counts, the prior fit, the degeneracy measures and the stage times.
@return F as the points-only overload above returns it.
*/
CV_EXPORTS_AS(findFundamentalMatBEEMWithReport)
Mat findFundamentalMatBEEM(InputArray points1, InputArray points2, InputArray ratios, OutputArray mask,
                           const BEEMParams& params, CV_OUT BEEMReport& report);

/** @overload
@brief For cv::Mat (and cv::Mat_) points, which also convert to std::vector<KeyPoint> (through
Mat's conversion operator) and would make the call ambiguous; forwards to the InputArray overload.
@tparam M cv::Mat or a class derived from it (cv::Mat_).
@param points1 N points of the first image, N x 2 or N x 1 2-channel, CV_32F or CV_64F.
@param points2 the N corresponding points of the second image, same layout.
@param ratios optional N distance ratios; noArray() for no prior.
@param mask optional N x 1 CV_8U output, 1 for the inliers. Default noArray() (not written).
@param params the parameters. Default BEEMParams().
@return F as the points-only overload returns it.
*/
template <typename M, typename = typename std::enable_if<std::is_base_of<Mat, M>::value>::type>
inline Mat findFundamentalMatBEEM(const M& points1, const M& points2, InputArray ratios,
                                  OutputArray mask = noArray(), const BEEMParams& params = BEEMParams()) {
    return findFundamentalMatBEEM(_InputArray(points1), _InputArray(points2), ratios, mask, params);
}

/** @overload
@brief For cv::Mat (and cv::Mat_) points; also fills @p report.
@tparam M cv::Mat or a class derived from it (cv::Mat_).
@param points1 N points of the first image, N x 2 or N x 1 2-channel, CV_32F or CV_64F.
@param points2 the N corresponding points of the second image, same layout.
@param ratios optional N distance ratios; noArray() for no prior.
@param mask optional N x 1 CV_8U output, 1 for the inliers; noArray() for none.
@param params the parameters (BEEMParams() for the defaults).
@param report output: what the search did.
@return F as the points-only overload returns it.
*/
template <typename M, typename = typename std::enable_if<std::is_base_of<Mat, M>::value>::type>
inline Mat findFundamentalMatBEEM(const M& points1, const M& points2, InputArray ratios, OutputArray mask,
                                  const BEEMParams& params, BEEMReport& report) {
    return findFundamentalMatBEEM(_InputArray(points1), _InputArray(points2), ratios, mask, params, report);
}

//! @}
}  // namespace cv

#include "opencv2/beem/geometry.hpp"
#include "opencv2/beem/prior.hpp"
#include "opencv2/beem/two_view_case.hpp"

#endif  // OPENCV_BEEM_HPP
