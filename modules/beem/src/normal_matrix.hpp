// This file is part of the beem module. See README.md at the top of the repository.
#ifndef OPENCV_BEEM_NORMAL_MATRIX_HPP
#define OPENCV_BEEM_NORMAL_MATRIX_HPP

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>  // the closed-form 3x3 solver of closestRank2
#include <cmath>

#include "point_normalization.hpp"
#include "symmetric_eigenvalues.hpp"

namespace cv {
namespace beem {
namespace detail {

using Matrix9d = Eigen::Matrix<double, 9, 9>;
using Vector9d = Eigen::Matrix<double, 9, 1>;

/** A^T W A of the epipolar constraint rows a_i = (u2 u1, u2 v1, u2, v2 u1, v2 v1, v2, u1, v1, 1) of the
    normalized pairs. The 45 products of the lower triangle are accumulated by hand: for the 10 to
    60 rows of a sample this is several times cheaper than a general matrix product. */
inline Matrix9d epipolarNormalMatrix(const PointPair* pairs, const double* weights, int n,
                                     const Normalization& t1, const Normalization& t2) {
    double acc[45] = {0};
    for (int i = 0; i < n; i++) {
        const PointPair& p = pairs[i];
        const double w = weights ? std::max(0.0, weights[i]) : 1.0;
        const double u1 = (p[0] - t1.cx) * t1.s, v1 = (p[1] - t1.cy) * t1.s;
        const double u2 = (p[2] - t2.cx) * t2.s, v2 = (p[3] - t2.cy) * t2.s;
        const double a[9] = {u2 * u1, u2 * v1, u2, v2 * u1, v2 * v1, v2, u1, v1, 1.0};
        int k = 0;
        for (int r = 0; r < 9; r++) {
            const double wr = w * a[r];
            for (int c = 0; c <= r; c++) acc[k++] += wr * a[c];
        }
    }
    Matrix9d M;
    int k = 0;
    for (int r = 0; r < 9; r++)
        for (int c = 0; c <= r; c++) M(r, c) = M(c, r) = acc[k++];
    return M;
}

/** The closest rank-2 matrix (Frobenius norm) to F: F (I - v v^T), v the right singular vector of
    the smallest singular value, from the closed-form eigensolver of the 3x3 F^T F. */
inline Eigen::Matrix3d closestRank2(const Eigen::Matrix3d& F) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
    eig.computeDirect(F.transpose() * F);
    const Eigen::Vector3d v = eig.eigenvectors().col(0);
    return F - (F * v) * v.transpose();
}

/** An orthonormal basis of the @p dimension-dimensional (near-)null space of the symmetric positive
    semi-definite M (dimension 1 or 2). Only two facts about the spectrum are needed: how many
    eigenvalues are near zero (more than @p dimension: the fit is degenerate, return false) and a
    value just below the smallest. Both come from Sturm counts on M's tridiagonal form, which costs
    a fraction of an eigensolver; inverse iteration with that shift then converges in two steps.
    (Unshifted inverse iteration was tried and was slower: on noisy samples the next eigenvalue is
    too close to the smallest for it to converge in a few steps.) */
inline bool nullSpace(const Matrix9d& M, int dimension, Vector9d* basis) {
    const Tridiagonal9 T(M);
    const double scale = T.largestUpperBound();
    if (!(scale > 0) || !std::isfinite(scale)) return false;
    if (T.countBelow(1e-13 * scale) > dimension) return false;  // rounding leaves ~1e-15
    const double lambda0 = T.smallestLowerBound(1e-3, scale);
    Matrix9d shifted = M;
    shifted.diagonal().array() -= lambda0 - 1e-14 * scale;
    const Eigen::LLT<Matrix9d> llt(shifted);  // positive definite: the shift is below lambda_0
    if (llt.info() != Eigen::Success) return false;
    Vector9d x, y;
    for (int i = 0; i < 9; i++) {  // a fixed, irregular start that no null space is orthogonal to
        x(i) = 1.0 + 0.1 * i - 0.013 * i * i;
        y(i) = (i % 2 ? -1.0 : 1.0) * (0.5 + 0.07 * i);
    }
    for (int iteration = 0; iteration < 2; iteration++) {
        x = llt.solve(x);
        x.normalize();
        if (dimension == 2) {
            y = llt.solve(y);
            y -= x.dot(y) * x;
            y.normalize();
        }
    }
    if (!x.allFinite() || (dimension == 2 && !y.allFinite())) return false;
    basis[0] = x;
    if (dimension == 2) basis[1] = y;
    return true;
}

}  // namespace detail
}  // namespace beem
}  // namespace cv

#endif  // OPENCV_BEEM_NORMAL_MATRIX_HPP
