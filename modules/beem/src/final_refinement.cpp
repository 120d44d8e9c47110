// This file is part of the beem module. See README.md at the top of the repository.
#include "final_refinement.hpp"

#include "normal_matrix.hpp"
#include "plane_parallax.hpp"
#include "precomp.hpp"
#include "support_moments.hpp"

namespace cv {
namespace beem {
namespace detail {

namespace {

// The weight of centre c in the next fit's normal matrix, g the squared gradient norm of the
// current model at c: weighting the algebraic residual by 1 / g makes the least-squares cost of the
// next fit the Sampson error.
double sampsonWeight(double g) { return g > 0 ? 1.0 / g : 0.0; }

// The squared Sampson distance r^2 / g through that weight, as r^2 * (1 / g): both passes give the
// same value, and the weighted pass needs one division a correspondence instead of two an inlier.
double sampsonThroughWeight(double r, double g) {
    return g > 0 ? r * r * sampsonWeight(g) : (r == 0 ? 0 : HUGE_VAL);
}

// Truncated at the threshold (MSAC), so that a refit cannot win by pushing points out of the set;
// the centres within the threshold are written to @p inliers.
double sampsonCost(const std::vector<SiftCorrespondence>& corr, const Eigen::Matrix3d& F, double thr2,
                   std::vector<int>& inliers) {
    const int n = (int)corr.size();
    inliers.resize(n);
    int count = 0;
    double cost = 0;
    for (int i = 0; i < n; i++) {
        const SiftCorrespondence& c = corr[i];
        double g;
        const double r = epipolarResidual(F, c.x1(0), c.y1(0), c.x2(0), c.y2(0), g);
        const double e = sampsonThroughWeight(r, g);
        inliers[count] = i;  // written without a branch, kept when within the threshold
        count += e <= thr2;
        cost += std::min(thr2, e);
    }
    inliers.resize(count);
    return cost;
}

// One round's pass over all centres at F: the truncated Sampson cost, the centres within the
// threshold (written to @p inliers), and the Sampson-weighted normal matrix of those centres in the
// normalization t1, t2, from which the next round's model is fitted. The weights come from the
// gradients the cost has just computed: one pass per round instead of a cost pass, a weight pass
// and the eight-point fit's own passes over a copy of the inliers (aloe at 1/2 scale, |C| = 3170:
// the refinement's median time 0.42 -> 0.30 ms, its instructions -15%).
double weightedPass(const std::vector<SiftCorrespondence>& corr, const Eigen::Matrix3d& F, double thr2,
                    const Normalization& t1, const Normalization& t2, std::vector<int>& inliers,
                    EpipolarMoments& moments) {
    inliers.clear();
    moments = EpipolarMoments();
    double cost = 0;
    for (int i = 0; i < (int)corr.size(); i++) {
        const SiftCorrespondence& c = corr[i];
        // One division for the weight and the distance (it was a fifth of the refinement's time on
        // aloe at 1/2 scale when each had its own).
        double g;
        const double r = epipolarResidual(F, c.x1(0), c.y1(0), c.x2(0), c.y2(0), g);
        const double w = sampsonWeight(g);
        const double e = sampsonThroughWeight(r, g);
        if (e <= thr2) {
            inliers.push_back(i);
            addCentre(moments, c, t1, t2, w);
            cost += e;
        } else {
            cost += thr2;
        }
    }
    return cost;
}

// The supports whose refinement also tries the pencil of their four points (below): twice the
// eight-point minimum. Measured with whole fits from the first sample (kWholeFitAfter 0), on the
// training sets (beem_search_training, four search seeds) and on the N = 100 scenes of seeds
// 300000-300299: the pencil below 16, 32 or 64 members gives the same successes (17930 of 18240;
// 286 and 271 of 300), below 9 fewer (282 and 260); at 64 it cost 10% more instructions a call at
// N = 300 and 20% inliers, where the supports have 40-50 members.
const size_t kPencilSupport = 16;

// The iteration converges fast (measured: the cost falls by a relative 1e-5, then 1e-8, then
// 1e-11); once a step gains less than this share of the cost, the next ones gain less still. On 120
// synthetic scenes (seeds from 200000, no test uses them; N = 300-3000, 30-90% inliers) 1e-4
// instead of 1e-6 gave the same inliers and median inlier error to 1e-6 px, in 21% less time of the
// refinement: one step fewer.
const double kConverged = 1e-4;

// The Sampson-weighted algebraic cost sum w r^2 of the centres in @p M (their normal matrix at the
// current weights, in the normalization t1, t2) at F, each model scaled to unit norm in that frame,
// where the fit minimises it.
double weightedAlgebraicCost(const Matrix9d& M, const Eigen::Matrix3d& F, const Normalization& t1,
                             const Normalization& t2) {
    const Eigen::Matrix3d Fn = t2.matrix().inverse().transpose() * F * t1.matrix().inverse();
    Vector9d f;
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++) f(3 * r + c) = Fn(r, c);
    return f.dot(M.lazyProduct(f)) / f.squaredNorm();  // coefficient-based, as in SupportMoments::ownFit
}

Eigen::Matrix3d rank2(const Eigen::Matrix3d& F) {
    const Eigen::Matrix3d R = closestRank2(F);
    return R / R.norm();
}

}  // namespace

bool refineFinalModel(const std::vector<SiftCorrespondence>& corr, const Eigen::Matrix3d& start,
                      const std::vector<int>& support, bool wellSpread, double threshold, int iterations,
                      Eigen::Matrix3d& F, std::vector<int>& inliers, bool siftPoints, bool planeParallax,
                      const CentresFit* supportFit) {
    const double thr2 = threshold * threshold;
    // The four points of each member pin down F where the centres alone cannot (a small or
    // clustered support); a large support that spans the scene does not need them, and with four
    // times the points that fit was a quarter of the refinement's cost at |C| = 8871.
    const bool fourPointFit = siftPoints && (!wellSpread || support.size() < kWellPosedSupport);
    // Sized once for the largest fit: at |C| = 8261 the buffers grown by push_back were a quarter
    // of a call's fresh memory, whose first touch (page faults) costs more time than the arithmetic.
    std::vector<PointPair> pts;
    pts.reserve(fourPointFit ? 4 * support.size() : supportFit ? 0 : support.size());
    // The rounds of least squares share the normalization of the search's support (given with its
    // fit, or computed here).
    Normalization t1, t2;
    bool normalized = true;
    if (supportFit) {
        t1 = supportFit->t1;
        t2 = supportFit->t2;
    } else {
        for (int i : support) pts.emplace_back(corr[i].x1(0), corr[i].y1(0), corr[i].x2(0), corr[i].y2(0));
        normalized = computeNormalizations(pts.data(), nullptr, (int)pts.size(), t1, t2);
    }

    F = rank2(start);
    // A well-posed support's own least-squares fit is the start without a comparison with the
    // search's model, whose cost pass is then saved: on the 120 refinement scenes (seeds 200000+)
    // the same inliers and a median true-inlier error of 0.20028 px instead of 0.20053 (where the
    // search's model was cheaper, the rounds from it ended worse), training sets identical.
    const bool fitIsStart = wellSpread && support.size() >= kWellPosedSupport;
    double cost = fitIsStart ? HUGE_VAL : sampsonCost(corr, F, thr2, inliers);
    // A fitted start is costed by the weighted pass, so that when it is kept (most calls) the
    // first round's normal matrix comes with its cost: one pass over C fewer (the refinement was
    // 0.28 ms of 1 on aloe at 1/2 scale).
    // The passes' inlier lists, swapped from round to round: each sized once for all of C.
    std::vector<int> set, next;
    set.reserve(corr.size());
    next.reserve(corr.size());
    inliers.reserve(corr.size());
    EpipolarMoments moments, nextMoments;
    bool haveMoments = false;
    auto keepIfCheaper = [&](const Eigen::Matrix3d& candidate) {
        const double c = weightedPass(corr, candidate, thr2, t1, t2, set, nextMoments);
        if (!(c < cost)) return;
        F = candidate;
        cost = c;
        inliers.swap(set);
        std::swap(moments, nextMoments);
        haveMoments = true;
    };
    // The same fit from the search's moments where it gives one (SupportMoments::ownFit): the fit on
    // |S_best| centres was 4% of a call at N = 1000 and 70% inliers, 6% at N = 3000. Over 160
    // searches of the benchmark's grid (N = 100-3000, seeds 1-5) the same inliers and F within a
    // relative 2e-12.
    Eigen::Matrix3d fitted;
    if (supportFit)
        keepIfCheaper(supportFit->F);
    else if (support.size() >= 8 && fundamental8pt(pts.data(), nullptr, (int)pts.size(), true, fitted) == 1)
        keepIfCheaper(fitted);
    if (fourPointFit) {
        pts.clear();
        for (int i : support)
            for (int k = 0; k < 4; k++)
                pts.emplace_back(corr[i].x1(k), corr[i].y1(k), corr[i].x2(k), corr[i].y2(k));
        if (fundamental8pt(pts.data(), nullptr, (int)pts.size(), true, fitted) == 1) keepIfCheaper(fitted);
        // A small support on or near a plane leaves a two-dimensional family of F's: the closest
        // rank-2 matrix to one member of it can lose most of the support, where members of the
        // family itself are of rank 2 already. At N = 100 and 10% inliers (scene seeds
        // 300000-300299, which no test uses) 250 -> 262 successes of 300 without a plane and
        // 257 -> 271 with one; the search's training sets 17912 -> 17925 of 18240. Only below
        // kPencilSupport members.
        if (support.size() < kPencilSupport) {
            Eigen::Matrix3d pencil[3];
            const int count = fundamentalPencil(pts.data(), (int)pts.size(), pencil);
            for (int k = 0; k < count; k++) keepIfCheaper(pencil[k]);
            // A small support on which a homography holds four members or more (a plane): the
            // rank-2 fits above can drop its members off the plane, which F = [e']_x H keeps
            // (plane_parallax.hpp). Only when the best start so far has lost a member. At N = 100 and 10%
            // inliers with a plane (scene seeds 300000-300999) 894 -> 927 successes of 1000 (before the
            // search's own completion), without one 951 -> 956; training sets 17938 -> 17941 of 18240.
            size_t held = 0;
            for (int i : support) held += std::binary_search(inliers.begin(), inliers.end(), i);
            Eigen::Matrix3d H, parallax;
            std::vector<int> off;
            if (planeParallax && held < support.size() && supportPlane(corr, support, threshold, H, off) &&
                parallaxModel(corr, H, off, (int)off.size(), threshold, parallax))
                keepIfCheaper(parallax);
        }
    }
    // No fit to start from: the search's model is the start.
    if (!(cost < HUGE_VAL)) cost = sampsonCost(corr, F, thr2, inliers);
    if (!normalized || iterations <= 0 || inliers.size() < 8) return F.allFinite() && F.norm() > 0;
    // The first round's normal matrix, from the inliers of the chosen start (the search's model).
    if (!haveMoments) {
        for (int i : inliers) {
            const SiftCorrespondence& c = corr[i];
            double g;
            epipolarResidual(F, c.x1(0), c.y1(0), c.x2(0), c.y2(0), g);
            addCentre(moments, c, t1, t2, sampsonWeight(g));
        }
    }
    for (int it = 0; it < iterations && inliers.size() >= 8; it++) {
        const Matrix9d M = moments.normalMatrix();
        if (fundamentalFromNormalMatrix(M, t1, t2, true, fitted) != 1) break;
        // The gain of the step, predicted from the normal matrix (the weights held): the inliers'
        // share of the cost times the fall of their weighted algebraic cost. Where it is under the
        // convergence bar, the pass that would measure it is not made, and F stays. At 70% inliers
        // the one step of most calls gained 1e-5 to 1e-6 of the cost, and its pass was a third of
        // the refinement. Only for a well-spread support: near a small region the prediction missed
        // a step that kept one more inlier off the region (1 of the 4560 training scenes of
        // samples/beem_search_training). On the 120 refinement scenes the same inliers and a median
        // true-inlier error of 0.200266 px instead of 0.200280; benchmark: 2-5% less time at 70%
        // inliers.
        if (fitIsStart) {
            const double c0 = weightedAlgebraicCost(M, F, t1, t2),
                         c1 = weightedAlgebraicCost(M, fitted, t1, t2);
            const double inlierCost = cost - (double)(corr.size() - inliers.size()) * thr2;
            if (!(c0 > 0) || inlierCost * (c0 - c1) / c0 < kConverged * cost) break;
        }
        const double nextCost = weightedPass(corr, fitted, thr2, t1, t2, next, nextMoments);
        if (!(nextCost < cost)) break;
        const bool converged = cost - nextCost < kConverged * cost;
        F = fitted;
        cost = nextCost;
        inliers.swap(next);
        std::swap(moments, nextMoments);
        if (converged) break;
    }
    return F.allFinite() && F.norm() > 0;
}

}  // namespace detail
}  // namespace beem
}  // namespace cv
