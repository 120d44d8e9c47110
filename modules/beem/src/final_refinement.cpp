// This file is part of the beem module. See README.md at the top of the repository.
#include "final_refinement.hpp"

#include "normal_matrix.hpp"
#include "precomp.hpp"

namespace cv {
namespace beem {
namespace detail {

namespace {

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
        const double e = sampsonSquared(F, c.x1(0), c.y1(0), c.x2(0), c.y2(0));
        inliers[count] = i;  // written without a branch, kept when within the threshold
        count += e <= thr2;
        cost += std::min(thr2, e);
    }
    inliers.resize(count);
    return cost;
}

// A support from which the centres alone give a well-posed fit, when it is not degenerate: eight
// times the eight-point minimum.
const size_t kWellPosedSupport = 64;

Eigen::Matrix3d rank2(const Eigen::Matrix3d& F) {
    const Eigen::Matrix3d R = closestRank2(F);
    return R / R.norm();
}

}  // namespace

bool refineFinalModel(const std::vector<SiftCorrespondence>& corr, const Eigen::Matrix3d& start,
                      const std::vector<int>& support, bool wellSpread, double threshold, int iterations,
                      Eigen::Matrix3d& F, std::vector<int>& inliers, bool siftPoints) {
    const double thr2 = threshold * threshold;
    // The four points of each member pin down F where the centres alone cannot (a small or
    // clustered support); a large support that spans the scene does not need them, and with four
    // times the points that fit was a quarter of the refinement's cost at |C| = 8871.
    const bool fourPointFit = siftPoints && (!wellSpread || support.size() < kWellPosedSupport);
    // Sized once for the largest fit: at |C| = 8261 the buffers grown by push_back were a quarter
    // of a call's fresh memory, whose first touch (page faults) costs more time than the arithmetic.
    std::vector<PointPair> pts;
    std::vector<double> weights;
    pts.reserve(fourPointFit ? std::max(corr.size(), 4 * support.size()) : corr.size());
    weights.reserve(corr.size());
    auto fitOn = [&](const std::vector<int>& set, const Eigen::Matrix3d* previous, Eigen::Matrix3d& out) {
        pts.clear();
        weights.clear();
        for (int i : set) {
            const SiftCorrespondence& c = corr[i];
            pts.emplace_back(c.x1(0), c.y1(0), c.x2(0), c.y2(0));
            const PointPair& p = pts.back();
            double w = 1.0;
            if (previous) {
                // Weighting the algebraic residual by the inverse squared gradient norm of the
                // previous model makes the least-squares cost the Sampson error.
                const Eigen::Matrix3d& G = *previous;
                const Eigen::Vector3d x1(p[0], p[1], 1), x2(p[2], p[3], 1);
                const Eigen::Vector3d l2 = G * x1, l1 = G.transpose() * x2;
                const double g = l2.head<2>().squaredNorm() + l1.head<2>().squaredNorm();
                w = g > 0 ? 1.0 / g : 0.0;
            }
            weights.push_back(w);
        }
        return fundamental8pt(pts.data(), previous ? weights.data() : nullptr, (int)pts.size(), true, out) ==
               1;
    };

    F = rank2(start);
    double cost = sampsonCost(corr, F, thr2, inliers);
    std::vector<int> set;
    auto keepIfCheaper = [&](const Eigen::Matrix3d& candidate) {
        const double c = sampsonCost(corr, candidate, thr2, set);
        if (!(c < cost)) return;
        F = candidate;
        cost = c;
        inliers.swap(set);
    };
    Eigen::Matrix3d fitted;
    if (support.size() >= 8 && fitOn(support, nullptr, fitted)) keepIfCheaper(fitted);
    if (fourPointFit) {
        pts.clear();
        for (int i : support)
            for (int k = 0; k < 4; k++)
                pts.emplace_back(corr[i].x1(k), corr[i].y1(k), corr[i].x2(k), corr[i].y2(k));
        if (fundamental8pt(pts.data(), nullptr, (int)pts.size(), true, fitted) == 1) keepIfCheaper(fitted);
    }
    std::vector<int> next;
    for (int it = 0; it < iterations && inliers.size() >= 8; it++) {
        if (!fitOn(inliers, &F, fitted)) break;
        const double nextCost = sampsonCost(corr, fitted, thr2, next);
        if (!(nextCost < cost)) break;
        // The iteration converges fast (measured: the cost falls by a relative 1e-5, then 1e-8,
        // then 1e-11); once a step gains less than 1e-4 of the cost, the next ones gain less still.
        // On 120 synthetic scenes (seeds from 200000, no test uses them; N = 300-3000, 30-90%
        // inliers) 1e-4 instead of 1e-6 gave the same inliers and median inlier error to 1e-6 px, in
        // 21% less time of the refinement: one step fewer.
        const bool converged = cost - nextCost < 1e-4 * cost;
        F = fitted;
        cost = nextCost;
        inliers.swap(next);
        if (converged) break;
    }
    return F.allFinite() && F.norm() > 0;
}

}  // namespace detail
}  // namespace beem
}  // namespace cv
