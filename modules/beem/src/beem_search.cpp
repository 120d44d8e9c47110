// This file is part of the beem module. See README.md at the top of the repository.
#include "beem_search.hpp"

#include <cstdlib>
#include <cstring>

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
double sprtBadFraction(int n) {
    const double t = std::min(1.0, std::max(0.0, std::log10(n / 300.0)));
    return 0.5 + 0.15 * t;
}
}  // namespace

BEEMSearch::BEEMSearch(const std::vector<SiftCorrespondence>& corr,
                       const std::vector<double>& inlierProbability, const BEEMParams& params,
                       const OutlierSupportDistribution& pom)
    : corr_(corr), pin_(inlierProbability), params_(params), pom_(pom), scorer_(corr, params.threshold) {}

void BEEMSearch::bestUpdated(const Model& best) {
    const int n = (int)corr_.size();
    inBest_.assign(n, 0);
    for (int i : best.support) inBest_[i] = 1;
    outsideByProbability_.clear();
    for (int i = 0; i < n; i++)
        if (!inBest_[i]) outsideByProbability_.push_back(i);
    // Ties keep index order so that the search stays deterministic.
    std::stable_sort(outsideByProbability_.begin(), outsideByProbability_.end(),
                     [this](int a, int b) { return pin_[a] > pin_[b]; });
    nextOutside_ = 0;
    best_.reset(best.support, pin_);
    outside_.reset(outsideByProbability_, pin_);
}

int BEEMSearch::drawLocalSample(RNG& rng, int bestSize, double quality, std::vector<int>& sample) {
    const int k = std::min(bestSize / 2, params_.maxInnerSample - 1);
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

    Exploitation exploitation(corr_, scorer_, params_.maxInnerSample, params_.maxNoImprovement,
                              params_.exploitSetsOnce);
    BEEMTermination termination(n);
    Model best, candidate;
    std::vector<int> sample, members;
    std::vector<PointPair> buffer;
    size_t bestGlobal = 0, bestLocal = 0;
    double quality = 0, pomOfBest = 0;
    int pomSupport = -1;
    report.stopReason = BEEMReport::STOP_MAX_ITERATIONS;
    const double logFailure = std::log(1.0 - params_.confidence);
    const double badFraction = sprtBadFraction(n);

    // Once P_q = 1, the samples of the final phase are drawn one iteration ahead, in pairs, so that
    // their two eight-point fits share one null-space solve (fundamental8ptPair). The second is
    // drawn with the random numbers its own iteration would use if the first changed nothing, and
    // is used only then: after an exploitation (which draws from the generator) or a new S_best it
    // is dropped and drawn again. So the search is the same, sample for sample, as one drawn
    // iteration by iteration.
    struct Ahead {
        bool valid = false;
        std::vector<int> sample;
        int extra = -1, count = 0, exploitations = 0;
        size_t bestSize = 0, nextOutside = 0;
        uint64 rngState = 0;
        Eigen::Matrix3d F[3];
    } ahead;
    std::vector<PointPair> aheadBuffer;
    // A diagnostic switch, read once per search: OPENCV_BEEM_NO_PAIRED_FITS=1 fits every sample on
    // its own, which must give the same search (a test compares the two).
    const char* noPairs = std::getenv("OPENCV_BEEM_NO_PAIRED_FITS");
    const bool pairFits = !(noPairs && noPairs[0] && std::strcmp(noPairs, "0") != 0);

    while (report.iterations < params_.maxIterations) {
        Eigen::Matrix3d F[3];
        int count = 0;
        bool local;
        if (ahead.valid && quality >= 1.0 && ahead.exploitations == report.exploitations &&
            ahead.bestSize == best.support.size()) {
            // This iteration's draws, made with the last one's.
            local = true;
            sample.swap(ahead.sample);
            rng.state = ahead.rngState;
            nextOutside_ = ahead.nextOutside;
            count = ahead.count;
            for (int m = 0; m < count; m++) F[m] = ahead.F[m];
            ahead.valid = false;
            report.localExplorations++;
            report.iterations++;
        } else {
            ahead.valid = false;
            // Model quality estimation chose the state: local exploration with probability P_q.
            local = best.support.size() >= 2 && rng.uniform(0.0, 1.0) < quality;
            sample.clear();
            int extra = -1;
            if (!local) {
                all_.draw(rng, 2, sample);
                report.globalExplorations++;
            } else {
                if (outsideByProbability_.empty()) {  // S_best = C: nothing is left to explore
                    report.stopReason = BEEMReport::STOP_CONVERGED;
                    break;
                }
                extra = drawLocalSample(rng, (int)best.support.size(), quality, sample);
                report.localExplorations++;
            }
            report.iterations++;

            bool paired = false;
            if (pairFits && local && quality >= 1.0 && params_.screenLocalHypotheses &&
                report.iterations < params_.maxIterations) {
                // The next iteration's draws: its choice of state (local at P_q = 1, unless the draw
                // is exactly 1), its sample from S_best and the next correspondence outside it.
                const uint64 state = rng.state;
                const size_t next = nextOutside_;
                if (rng.uniform(0.0, 1.0) < quality) {
                    ahead.extra = drawLocalSample(rng, (int)best.support.size(), quality, ahead.sample);
                    ahead.rngState = rng.state;
                    ahead.nextOutside = nextOutside_;
                    ahead.exploitations = report.exploitations;
                    ahead.bestSize = best.support.size();
                    paired = true;
                }
                rng.state = state;
                nextOutside_ = next;
            }
            if (paired) {
                const std::vector<int>* samples[2] = {&sample, &ahead.sample};
                const int extras[2] = {extra, ahead.extra};
                std::vector<PointPair>* buffers[2] = {&buffer, &aheadBuffer};
                Eigen::Matrix3d fits[2][3];
                int counts[2];
                modelFromSamplePair(corr_, samples, extras, buffers, fits, counts);
                count = counts[0];
                ahead.count = counts[1];
                for (int m = 0; m < count; m++) F[m] = fits[0][m];
                for (int m = 0; m < ahead.count; m++) ahead.F[m] = fits[1][m];
                ahead.valid = true;
            } else {
                count = modelFromSample(corr_, sample, extra, buffer, F);
            }
        }
        // Each state sends a hypothesis to exploitation only when its support is the largest found
        // in that state (Algorithm 1). Once S_best is trusted (P_q = 1), a local hypothesis whose
        // support rate is clearly below that bar is recognised after a few correspondences by a
        // sequential test, and only the others are scored on all of C: this keeps the
        // |C| - |S_best| samples of the final phase from costing |C| each.
        size_t& stateBest = local ? bestLocal : bestGlobal;
        const bool screen = params_.screenLocalHypotheses && local && quality >= 1.0;
        const double epsilon = (double)stateBest / n;
        candidate.support.clear();
        for (int m = 0; m < count; m++) {
            if (screen && epsilon > 0 && epsilon < 1) {
                if (!scorer_.sequentialTest(F[m], epsilon, badFraction * epsilon, kSprtLogA)) {
                    report.sprtRejections++;
                    continue;
                }
            }
            // Only a support above the state's best is of use; the count stops once it cannot be.
            const int bar = (int)std::max(stateBest, candidate.support.size());
            if (scorer_.score(F[m], &members, bar) > bar) {
                candidate.F = F[m];
                candidate.support.swap(members);
            }
        }

        bool updated = false;
        // The bar is the state's own best, not S_best: a local hypothesis a little smaller than a
        // degenerate S_best can hold the inliers off the degeneracy that exploitation then grows
        // (measured on the chessboard rig: 258 of 260 runs instead of 252 with S_best as the bar).
        if (!candidate.support.empty() && candidate.support.size() > stateBest) {
            stateBest = candidate.support.size();
            report.exploitations++;
            exploitation.run(candidate, rng, report.iterations, params_.maxIterations);
            if (candidate.support.size() > best.support.size()) {
                best = candidate;
                bestUpdated(best);
                updated = true;
            }
        }

        // P_q = P_om^I, with P_om computed again only when the best support changes: for a small
        // support it is a binomial mixture over the learned rates.
        const int bestSize = (int)best.support.size();
        if (bestSize != pomSupport) {
            pomSupport = bestSize;
            pomOfBest = bestModelPom(pom_, bestSize, n, params_.outlierSupportLimit);
        }
        quality = modelQuality(pomOfBest, report.globalExplorations + report.localExplorations);
        termination.update(updated, quality, (int)best.support.size());
        if (termination.done()) {
            report.stopReason = BEEMReport::STOP_CONVERGED;
            break;
        }
        // A best model that never reaches P_q = 1 is not left to run to the cap when the standard
        // bound of eq. (1) for 2-SIFT samples at its inlier rate says the search is complete.
        if (quality < 1.0 && !best.support.empty()) {
            const double w = (double)best.support.size() / n;
            const double needed = w < 1 ? logFailure / std::log(1.0 - w * w) : 0;
            if (report.globalExplorations >= needed) {
                report.stopReason = BEEMReport::STOP_RANSAC_BOUND;
                break;
            }
        }
    }
    report.modelQuality = quality;
    report.bestSupport = (int)best.support.size();
    return best;
}

}  // namespace detail
}  // namespace beem
}  // namespace cv
