// This file is part of the beem module. See README.md at the top of the repository.
#include "precomp.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include "fundamental_solvers.hpp"
#include "point_normalization.hpp"

namespace cv {
namespace beem {
namespace detail {

int fundamental8pt(const PointPair* pairs, const double* weights, int n, bool enforceRank2,
                   Eigen::Matrix3d& F) {
    if (n < 8) return 0;
    Normalization t1, t2;
    if (!computeNormalization(pairs, weights, n, 0, t1) || !computeNormalization(pairs, weights, n, 2, t2))
        return 0;
    // The 9x9 normal matrix A^T A is accumulated instead of the n x 9 design matrix, so the cost of
    // the decomposition does not grow with n.
    Eigen::Matrix<double, 9, 9> ata = Eigen::Matrix<double, 9, 9>::Zero();
    for (int i = 0; i < n; i++) {
        const double w = weights ? weights[i] : 1.0;
        if (w <= 0) continue;
        const double u1 = (pairs[i][0] - t1.cx) * t1.s, v1 = (pairs[i][1] - t1.cy) * t1.s;
        const double u2 = (pairs[i][2] - t2.cx) * t2.s, v2 = (pairs[i][3] - t2.cy) * t2.s;
        Eigen::Matrix<double, 9, 1> a;
        a << u2 * u1, u2 * v1, u2, v2 * u1, v2 * v1, v2, u1, v1, 1.0;
        ata.selfadjointView<Eigen::Lower>().rankUpdate(a, w);
    }
    ata = ata.selfadjointView<Eigen::Lower>();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 9, 9>> eig(ata);
    if (eig.info() != Eigen::Success) return 0;
    // A unique solution needs a one-dimensional null space: the second eigenvalue must stand clear.
    const auto& ev = eig.eigenvalues();
    if (!(ev(1) > 1e-12 * ev(8))) return 0;
    Eigen::Matrix<double, 9, 1> f = eig.eigenvectors().col(0);
    Eigen::Matrix3d Fn;
    Fn << f(0), f(1), f(2), f(3), f(4), f(5), f(6), f(7), f(8);
    if (enforceRank2) {
        Eigen::JacobiSVD<Eigen::Matrix3d> svd(Fn, Eigen::ComputeFullU | Eigen::ComputeFullV);
        Eigen::Vector3d s = svd.singularValues();
        s(2) = 0;
        Fn = svd.matrixU() * s.asDiagonal() * svd.matrixV().transpose();
    }
    F = t2.matrix().transpose() * Fn * t1.matrix();
    const double norm = F.norm();
    if (!(norm > 0) || !std::isfinite(norm)) return 0;
    F /= norm;
    return 1;
}

}  // namespace detail

int fundamentalFromEightPoints(const std::vector<Point2d>& points1, const std::vector<Point2d>& points2,
                               bool enforceRank2, Matx33d& F) {
    CV_Assert(points1.size() == points2.size());
    std::vector<detail::PointPair> pairs(points1.size());
    for (size_t i = 0; i < pairs.size(); i++)
        pairs[i] << points1[i].x, points1[i].y, points2[i].x, points2[i].y;
    Eigen::Matrix3d Fe;
    const int count = detail::fundamental8pt(pairs.data(), nullptr, (int)pairs.size(), enforceRank2, Fe);
    if (count)
        for (int r = 0; r < 3; r++)
            for (int c = 0; c < 3; c++) F(r, c) = Fe(r, c);
    return count;
}

}  // namespace beem
}  // namespace cv
