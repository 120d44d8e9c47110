// This file is part of the beem module. See README.md at the top of the repository.
#ifndef OPENCV_BEEM_NORMAL_MATRIX_HPP
#define OPENCV_BEEM_NORMAL_MATRIX_HPP

#include <Eigen/Core>
#include <Eigen/Eigenvalues>  // the closed-form 3x3 solver of closestRank2
#include <cmath>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "point_normalization.hpp"

namespace cv {
namespace beem {
namespace detail {

using Matrix9d = Eigen::Matrix<double, 9, 9>;
using Vector9d = Eigen::Matrix<double, 9, 1>;

/** The sums that make up A^T W A for the epipolar constraint rows
    a_i = (u2 u1, u2 v1, u2, v2 u1, v2 v1, v2, u1, v1, 1) of normalized pairs. Entry (r, c) is a sum
    of X2[r/3] X2[c/3] X1[r%3] X1[c%3] with X = (u, v, 1), so its 45 distinct entries are built from
    36 sums of a second-view monomial (u2^2, u2 v2, v2^2, u2, v2, 1) times a first-view one: for the
    10 to 60 rows of a sample this is several times cheaper than a general matrix product, and
    cheaper than summing the 45 products. Rows can also be taken out again (weight -1). */
struct EpipolarMoments {
    // The 36 sums as 18 pairs, which the compiler keeps in SSE2 registers (Eigen's Vector2d).
    Eigen::Vector2d acc[6][3];

    EpipolarMoments() {
        for (int a = 0; a < 6; a++)
            for (int b = 0; b < 3; b++) acc[a][b].setZero();
    }
    void add(double u1, double v1, double u2, double v2, double w) {
        const double m2[6] = {w * u2 * u2, w * u2 * v2, w * v2 * v2, w * u2, w * v2, w};
#if defined(__SSE2__)
        // The same products, with each pair of first-view monomials built in a register: GCC builds
        // Eigen's Vector2d(a, b) of two scalars through the stack, and the 16-byte load of two
        // 8-byte stores waits for them (store forwarding fails), twice a row: on aloe at 1/2 scale
        // that wait was a fifth of the final refinement's time.
        const __m128d m1[3] = {_mm_mul_pd(_mm_set1_pd(u1), _mm_set_pd(v1, u1)), _mm_set_pd(u1, v1 * v1),
                               _mm_set_pd(1.0, v1)};
        for (int a = 0; a < 6; a++) {
            const __m128d s = _mm_set1_pd(m2[a]);
            for (int b = 0; b < 3; b++) {
                double* sum = acc[a][b].data();
                _mm_storeu_pd(sum, _mm_add_pd(_mm_loadu_pd(sum), _mm_mul_pd(s, m1[b])));
            }
        }
#else
        const Eigen::Vector2d m1[3] = {Eigen::Vector2d(u1 * u1, u1 * v1), Eigen::Vector2d(v1 * v1, u1),
                                       Eigen::Vector2d(v1, 1.0)};
        for (int a = 0; a < 6; a++)
            for (int b = 0; b < 3; b++) acc[a][b] += m2[a] * m1[b];
#endif
    }
    Matrix9d normalMatrix() const {
        // Entry (r, c) is sum number 6 m2 + m1, with m the monomial of X[i] X[j] in the order
        // above (0: u^2, 1: u v, 2: v^2, 3: u, 4: v, 5: 1).
        static const unsigned char sumOf[9][9] = {
            {0, 1, 3, 6, 7, 9, 18, 19, 21},       {1, 2, 4, 7, 8, 10, 19, 20, 22},
            {3, 4, 5, 9, 10, 11, 21, 22, 23},     {6, 7, 9, 12, 13, 15, 24, 25, 27},
            {7, 8, 10, 13, 14, 16, 25, 26, 28},   {9, 10, 11, 15, 16, 17, 27, 28, 29},
            {18, 19, 21, 24, 25, 27, 30, 31, 33}, {19, 20, 22, 25, 26, 28, 31, 32, 34},
            {21, 22, 23, 27, 28, 29, 33, 34, 35}};
        const double* sums = acc[0][0].data();  // the 36 sums, row-major in (m2, m1)
        Matrix9d M;
        for (int c = 0; c < 9; c++)
            for (int r = 0; r < 9; r++) M(r, c) = sums[sumOf[r][c]];
        return M;
    }
};

/** A^T W A of the epipolar constraint rows of the pairs, normalized by t1 and t2. */
inline Matrix9d epipolarNormalMatrix(const PointPair* pairs, const double* weights, int n,
                                     const Normalization& t1, const Normalization& t2) {
    EpipolarMoments moments;
    for (int i = 0; i < n; i++) {
        const PointPair& p = pairs[i];
        moments.add((p[0] - t1.cx) * t1.s, (p[1] - t1.cy) * t1.s, (p[2] - t2.cx) * t2.s,
                    (p[3] - t2.cy) * t2.s, weights ? std::max(0.0, weights[i]) : 1.0);
    }
    return moments.normalMatrix();
}

/** The closest rank-2 matrix (Frobenius norm) to F: F (I - v v^T), v the right singular vector of
    the smallest singular value, i.e. the eigenvector of the smallest eigenvalue l0 of G = F^T F.
    Newton's method on G's characteristic cubic, from 0, climbs to l0 without overshooting (all
    roots are real); the adjugate of G - l0 I then has rank one, and its largest column, a cross
    product of two rows, is v. This costs a fraction of the trigonometric closed form of a 3x3
    eigensolver, which the few cases without a clear answer (G - mu I of rank below two: a double
    smallest eigenvalue, or F = 0) still use. */
inline Eigen::Matrix3d closestRank2(const Eigen::Matrix3d& F) {
    const Eigen::Matrix3d G = F.transpose() * F;
    const double c2 = G.trace();
    const double c1 = G(0, 0) * G(1, 1) - G(0, 1) * G(0, 1) + G(0, 0) * G(2, 2) - G(0, 2) * G(0, 2) +
                      G(1, 1) * G(2, 2) - G(1, 2) * G(1, 2);
    const double c0 = G.determinant();
    double mu = 0;  // p(mu) = mu^3 - c2 mu^2 + c1 mu - c0
    for (int it = 0; it < 100 && c2 > 0; it++) {
        const double p = ((mu - c2) * mu + c1) * mu - c0;
        const double dp = (3 * mu - 2 * c2) * mu + c1;
        if (!(p < 0) || !(dp > 0)) break;  // at the root, to rounding
        const double step = -p / dp;
        mu += step;
        if (step <= 1e-15 * c2) break;
    }
    Eigen::Matrix3d H = G;
    H.diagonal().array() -= mu;
    Eigen::Vector3d best = H.row(1).cross(H.row(2)).transpose();
    double bestNorm = best.squaredNorm();
    for (int k = 0; k < 2; k++) {
        const Eigen::Vector3d c = k == 0 ? H.row(2).cross(H.row(0)) : H.row(0).cross(H.row(1));
        const double norm = c.squaredNorm();
        if (norm > bestNorm) {
            best = c;
            bestNorm = norm;
        }
    }
    Eigen::Vector3d v;
    // Rank two means the largest cross product is of the order of the product of the two larger
    // eigenvalues; far below that, the direction is rounding noise.
    if (bestNorm > 1e-20 * c2 * c2 * c2 * c2 && std::isfinite(bestNorm)) {
        v = best / std::sqrt(bestNorm);
    } else {
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
        eig.computeDirect(G);
        v = eig.eigenvectors().col(0);
    }
    return F - (F * v) * v.transpose();
}

/** An orthonormal basis of the @p dimension-dimensional (near-)null space of the symmetric positive
    semi-definite M (dimension 1 or 2) in @p basis; false when it does not have that dimension. Only
    two facts about the spectrum are needed: how many eigenvalues are near zero (more than
    @p dimension: the fit is degenerate) and a value just below the smallest. Both come from M's
    tridiagonal form (a Sturm count, then Laguerre's method), which costs a fraction of an
    eigensolver. Inverse iteration with that shift converges in two steps, and on the tridiagonal
    form each step is O(9); the reflections then map the basis back. (Unshifted inverse iteration
    was tried and was slower: on noisy samples the next eigenvalue is too close to the smallest for
    it to converge in a few steps.)
    Defined once (null_space.cpp), not inline: inlined, the solvers that call it carried their own
    unrolled copies (14-23 KB each), and a call that reached several of them fetched the same code
    several times. Out of line the library's code is 521 KB instead of 563, and a call after the
    caches were flushed misses 12-21% fewer instruction lines in a 512 KB cache (callgrind's
    simulation, one call at N = 300 and 3000: 2285 -> 2008 and 3077 -> 2432), at the same
    instruction count and with the same results. */
bool nullSpace(const Matrix9d& M, int dimension, Vector9d* basis);

/** The eight-point solution from the normal matrix @p M of pairs normalized by t1 and t2, with or
    without the rank-2 projection, in pixel coordinates and unit Frobenius norm. Returns 1, or 0
    when the null space of M is not one-dimensional. */
int fundamentalFromNormalMatrix(const Matrix9d& M, const Normalization& t1, const Normalization& t2,
                                bool enforceRank2, Eigen::Matrix3d& F);

}  // namespace detail
}  // namespace beem
}  // namespace cv

#endif  // OPENCV_BEEM_NORMAL_MATRIX_HPP
