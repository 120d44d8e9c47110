// This file is part of the beem module. See README.md at the top of the repository.
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "fundamental_solvers.hpp"
#include "normal_matrix.hpp"
#include "precomp.hpp"

namespace cv {
namespace beem {
namespace detail {

int fundamentalPencil(const PointPair* pairs, int n, Eigen::Matrix3d F[3]) {
    if (n < 7) return 0;
    Normalization t1, t2;
    if (!computeNormalizations(pairs, nullptr, n, t1, t2)) return 0;
    // Seven points in general position leave a two-dimensional null space, no larger: the shifted
    // inverse iteration of nullSpace finds it in two steps. More points leave a least-squares one,
    // the eigenvectors of the two smallest eigenvalues of the normal matrix, where the third can be
    // close to the second (near a plane) and the iteration does not converge in a few steps (off by
    // up to 0.46 in norm on noisy near-planar points): the eigensolver then, on the few small
    // supports of the final refinement that ask for it.
    const Matrix9d M = epipolarNormalMatrix(pairs, nullptr, n, t1, t2);
    Vector9d f[2];
    if (n == 7) {
        if (!nullSpace(M, 2, f)) return 0;
    } else {
        const Eigen::SelfAdjointEigenSolver<Matrix9d> eig(M);
        if (eig.info() != Eigen::Success) return 0;
        const double scale = M.trace();
        // A third (near-)zero eigenvalue: the points do not fix the pencil (all on one plane).
        if (!(scale > 0 && std::isfinite(scale)) || !(eig.eigenvalues()(2) > 1e-14 * scale)) return 0;
        f[0] = eig.eigenvectors().col(0);
        f[1] = eig.eigenvectors().col(1);
    }
    Eigen::Matrix3d F1, F2;
    F1 << f[0](0), f[0](1), f[0](2), f[0](3), f[0](4), f[0](5), f[0](6), f[0](7), f[0](8);
    F2 << f[1](0), f[1](1), f[1](2), f[1](3), f[1](4), f[1](5), f[1](6), f[1](7), f[1](8);

    // det(F2 + x (F1 - F2)) is a cubic in x; its coefficients from four evaluations.
    const Eigen::Matrix3d D = F1 - F2;
    const double d0 = F2.determinant(), d1 = (F2 + D).determinant();
    const double dm = (F2 - D).determinant(), d2 = (F2 + 2 * D).determinant();
    // p(x) = c3 x^3 + c2 x^2 + c1 x + c0
    const double c0 = d0;
    const double c2 = 0.5 * (d1 + dm) - d0;
    const double c3 = (d2 - 2 * d1 + d0 - 2 * c2) / 6.0;  // from the third difference
    const double c1 = d1 - d0 - c2 - c3;
    double roots[3];
    int nroots = 0;
    if (std::abs(c3) > 1e-14 * (std::abs(c2) + std::abs(c1) + std::abs(c0))) {
        Mat coeffs = (Mat_<double>(1, 4) << c3, c2, c1, c0), r;
        nroots = solveCubic(coeffs, r);
        for (int i = 0; i < nroots; i++) roots[i] = r.at<double>(i);
    } else if (std::abs(c2) > 0) {
        const double disc = c1 * c1 - 4 * c2 * c0;
        if (disc >= 0) {
            roots[nroots++] = (-c1 + std::sqrt(disc)) / (2 * c2);
            roots[nroots++] = (-c1 - std::sqrt(disc)) / (2 * c2);
        }
    } else if (std::abs(c1) > 0) {
        roots[nroots++] = -c0 / c1;
    }
    int count = 0;
    const Eigen::Matrix3d T1 = t1.matrix(), T2t = t2.matrix().transpose();
    for (int i = 0; i < nroots; i++) {
        if (!std::isfinite(roots[i])) continue;
        Eigen::Matrix3d Fi = T2t * (F2 + roots[i] * D) * T1;
        const double norm = Fi.norm();
        if (!(norm > 0)) continue;
        F[count++] = Fi / norm;
    }
    return count;
}

}  // namespace detail
}  // namespace beem
}  // namespace cv
