// This file is part of the beem module. See README.md at the top of the repository.
#ifndef OPENCV_BEEM_NORMAL_MATRIX_HPP
#define OPENCV_BEEM_NORMAL_MATRIX_HPP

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
    normalized pairs. Entry (r, c) is a sum of X2[r/3] X2[c/3] X1[r%3] X1[c%3] with X = (u, v, 1),
    so the 45 distinct entries are built from 36 sums of a second-view monomial (u2^2, u2 v2, v2^2,
    u2, v2, 1) times a first-view one: for the 10 to 60 rows of a sample this accumulation is
    several times cheaper than a general matrix product, and cheaper than summing the 45 products. */
inline Matrix9d epipolarNormalMatrix(const PointPair* pairs, const double* weights, int n,
                                     const Normalization& t1, const Normalization& t2) {
    double acc[6][6] = {{0}};
    for (int i = 0; i < n; i++) {
        const PointPair& p = pairs[i];
        const double w = weights ? std::max(0.0, weights[i]) : 1.0;
        const double u1 = (p[0] - t1.cx) * t1.s, v1 = (p[1] - t1.cy) * t1.s;
        const double u2 = (p[2] - t2.cx) * t2.s, v2 = (p[3] - t2.cy) * t2.s;
        const double m1[6] = {u1 * u1, u1 * v1, v1 * v1, u1, v1, 1.0};
        const double m2[6] = {w * u2 * u2, w * u2 * v2, w * v2 * v2, w * u2, w * v2, w};
        for (int a = 0; a < 6; a++)
            for (int b = 0; b < 6; b++) acc[a][b] += m2[a] * m1[b];
    }
    // The monomial of X[i] X[j] (i, j in 0..2) in the order above.
    static const int monomial[3][3] = {{0, 1, 3}, {1, 2, 4}, {3, 4, 5}};
    Matrix9d M;
    for (int r = 0; r < 9; r++)
        for (int c = 0; c <= r; c++) M(r, c) = M(c, r) = acc[monomial[r / 3][c / 3]][monomial[r % 3][c % 3]];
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
    value just below the smallest. Both come from M's tridiagonal form (a Sturm count, then Newton's
    method), which costs a fraction of an eigensolver. Inverse iteration with that shift converges
    in two steps, and on the tridiagonal form each step is O(9); the reflections then map the basis
    back. (Unshifted inverse iteration was tried and was slower: on noisy samples the next
    eigenvalue is too close to the smallest for it to converge in a few steps.) */
inline bool nullSpace(const Matrix9d& M, int dimension, Vector9d* basis) {
    const Tridiagonal9 T(M);
    const double scale = T.trace();
    if (!(scale > 0) || !std::isfinite(scale)) return false;
    if (T.countBelow(1e-14 * scale) > dimension) return false;  // rounding leaves ~1e-16 of it
    const double sigma = T.smallestLowerBound(1e-3, scale) - 1e-15 * scale;
    const double tiny = 1e-300;
    double x[9], y[9];
    for (int i = 0; i < 9; i++) {  // a fixed, irregular start that no null space is orthogonal to
        x[i] = 1.0 + 0.1 * i - 0.013 * i * i;
        y[i] = (i % 2 ? -1.0 : 1.0) * (0.5 + 0.07 * i);
    }
    for (int iteration = 0; iteration < 2; iteration++) {
        T.solveShifted(sigma, tiny, x);
        double nx = 0;
        for (int i = 0; i < 9; i++) nx += x[i] * x[i];
        nx = std::sqrt(nx);
        if (!(nx > 0) || !std::isfinite(nx)) return false;
        for (int i = 0; i < 9; i++) x[i] /= nx;
        if (dimension == 2) {
            T.solveShifted(sigma, tiny, y);
            double xy = 0, ny = 0;
            for (int i = 0; i < 9; i++) xy += x[i] * y[i];
            for (int i = 0; i < 9; i++) y[i] -= xy * x[i];
            for (int i = 0; i < 9; i++) ny += y[i] * y[i];
            ny = std::sqrt(ny);
            if (!(ny > 0) || !std::isfinite(ny)) return false;
            for (int i = 0; i < 9; i++) y[i] /= ny;
        }
    }
    T.toOriginalBasis(x, basis[0]);
    if (dimension == 2) T.toOriginalBasis(y, basis[1]);
    return true;
}

}  // namespace detail
}  // namespace beem
}  // namespace cv

#endif  // OPENCV_BEEM_NORMAL_MATRIX_HPP
