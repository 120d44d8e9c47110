// This file is part of the beem module. See README.md at the top of the repository.
#include "beem_search.hpp"

#include "plane_parallax.hpp"
#include "precomp.hpp"

namespace cv {
namespace beem {
namespace detail {

namespace {
// The sequential test of local hypotheses: a model that would pass the bar is wrongly rejected with
// probability at most 1/1000, whatever the assumed support rate delta of a failed hypothesis.
const double kSprtLogA = 6.907755;  // log(1000)

// delta only sets how fast the test decides, and what a hypothesis it lets through costs: a full
// count of |C|. So the indifference zone (delta, epsilon) narrows as |C| grows: delta = epsilon / 2
// up to |C| = 300, rising on a log scale to 0.65 epsilon at |C| = 3000. Measured on the benchmark
// scenes against fixed 0.5, fixed 0.65 and a rate learned from the first correspondences of each
// test (Chum and Matas): at |C| = 150 0.65 was 2-6% slower than 0.5, at |C| = 6600 11% faster,
// and the learned rate was slower than both.
// The share of a hypothesis's support inside S_best from which it is taken for S_best's own model.
const double kSameModelShare = 0.9;

// BEEMParams::exploitUnlikelySupports: the P_om from which a confirming hypothesis's support counts
// as unlikely by chance (one chance model in 100 reaches it; 0.94 gave the same successes on the
// training sets), and the S_best below which the rule runs. The training sets' gains (18107 of
// 18240 against 18086) all came below 64 members, with or without the bound; without it an
// S_best of hundreds (70% inliers) also exploited hypotheses of its own model whose support was
// a little less than 90% inside it: one more exploitation in 3 of the benchmark's 10 scenes at
// N = 300 and 70% inliers, 3.3% more instructions a call there. Below 32 members: 18097. Half of
// I_LO for the runs this rule alone starts gave 18107 too, and 8% more instructions than without
// the rule at N = 300, 10% inliers and a dominant plane instead of 13%: less than it would cost to
// read, and not kept.
const double kUnlikelySupportPom = 0.99;
const size_t kUnlikelySupportBest = 64;

// BEEMParams::skipChanceSupports: the P_om under which a global hypothesis's support is one that
// chance gives (more than one chance model in ten has as many supporters), and the largest support
// the rule looks at (fewer than the eight-point minimum). On the training sets 0.8 and 0.9 gave
// the same successes (18108 of 18240), 0.9 in fewer samples at N = 1000; 0.95, which P_om(3) at
// |C| = 150 is under (0.949), 18100 (repeated structure at N = 300 7 fewer), and 0.99 18092.
const double kChanceSupportPom = 0.9;
const int kChanceSupportMax = 7;

double sprtBadFraction(int n) {
    const double t = std::min(1.0, std::max(0.0, std::log10(n / 300.0)));
    return 0.5 + 0.15 * t;
}

// The global samples after which a search whose best model is not yet certain (P_q < 1) looks up
// the support a certain model needs (a bisection over P_om: at |C| = 100000 it costs ~15 ms, which a
// search that succeeds at once should not pay). At |C| >= 100 the bound of eq. (1) for that
// support is above 100 samples, so the lookup never comes too late for it.
const int kCertainSupportLookup = 100;

// The sample from which local exploration also fits a small S_best whole
// (BEEMParams::wholeSmallBestFit): a search that has not grown S_best past N_F by then is stuck on a
// small support. Sooner, the whole fits also ran in searches that were about to grow S_best by
// themselves: from the first sample, 15% more samples at N = 300 and 10% inliers (417 against 363
// over the benchmark's ten scenes) and 10% more instructions. On the training sets
// (beem_search_training --scale=12, four search seeds) after 0, 50, 100 and 200 samples: 17930,
// 17938, 17926 and 17927 of 18240; at N = 100 and 10% inliers on seeds 300000-300299, 286, 287,
// 283 and 282 of 300 without a plane, 271, 271, 273 and 273 with one; on seeds 300000-300999
// after 0 and 50 samples 941 and 951 of 1000 without a plane, 888 and 894 with one (904 and 901
// without whole fits).
const int kWholeFitAfter = 50;

// The supports that are completed off their plane (BEEMParams::planeAndParallax), and the
// candidates whose pairs fix the epipoles tried. At N = 100 and 10% inliers with a plane (scene seeds
// 300000-300999, which no test uses) 941 of 1000 successes for assessed degenerate supports alone,
// 978 with the small ones from kWholeFitAfter on as well. Below 16 members the training sets
// (beem_search_training --scale=12, search seed 0) gave 4512 of 4560, below 64 4525, but at twice the
// time on the sets at N = 100 and N = 300 with a plane (0.22 -> 0.45 ms, 0.41 -> 0.81), and twice the
// instructions on the benchmark's cell at N = 100, 20% inliers and a plane: the completion ran on
// most of the supports that chance grew past 16 (these counts were taken before the candidates
// were read from the C \ S_best of an S_best updated in the same sample: with that, 983 and 962
// of the cell scenes below, 18026 training scenes). Pairs among the first 16, 24 and 32 candidates:
// 980, 981 and 978 of the 1000 cell scenes, 961, 958 and 958 without a plane, 4510, 4510 and 4512
// training scenes; 16 has a quarter of 32's pairs, which were 46% of a call's instructions on a
// fast N = 100 search (scene seed 1, no plane). The other candidates only count for the pairs'
// epipoles, up to kParallaxCandidates of them: at N = 100 (|C| of 40-60) all of C \ S_best, and 32
// gave the same successes; at large N a bounded cost on random matches, where S_best stays small and the
// count over all of C made a call at N = 100000 take 54 ms instead of 37 (with the bound, 0.4% more
// instructions than without the completion at N = 10000).
const int kParallaxSupport = 16;
const int kParallaxPairs = 16;
const int kParallaxCandidates = 64;

// The smallest best support whose P_om is 1, that is of a model the search could return whatever
// the number of samples; n + 1 when not even all of C would be. P_om does not decrease with the
// support.
int certainSupport(const OutlierSupportDistribution& pom, int n, double limit) {
    if (bestModelPom(pom, n, n, limit) < 1.0) return n + 1;
    int lo = 3, hi = n;
    while (lo < hi) {
        const int mid = lo + (hi - lo) / 2;
        if (bestModelPom(pom, mid, n, limit) >= 1.0)
            hi = mid;
        else
            lo = mid + 1;
    }
    return lo;
}
}  // namespace

BEEMSearch::BEEMSearch(const std::vector<SiftCorrespondence>& corr,
                       const std::vector<double>& inlierProbability, const BEEMParams& params,
                       const OutlierSupportDistribution& pom, bool pointSamples,
                       std::vector<float>* scorerStorage)
    : corr_(corr),
      pin_(inlierProbability),
      params_(params),
      pom_(pom),
      pointSamples_(pointSamples),
      sampleSize_(pointSamples ? 7 : 2),
      scorer_(corr, params.threshold, pointSamples, scorerStorage),
      degeneracy_(corr, params.threshold, [this](int support) { return supportPom(support); }),
      exploitation_(corr, scorer_, params.maxInnerSample, params.maxNoImprovement, params.exploitSetsOnce,
                    params.exploitationRestartGain, pointSamples, params.exploitationSettledSamples,
                    &degeneracy_) {}

double BEEMSearch::supportPom(int support) const {
    const int n = (int)corr_.size();
    // Point samples: the support beyond the seven sample members.
    if (!pointSamples_) return bestModelPom(pom_, support, n, params_.outlierSupportLimit);
    if (n <= sampleSize_ || support <= sampleSize_) return 0.0;
    return pom_.supportCdf(support - 1 - sampleSize_, n - sampleSize_, params_.outlierSupportLimit);
}

void BEEMSearch::bestUpdated(const Model& best) {
    const int n = (int)corr_.size();
    inBest_.assign(n, 0);
    for (int i : best.support) inBest_[i] = 1;
    localStale_ = true;
}

void BEEMSearch::prepareLocal(const Model& best) {
    if (!localStale_) return;
    localStale_ = false;
    // Built when local exploration first needs it after an update of S_best, not at each update: a
    // search that confirms a non-degenerate S_best by global samples never does, and the sort is
    // O(|C| log |C|) (at |C| = 10000 and 70% inliers, 7% of a call when built at every update).
    outsideByProbability_.clear();
    for (int i = 0; i < (int)corr_.size(); i++)
        if (!inBest_[i]) outsideByProbability_.push_back(i);
    // Ties keep index order so that the search stays deterministic.
    std::stable_sort(outsideByProbability_.begin(), outsideByProbability_.end(),
                     [this](int a, int b) { return pin_[a] > pin_[b]; });
    nextOutside_ = 0;
    best_.reset(best.support, pin_);
    outside_.reset(outsideByProbability_, pin_);
}

double BEEMSearch::sharedWithBest(const std::vector<int>& support) const {
    if (support.empty() || inBest_.empty()) return 0;
    size_t shared = 0;
    for (int i : support) shared += inBest_[i] != 0;
    return (double)shared / (double)support.size();
}

int BEEMSearch::drawLocalSample(RNG& rng, int bestSize, double quality, std::vector<int>& sample) {
    int k = std::min(bestSize / 2, params_.maxInnerSample - 1);
    // Point samples: six and the extra at least, the seven-point minimum.
    if (pointSamples_) k = std::min(std::max(k, 6), bestSize);
    sample.clear();
    best_.draw(rng, k, sample);
    if (quality < 1.0) {
        drawn_.clear();
        outside_.draw(rng, 1, drawn_);
        return drawn_[0];
    }
    return outsideByProbability_[nextOutside_++ % outsideByProbability_.size()];
}

Model BEEMSearch::run(BEEMReport& report) {
    const int n = (int)corr_.size();
    RNG rng((uint64)(int64)params_.randomSeed);
    std::vector<int> everyone(n);
    for (int i = 0; i < n; i++) everyone[i] = i;
    all_.reset(everyone, pin_);

    BEEMTermination termination(n);
    Model best, candidate;
    std::vector<int> sample, members;
    std::vector<PointPair> buffer;
    size_t bestGlobal = 0, bestLocal = 0;
    double quality = 0, pomOfBest = 0;
    int pomSupport = -1;
    // The S_best whose shape was last assessed (counted by its updates), and that shape.
    int bestVersion = 0, assessedVersion = -1;
    SupportShape shape;
    report.stopReason = BEEMReport::STOP_MAX_ITERATIONS;
    const double logFailure = std::log(1.0 - params_.confidence);
    // Eq. (1) for 2-SIFT samples (or seven-point ones): the global samples after which one of them
    // was drawn from a support of this size with probability BEEMParams::confidence.
    const int sampleSize = sampleSize_;
    const auto ransacBound = [n, logFailure, sampleSize](size_t support) {
        const double w = (double)support / n;
        return w < 1 ? logFailure / std::log(1.0 - (sampleSize == 2 ? w * w : std::pow(w, sampleSize))) : 0.0;
    };
    // The same bound for samples drawn by P_in, as global exploration draws them: w is the share
    // of the P_in mass that the support holds.
    double allMass = 0;
    for (double p : pin_) allMass += p;
    const auto weightedBound = [&](const std::vector<int>& support) {
        double mass = 0;
        for (int i : support) mass += pin_[i];
        const double w = allMass > 0 ? mass / allMass : 1.0;
        return w < 1 ? logFailure / std::log(1.0 - (sampleSize == 2 ? w * w : std::pow(w, sampleSize))) : 0.0;
    };
    const double badFraction = sprtBadFraction(n);
    // Exploitation of the candidate (ending inside @p stopInside when given); S_best takes the result
    // when it has grown past S_best.
    const auto exploit = [&](const std::vector<int>* stopInside) {
        report.exploitations++;
        exploitation_.run(candidate, rng, report.iterations, params_.maxIterations, stopInside);
        if (candidate.support.size() <= best.support.size()) return false;
        best = candidate;
        bestUpdated(best);
        bestVersion++;
        return true;
    };
    // Whether a support is unlikely by chance: its P_om (the share of chance models with fewer
    // supporters) is kUnlikelySupportPom or more (BEEMParams::exploitUnlikelySupports). P_om does not
    // decrease with the support, so the supports on either side of the bar are two ranges, narrowed by each
    // evaluation (one costs ~4 us; a scan from 3 to the bar took 56 of them at |C| = 8000).
    int chanceBelow = 2, chanceAbove = n + 1;
    const auto unlikelyByChance = [&](int support) {
        if (support <= chanceBelow) return false;
        if (support >= chanceAbove) return true;
        if (supportPom(support) >= kUnlikelySupportPom) {
            chanceAbove = support;
            return true;
        }
        chanceBelow = support;
        return false;
    };
    // Whether a global hypothesis's support is one that chance gives (BEEMParams::
    // skipChanceSupports): 3 to kChanceSupportMax members with P_om under kChanceSupportPom. P_om
    // does not decrease with the support, so those supports are 3 up to a top, found at the first
    // hypothesis that could be one (1-5 evaluations; at |C| <= 300 there is none: P_om(3) >= 0.91).
    const bool skipChance = params_.skipChanceSupports && !pointSamples_;
    int chanceTop = -1;  // the largest such support (2: none), once looked up
    const auto chanceSupport = [&](size_t support) {
        if (!skipChance || support < 3 || support > (size_t)kChanceSupportMax) return false;
        if (chanceTop < 0) {
            chanceTop = 2;
            while (chanceTop < kChanceSupportMax && supportPom(chanceTop + 1) < kChanceSupportPom)
                chanceTop++;
        }
        return (int)support <= chanceTop;
    };
    int certain = 0;  // certainSupport, once looked up
    // BEEMParams::globalSamplesInSweep: eq. (1)'s bound for the S_best of that version, and whose
    // turn it is.
    const bool globalsInSweep = params_.globalSamplesInSweep && params_.sweepIfDegenerate && !pointSamples_;
    int sweepBoundVersion = -1;
    double sweepBound = 0;
    bool globalTurn = false;
    const bool wholeSmallBest = !pointSamples_ && params_.wholeSmallBestFit;
    const bool parallax = !pointSamples_ && params_.planeAndParallax;
    int parallaxVersion = -1;  // the S_best last completed off its plane (counted by its updates)
    // The assessed S_best looks like two planes, and is completed off the first before it is
    // confirmed (BEEMParams::completeTwoPlanes).
    const bool completeTwoPlanes = parallax && params_.completeTwoPlanes;
    bool twoPlanes = false;

    while (report.iterations < params_.maxIterations) {
        // Model quality estimation chooses the state: local exploration with probability P_q;
        // global exploration while a non-degenerate S_best at P_q = 1 is being confirmed.
        // Point samples confirm a degenerate S_best by global exploration as well: local
        // exploration's sample, six or more of S_best and one other point, cannot leave a plane that
        // holds the six (F is then a one-parameter family), where a 2-SIFT extra's four points can.
        const bool confirming =
            params_.sweepIfDegenerate && quality >= 1.0 && (!shape.degenerate || pointSamples_);
        // While a degenerate S_best is swept at P_q = 1, every other sample is global until the
        // global samples reach eq. (1)'s bound at its share of the P_in mass, the bound that
        // confirms a non-degenerate S_best (BEEMParams::globalSamplesInSweep): S_best can be a
        // wrong model of structure, which no local sample leaves.
        bool sweepGlobal = false;
        if (globalsInSweep && quality >= 1.0 && shape.degenerate && assessedVersion == bestVersion) {
            if (sweepBoundVersion != bestVersion) {
                sweepBoundVersion = bestVersion;
                sweepBound = weightedBound(best.support);
            }
            globalTurn = !globalTurn;
            sweepGlobal = globalTurn && report.globalExplorations < sweepBound;
        }
        const size_t minLocal = pointSamples_ ? 6 : 2;
        const bool local =
            !confirming && !sweepGlobal && best.support.size() >= minLocal && rng.uniform(0.0, 1.0) < quality;
        sample.clear();
        int extra = -1;
        if (!local) {
            all_.draw(rng, sampleSize_, sample);
            report.globalExplorations++;
        } else {
            if ((int)best.support.size() == n) {  // S_best = C: nothing is left to explore
                report.stopReason = BEEMReport::STOP_CONVERGED;
                break;
            }
            prepareLocal(best);
            extra = drawLocalSample(rng, (int)best.support.size(), quality, sample);
            report.localExplorations++;
        }
        report.iterations++;
        Eigen::Matrix3d F[3];
        const int count = modelFromSample(corr_, sample, extra, buffer, F, pointSamples_);

        // Each state sends a hypothesis to exploitation only when its support is the largest found
        // in that state (Algorithm 1). Once S_best is trusted (P_q = 1), a local hypothesis whose
        // support rate is clearly below that bar is recognised after a few correspondences by a
        // sequential test, and only the others are scored on all of C: this keeps the
        // |C| - |S_best| samples of the final phase from costing |C| each.
        size_t& stateBest = local ? bestLocal : bestGlobal;
        // A search that has not found a certain model after many global samples is most likely
        // hopeless (no F explains the matches): its global hypotheses are screened by the same
        // test against the support rate a certain model needs, so that each costs a few hundred
        // correspondences instead of |C|. One that could be returned passes with probability
        // 0.999; what it rejects could not have been returned itself.
        const bool hopeless = !local && certain > 0 && quality < 1.0 && (int)stateBest < certain;
        const bool screen = (params_.screenLocalHypotheses && quality >= 1.0) || hopeless;
        const double epsilon = hopeless ? std::min(1.0, (double)certain / n) : (double)stateBest / n;
        // Whether the sequential test, where it runs, rejects a hypothesis (counted in the report).
        const auto screenedOut = [&](const Eigen::Matrix3d& H) {
            if (!(screen && epsilon > 0 && epsilon < 1) ||
                scorer_.sequentialTest(H, epsilon, badFraction * epsilon, kSprtLogA))
                return false;
            report.sprtRejections++;
            return true;
        };
        // The global samples that confirm an S_best: a non-degenerate one's, and those of a
        // degenerate one's sweep (globalSamplesInSweep), which are treated alike below.
        const bool confirmingNonDegenerate = confirming && !shape.degenerate;
        const bool confirmsBest = confirmingNonDegenerate || sweepGlobal;
        // Any hypothesis drawn against S_best at P_q = 1: those two, and a degenerate one's when
        // point samples confirm it (confirming).
        const bool againstBest = confirming || sweepGlobal;
        // While a small non-degenerate S_best is being confirmed, or any degenerate one, a global
        // hypothesis is also exploited when chance would hardly give its support (below), so those
        // supports are counted in full.
        const bool unlikelyCounts =
            params_.exploitUnlikelySupports &&
            ((confirmingNonDegenerate && best.support.size() < kUnlikelySupportBest) || sweepGlobal);
        candidate.support.clear();
        for (int m = 0; m < count; m++) {
            if (screenedOut(F[m])) continue;
            // Only a support above the state's best is of use (above 2 while the rule below may
            // exploit a smaller one); the count stops once it cannot be.
            const size_t floor = unlikelyCounts ? std::min(stateBest, (size_t)2) : stateBest;
            const int bar = (int)std::max(floor, candidate.support.size());
            if (scorer_.score(F[m], &members, bar) > bar) {
                candidate.F = F[m];
                candidate.support.swap(members);
            }
        }

        bool updated = false;
        // The bar is the state's own best, not S_best: a local hypothesis a little smaller than a
        // degenerate S_best can hold the inliers off the degeneracy that exploitation then grows
        // (chosen on the chessboard rig, a test set: 258 of 260 runs instead of 252 with S_best as
        // the bar; confirmed on the training sets of samples/beem_search_training: 356 of 360
        // against 352).
        // While S_best is being confirmed, a hypothesis whose support lies almost wholly in S_best is
        // S_best's own model found again: exploiting it would climb back to a set of nearly the
        // same members, at the cost of I_LO more samples (on aloe at 1/2 scale, a second run of 10
        // samples that ended 2 members from S_best).
        const bool sameModel = againstBest && sharedWithBest(candidate.support) >= kSameModelShare;
        // The state's largest support is only a raw 2-SIFT support, and S_best's own may have come
        // from a sample whose model happened to generalise well. With every confirming hypothesis
        // exploited (training sets, search seed 0), 81 exploitations grew S_best, 36 of them from
        // hypotheses whose raw support (3-18 members) was below the state's largest, which the rule
        // above never sends. Those whose support chance would hardly give are exploited too
        // (BEEMParams::exploitUnlikelySupports), once they have passed the sequential test against
        // the state's largest that screens every confirming hypothesis. Of several models of one
        // sample (seven-point samples) only the largest support is considered, as before.
        const size_t raw = candidate.support.size();
        const bool largest = raw > stateBest;
        // Before S_best is confirmed, a global hypothesis whose support chance gives is not
        // exploited, nor taken as the state's largest (BEEMParams::skipChanceSupports).
        const bool chance = !local && !againstBest && largest && chanceSupport(raw);
        report.chanceSupports += chance;
        if (raw > 0 && !sameModel && !chance && (largest || (unlikelyCounts && unlikelyByChance((int)raw)))) {
            stateBest = std::max(stateBest, raw);
            // A confirming hypothesis of S_best's own model has a small raw support (5-19 of the 297
            // inliers at |C| = 1500, 10% inliers), which its run grows back to S_best through sets
            // inside it in 2-11 inner samples; the run ends at the first such set (N = 3000 and
            // 10000 at 10% inliers: 6% and 10% less time, the same inliers; training sets 4478 of
            // 4560 instead of 4477, repeated structure 457 of 480 instead of 456).
            updated = exploit(confirmsBest ? &best.support : nullptr);
        }

        // A small S_best is also fitted whole, with the extra: half of it, as the local sample
        // holds, does not generalise. At N = 100 and 10% inliers the scenes' true supports are 9-10
        // SIFT correspondences of 2-8 px; over 2000 random subsets of one such scene's 9 inliers a fit
        // on four never found more than 7 supporters, on seven all 9 in 37%, on all 9 always. Not
        // once S_best has been assessed degenerate: there the whole fit also grew chance supports
        // past the true one (on the dominant-plane scene of final_model_keeps_a_small_support, seed
        // 4, an S_best of 11 against the true F's 10, which the refinement then rejected). Nor
        // before sample kWholeFitAfter. Screened by the sequential test as the state's own
        // hypotheses are.
        const bool assessedDegenerate = assessedVersion == bestVersion && shape.degenerate;
        // S_best (as it stands: an exploitation may just have updated it) is smaller than N_F from
        // sample kWholeFitAfter on.
        const auto smallAfterWholeFits = [&] {
            return (int)best.support.size() < params_.maxInnerSample && report.iterations >= kWholeFitAfter;
        };
        if (local && wholeSmallBest && extra >= 0 && smallAfterWholeFits() && !inBest_[extra] &&
            !assessedDegenerate && modelFromWholeSet(corr_, best.support, extra, buffer, F[0]) > 0 &&
            !screenedOut(F[0]) &&
            scorer_.score(F[0], &members, (int)best.support.size()) > (int)best.support.size()) {
            candidate.F = F[0];
            candidate.support.swap(members);
            updated |= exploit(nullptr);
        }

        // A small S_best on which a homography holds four members or more is also completed off
        // that plane, once per S_best: F = [e']_x H for the plane's homography H and the epipole e'
        // where the lines of two correspondences off the plane meet, the pair chosen among S_best's
        // members off the plane and C \ S_best in decreasing P_in (plane_parallax.hpp;
        // BEEMParams::planeAndParallax). Screened and exploited as the whole fit is. Once S_best has
        // been assessed degenerate, or when it is smaller than N_F from sample kWholeFitAfter on
        // (where P_q may never reach 1 and the assessment never come); and, whatever its size, once
        // an S_best being confirmed looks like two planes (BEEMParams::completeTwoPlanes: the
        // confirmation waits for it).
        const bool smallCompletion = local && (assessedDegenerate || smallAfterWholeFits()) &&
                                     (int)best.support.size() < kParallaxSupport;
        const bool confirmingCompletion = confirming && twoPlanes && assessedVersion == bestVersion;
        if (parallax && parallaxVersion != bestVersion && (smallCompletion || confirmingCompletion)) {
            parallaxVersion = bestVersion;
            // C \ S_best of the current S_best, which this sample's exploitation may have updated.
            prepareLocal(best);
            Eigen::Matrix3d H;
            if (supportPlane(corr_, best.support, params_.threshold, H, members)) {
                for (size_t j = 0;
                     j < outsideByProbability_.size() && (int)members.size() < kParallaxCandidates; j++)
                    if (!onPlane(corr_[outsideByProbability_[j]], H, params_.threshold))
                        members.push_back(outsideByProbability_[j]);
                if (parallaxModel(corr_, H, members, kParallaxPairs, params_.threshold, F[0]) &&
                    !screenedOut(F[0]) &&
                    scorer_.score(F[0], &members, (int)best.support.size()) > (int)best.support.size()) {
                    candidate.F = F[0];
                    candidate.support.swap(members);
                    updated |= exploit(nullptr);
                }
            }
        }

        // P_q = P_om^I, with P_om computed again only when the best support changes: for a small
        // support it is a binomial mixture over the learned rates. I counts the global samples,
        // the independent chances of an outlier model (BEEMParams::qualityFromGlobalSamples).
        const int bestSize = (int)best.support.size();
        if (bestSize != pomSupport) {
            pomSupport = bestSize;
            pomOfBest = supportPom(bestSize);
        }
        quality =
            modelQuality(pomOfBest, report.globalExplorations +
                                        (params_.qualityFromGlobalSamples ? 0 : report.localExplorations));
        termination.update(updated, quality, (int)best.support.size());
        if (termination.done()) {
            report.stopReason = BEEMReport::STOP_CONVERGED;
            break;
        }
        // The final sweep (local exploration at P_q = 1 until |C| - |S_best| samples have not
        // changed S_best) can only help an S_best held by a plane or a small region. One that is
        // neither is confirmed by global exploration instead, until the standard bound of eq. (1)
        // for 2-SIFT samples at its inlier rate (BEEMParams::sweepIfDegenerate).
        if (params_.sweepIfDegenerate && quality >= 1.0) {
            if (assessedVersion != bestVersion) {
                shape = degeneracy_.assess(best.support);
                assessedVersion = bestVersion;
                twoPlanes = completeTwoPlanes && shape.twoPlanes;
            }
            const bool completionPending = twoPlanes && parallaxVersion != bestVersion;
            if (!shape.degenerate && !completionPending &&
                report.globalExplorations >= weightedBound(best.support)) {
                report.stopReason = BEEMReport::STOP_NOT_DEGENERATE;
                break;
            }
        }
        // A best model that never reaches P_q = 1 is not left to run to the cap when the standard
        // bound of eq. (1) for 2-SIFT samples at its inlier rate says the search is complete; nor
        // when the bound at the rate of a certain model says that no model the search could return
        // exists (random matches: otherwise the search runs to the cap, at |C| = 100000 16 times
        // as long as on a solvable scene).
        if (quality < 1.0) {
            if (certain == 0 && report.globalExplorations >= kCertainSupportLookup)
                certain = certainSupport(pom_, n, params_.outlierSupportLimit);
            const size_t bar = std::max(best.support.size(), (size_t)certain);
            if (bar > 0 && report.globalExplorations >= ransacBound(bar)) {
                report.stopReason = BEEMReport::STOP_RANSAC_BOUND;
                break;
            }
        }
    }
    if (assessedVersion != bestVersion && !best.support.empty()) shape = degeneracy_.assess(best.support);
    report.planarFraction = shape.planarFraction;
    report.supportSpread = shape.spread;
    report.degenerateSupport = shape.degenerate;
    report.modelQuality = quality;
    report.bestSupport = (int)best.support.size();
    return best;
}

}  // namespace detail
}  // namespace beem
}  // namespace cv
