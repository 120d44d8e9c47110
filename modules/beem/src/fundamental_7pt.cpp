// This file is part of the beem module. See README.md at the top of the repository.
#include "precomp.hpp"

#include <Eigen/Eigenvalues>

#include "fundamental_solvers.hpp"
#include "point_normalization.hpp"

namespace cv {
namespace beem {
namespace detail {

int fundamental7pt(const PointPair* pairs, Eigen::Matrix3d F[3]) {
    Normalization t1, t2;
    if (!computeNormalization(pairs, nullptr, 7, 0, t1) || !computeNormalization(pairs, nullptr, 7, 2, t2))
        return 0;
    Eigen::Matrix<double, 9, 9> ata = Eigen::Matrix<double, 9, 9>::Zero();
    for (int i = 0; i < 7; i++) {
        const double u1 = (pairs[i][0] - t1.cx) * t1.s, v1 = (pairs[i][1] - t1.cy) * t1.s;
        const double u2 = (pairs[i][2] - t2.cx) * t2.s, v2 = (pairs[i][3] - t2.cy) * t2.s;
        Eigen::Matrix<double, 9, 1> a;
        a << u2 * u1, u2 * v1, u2, v2 * u1, v2 * v1, v2, u1, v1, 1.0;
        ata.selfadjointView<Eigen::Lower>().rankUpdate(a);
    }
    ata = ata.selfadjointView<Eigen::Lower>();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 9, 9>> eig(ata);
    if (eig.info() != Eigen::Success) return 0;
    const auto& ev = eig.eigenvalues();
    // Seven points in general position leave a two-dimensional null space, no larger.
    if (!(ev(2) > 1e-12 * ev(8))) return 0;
    Eigen::Matrix3d F1, F2;
    const auto f1 = eig.eigenvectors().col(0), f2 = eig.eigenvectors().col(1);
    F1 << f1(0), f1(1), f1(2), f1(3), f1(4), f1(5), f1(6), f1(7), f1(8);
    F2 << f2(0), f2(1), f2(2), f2(3), f2(4), f2(5), f2(6), f2(7), f2(8);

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

int fundamentalFromSevenPoints(const std::vector<Point2d>& points1, const std::vector<Point2d>& points2,
                               std::vector<Matx33d>& Fs) {
    CV_Assert(points1.size() == 7 && points2.size() == 7);
    detail::PointPair pairs[7];
    for (int i = 0; i < 7; i++) pairs[i] << points1[i].x, points1[i].y, points2[i].x, points2[i].y;
    Eigen::Matrix3d F[3];
    const int count = detail::fundamental7pt(pairs, F);
    Fs.resize(count);
    for (int k = 0; k < count; k++)
        for (int r = 0; r < 3; r++)
            for (int c = 0; c < 3; c++) Fs[k](r, c) = F[k](r, c);
    return count;
}

}  // namespace beem
}  // namespace cv
