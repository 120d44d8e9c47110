// This file is part of the beem module. See README.md at the top of the repository.
#include "final_refinement.hpp"

#include <Eigen/SVD>

#include "precomp.hpp"

namespace cv {
namespace beem {
namespace detail {

namespace {

void centreInliers(const std::vector<PointPair>& centres, const Eigen::Matrix3d& F, double thr2,
                   std::vector<int>& out) {
    out.clear();
    for (int i = 0; i < (int)centres.size(); i++) {
        const PointPair& p = centres[i];
        if (sampsonSquared(F, p[0], p[1], p[2], p[3]) <= thr2) out.push_back(i);
    }
}

double sampsonCost(const std::vector<PointPair>& centres, const std::vector<int>& set,
                   const Eigen::Matrix3d& F, double thr2) {
    // Truncated at the threshold, so that a refit cannot win by pushing points out of the set.
    double cost = 0;
    for (int i : set) {
        const PointPair& p = centres[i];
        cost += std::min(thr2, sampsonSquared(F, p[0], p[1], p[2], p[3]));
    }
    return cost + thr2 * (double)(centres.size() - set.size());
}

Eigen::Matrix3d rank2(const Eigen::Matrix3d& F) {
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(F, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Vector3d s = svd.singularValues();
    s(2) = 0;
    Eigen::Matrix3d R = svd.matrixU() * s.asDiagonal() * svd.matrixV().transpose();
    return R / R.norm();
}

}  // namespace

bool refineFinalModel(const std::vector<PointPair>& centres, const Eigen::Matrix3d& start,
                      const std::vector<int>& support, double threshold, int iterations, Eigen::Matrix3d& F,
                      std::vector<int>& inliers) {
    const double thr2 = threshold * threshold;
    std::vector<PointPair> pts;
    std::vector<double> weights;
    auto fitOn = [&](const std::vector<int>& set, const Eigen::Matrix3d* previous, Eigen::Matrix3d& out) {
        pts.clear();
        weights.clear();
        for (int i : set) {
            const PointPair& p = centres[i];
            pts.push_back(p);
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
    Eigen::Matrix3d fitted;
    if (support.size() >= 8 && fitOn(support, nullptr, fitted)) F = fitted;
    centreInliers(centres, F, thr2, inliers);
    double cost = sampsonCost(centres, inliers, F, thr2);
    std::vector<int> next;
    for (int it = 0; it < iterations && inliers.size() >= 8; it++) {
        if (!fitOn(inliers, &F, fitted)) break;
        centreInliers(centres, fitted, thr2, next);
        const double nextCost = sampsonCost(centres, next, fitted, thr2);
        if (!(nextCost < cost)) break;
        F = fitted;
        cost = nextCost;
        inliers.swap(next);
    }
    return F.allFinite() && F.norm() > 0;
}

}  // namespace detail
}  // namespace beem
}  // namespace cv
