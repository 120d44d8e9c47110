// This file is part of the beem module. See README.md at the top of the repository.
#ifndef OPENCV_BEEM_BEEM_SEARCH_HPP
#define OPENCV_BEEM_BEEM_SEARCH_HPP

#include "exploitation.hpp"
#include "support_degeneracy.hpp"
#include "weighted_sampler.hpp"

namespace cv {
namespace beem {
namespace detail {

/** The search of Algorithm 1 over the used correspondences C: global exploration (two SIFT
    correspondences drawn by P_in), exploitation, model quality estimation and local exploration
    (a sample of S_best plus one correspondence of C \ S_best), until the stopping criterion of
    Section VI or the iteration cap. With BEEMParams::sweepIfDegenerate, a non-degenerate S_best at
    P_q = 1 (SupportDegeneracy) is confirmed by global samples up to eq. (1)'s bound instead of the
    final sweep. C must be in a random order: the sequential test of local
    hypotheses reads it front to back as a random sample.

    With @p pointSamples the correspondences are points (their three extra points are the centre,
    their extra threshold the centre's, so the four-point test is the centre test): global
    exploration draws seven (seven-point), local exploration max(6, min(|S_best| / 2, N_F - 1)) of
    S_best plus the extra (its centre only; S_best needs six members), exploitation's inner samples
    at least seven; eq. (1)'s bounds use w^7, and P_om counts the support beyond the seven sample
    members (@p pom should then hold the paper's limit alone: the learned chance supports are
    2-SIFT ones). With BEEMParams::sweepIfDegenerate, a degenerate S_best at P_q = 1 is confirmed by
    global samples too (until Algorithm 1's count of samples without update): six coplanar points
    and one other leave F a one-parameter family, so the local sweep cannot leave a plane. */
class BEEMSearch {
public:
    /** @p scorerStorage, when given, holds the scorer's arrays (SupportScorer). */
    BEEMSearch(const std::vector<SiftCorrespondence>& corr, const std::vector<double>& inlierProbability,
               const BEEMParams& params, const OutlierSupportDistribution& pom, bool pointSamples = false,
               std::vector<float>* scorerStorage = nullptr);
    /** Returns the best model; fills the search fields of @p report. Once per search. */
    Model run(BEEMReport& report);
    /** After run(): the least-squares fit of the centres of @p support (Exploitation::supportFit),
        for the final refinement. */
    bool supportFit(const std::vector<int>& support, CentresFit& fit) {
        return exploitation_.supportFit(support, fit);
    }

private:
    void bestUpdated(const Model& best);
    // The samplers of S_best and of C \ S_best, and C \ S_best in decreasing P_in, for the S_best of
    // the latest bestUpdated.
    void prepareLocal(const Model& best);
    // Local exploration's sample (Section VI): min(|S_best| / 2, N_F - 1) from S_best, by P_in, into
    // @p sample, and the one correspondence from outside it, which is returned: drawn by P_in while
    // P_q < 1, the next in decreasing P_in once P_q = 1.
    int drawLocalSample(RNG& rng, int bestSize, double quality, std::vector<int>& sample);
    // The share of @p support that is in S_best.
    double sharedWithBest(const std::vector<int>& support) const;
    // P_om of a best model with this support: the probability that an outlier model has less.
    double supportPom(int support) const;

    const std::vector<SiftCorrespondence>& corr_;
    const std::vector<double>& pin_;
    const BEEMParams& params_;
    const OutlierSupportDistribution& pom_;
    const bool pointSamples_;
    const int sampleSize_;  // of global exploration: 2 (2-SIFT) or 7 (seven-point)
    SupportScorer scorer_;
    SupportDegeneracy degeneracy_;
    Exploitation exploitation_;
    WeightedSampler all_, best_, outside_;
    std::vector<int> outsideByProbability_;  // C \ S_best in decreasing P_in
    size_t nextOutside_ = 0;
    std::vector<char> inBest_;
    bool localStale_ = false;  // prepareLocal has not yet followed the latest bestUpdated
    std::vector<int> drawn_;   // drawLocalSample's draw from outside S_best
};

}  // namespace detail
}  // namespace beem
}  // namespace cv

#endif  // OPENCV_BEEM_BEEM_SEARCH_HPP
