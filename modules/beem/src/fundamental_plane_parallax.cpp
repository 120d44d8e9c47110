// This file is part of the beem module. See README.md at the top of the repository.
#include <Eigen/Eigenvalues>

#include "fundamental_solvers.hpp"
#include "point_normalization.hpp"
#include "precomp.hpp"

namespace cv {
namespace beem {
namespace detail {

int fundamentalPlaneParallax(const Eigen::Matrix3d& H, const PointPair* off, int n, Eigen::Matrix3d& F) {
    if (n < 2) return 0;
    // Each pair off the plane puts the epipole e' on the line through x2 and H x1 (x2, H x1 and e'
    // are the images of three collinear points: the scene point, its projection through the first
    // centre onto the plane, and the first centre). In view 2's normalized frame, e' minimises
    // sum (l . e')^2 / (l_1^2 + l_2^2) at |e'| = 1: the squared distances of e' to the lines l,
    // in an algebraic form that also holds an epipole at infinity.
    Normalization t1, t2;
    if (!computeNormalizations(off, nullptr, n, t1, t2)) return 0;
    const Eigen::Matrix3d T2 = t2.matrix();
    const Eigen::Matrix3d G = T2 * H;  // x1 in pixels to view 2's normalized frame
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    for (int i = 0; i < n; i++) {
        const Eigen::Vector3d mapped = G * Eigen::Vector3d(off[i][0], off[i][1], 1);
        const Eigen::Vector3d x2(t2.s * (off[i][2] - t2.cx), t2.s * (off[i][3] - t2.cy), 1);
        const Eigen::Vector3d l = x2.cross(mapped);
        const double g = l(0) * l(0) + l(1) * l(1);
        if (!(g > 1e-24)) continue;  // x2 on the plane's transfer: no line
        A.noalias() += l * l.transpose() / g;
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(A);
    if (eig.info() != Eigen::Success) return 0;
    // Concurrent lines fix e'; lines that are one line (one pair, or pairs on a line with e') do not.
    const double scale = A.trace();
    if (!(scale > 0 && std::isfinite(scale)) || !(eig.eigenvalues()(1) > 1e-12 * scale)) return 0;
    // F = [e']_x H in pixels: x2^T T2^T [e~]_x T2 H x1, with e~ the epipole in the normalized frame.
    F = T2.transpose() * crossMatrix(eig.eigenvectors().col(0)) * G;
    const double norm = F.norm();
    if (!(norm > 0) || !F.allFinite()) return 0;
    F /= norm;
    return 1;
}

}  // namespace detail
}  // namespace beem
}  // namespace cv
