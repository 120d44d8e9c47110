// This file is part of the beem module. See README.md at the top of the repository.
#include <Eigen/LU>

#include "fundamental_solvers.hpp"
#include "normal_matrix.hpp"
#include "point_normalization.hpp"
#include "precomp.hpp"

namespace cv {
namespace beem {
namespace detail {

int homography4pt(const PointPair pairs[4], Eigen::Matrix3d& H) {
    // Each view's first three points, scaled so that they sum to its fourth, are the columns of the
    // matrix that maps the projective basis onto that view; H is the second view's times the
    // inverse of the first's. (A general 8 x 8 solve with full pivoting was a third of the plane
    // test's cost at |S| = 60.)
    Eigen::Matrix3d basis[2];
    for (int view = 0; view < 2; view++) {
        const int x = 2 * view, y = 2 * view + 1;
        Eigen::Matrix3d A;
        for (int k = 0; k < 3; k++) A.col(k) << pairs[k][x], pairs[k][y], 1;
        const double det = A.determinant();
        // Coordinates of order one: three on a line leave a determinant at rounding level.
        if (!(std::abs(det) > 1e-10)) return 0;
        const Eigen::Vector3d scale = A.inverse() * Eigen::Vector3d(pairs[3][x], pairs[3][y], 1);
        basis[view] = A * scale.asDiagonal();
    }
    H = basis[1] * basis[0].inverse();
    return H.allFinite() ? 1 : 0;
}

// The plane test of SupportDegeneracy has its own least-squares fit, on centres it has already
// normalized (its results are kept as they were measured); this one normalizes the pairs itself,
// for the few supports of plane_parallax.cpp.
int homographyLeastSquares(const PointPair* pairs, int n, Eigen::Matrix3d& H) {
    if (n < 4) return 0;
    Normalization t1, t2;
    if (!computeNormalizations(pairs, nullptr, n, t1, t2)) return 0;
    // The DLT in the normalized frames: h minimises the algebraic error sum |x2 x (H x1)|^2 (two rows
    // a pair) at |h| = 1, the null vector of the normal matrix (nullSpace: none when a second
    // eigenvalue is near zero, for three of four on a line, or copies).
    Matrix9d M = Matrix9d::Zero();
    Vector9d r1, r2;
    for (int i = 0; i < n; i++) {
        const double x = t1.s * (pairs[i][0] - t1.cx), y = t1.s * (pairs[i][1] - t1.cy);
        const double u = t2.s * (pairs[i][2] - t2.cx), v = t2.s * (pairs[i][3] - t2.cy);
        r1 << x, y, 1, 0, 0, 0, -u * x, -u * y, -u;
        r2 << 0, 0, 0, x, y, 1, -v * x, -v * y, -v;
        M.selfadjointView<Eigen::Lower>().rankUpdate(r1);
        M.selfadjointView<Eigen::Lower>().rankUpdate(r2);
    }
    M.triangularView<Eigen::StrictlyUpper>() = M.transpose();
    Vector9d h;
    if (!nullSpace(M, 1, &h)) return 0;
    Eigen::Matrix3d Hn;
    Hn << h(0), h(1), h(2), h(3), h(4), h(5), h(6), h(7), h(8);
    H = t2.matrix().inverse() * Hn * t1.matrix();
    const double norm = H.norm();
    if (!(norm > 0) || !H.allFinite()) return 0;
    H /= norm;
    return 1;
}

}  // namespace detail
}  // namespace beem
}  // namespace cv
