// This file is part of the beem module. See README.md at the top of the repository.
#ifndef OPENCV_BEEM_FUNDAMENTAL_SOLVERS_HPP
#define OPENCV_BEEM_FUNDAMENTAL_SOLVERS_HPP

#include <Eigen/Core>

namespace cv {
namespace beem {
namespace detail {

/** One point correspondence (x1, y1, x2, y2) in pixels. */
using PointPair = Eigen::Vector4d;

/** Normalized eight-point algorithm on n >= 8 pairs, optionally weighted (IRLS), with or without
    the rank-2 projection. Returns the number of solutions (1, or 0 if degenerate). */
int fundamental8pt(const PointPair* pairs, const double* weights, int n, bool enforceRank2,
                   Eigen::Matrix3d& F);

/** Seven-point algorithm on exactly seven pairs. Returns the number of real solutions (0..3). */
int fundamental7pt(const PointPair* pairs, Eigen::Matrix3d F[3]);

/** The seven-point algorithm on n >= 7 pairs: the rank-2 members of the pencil spanned by the
    two-dimensional least-squares null space of the normalized pairs (for n = 7, fundamental7pt).
    Returns the number of real solutions (0..3), in pixel coordinates at unit norm. */
int fundamentalPencil(const PointPair* pairs, int n, Eigen::Matrix3d F[3]);

/** The homography x2 ~ H x1 through four pairs, in coordinates of order one (normalized). Returns the
    number of solutions (1, or 0 when three of the points lie on a line in either view). */
int homography4pt(const PointPair pairs[4], Eigen::Matrix3d& H);

/** The least-squares homography x2 ~ H x1 of n >= 4 pairs (normalized DLT), at unit norm. Returns
    the number of solutions (1, or 0 when the pairs do not determine one). */
int homographyLeastSquares(const PointPair* pairs, int n, Eigen::Matrix3d& H);

/** The cross-product matrix [e]_x: [e]_x v = e x v. */
inline Eigen::Matrix3d crossMatrix(const Eigen::Vector3d& e) {
    Eigen::Matrix3d m;
    m << 0, -e(2), e(1), e(2), 0, -e(0), -e(1), e(0), 0;
    return m;
}

/** Plane and parallax (Hartley and Zisserman, section 13.3): F = [e']_x H for a scene plane's
    homography H and n >= 2 pairs off that plane (of at least two scene points: the four points of
    one SIFT correspondence fix e' along one line only), e' the least-squares meeting point of their
    lines x2 x (H x1). F is of rank 2 and holds every pair that H maps exactly. Returns the number of
    solutions (1, or 0 when the lines do not fix e'), in pixel coordinates at unit norm. */
int fundamentalPlaneParallax(const Eigen::Matrix3d& H, const PointPair* off, int n, Eigen::Matrix3d& F);

/** The epipolar residual r = x2^T F x1 of (x1, y1) <-> (x2, y2) and, in @p g, its squared gradient
    in the four coordinates: the Sampson distance is r / sqrt(g). */
inline double epipolarResidual(const Eigen::Matrix3d& F, double x1, double y1, double x2, double y2,
                               double& g) {
    const double a = F(0, 0) * x1 + F(0, 1) * y1 + F(0, 2);
    const double b = F(1, 0) * x1 + F(1, 1) * y1 + F(1, 2);
    const double c = F(2, 0) * x1 + F(2, 1) * y1 + F(2, 2);
    const double d = F(0, 0) * x2 + F(1, 0) * y2 + F(2, 0);
    const double e = F(0, 1) * x2 + F(1, 1) * y2 + F(2, 1);
    g = a * a + b * b + d * d + e * e;
    return x2 * a + y2 * b + c;
}

/** Squared Sampson distance of (x1, y1) <-> (x2, y2) from F (x2^T F x1 = 0), and in @p g the
    squared gradient norm (epipolarResidual). */
inline double sampsonSquared(const Eigen::Matrix3d& F, double x1, double y1, double x2, double y2,
                             double& g) {
    const double r = epipolarResidual(F, x1, y1, x2, y2, g);
    return g > 0 ? r * r / g : (r == 0 ? 0 : HUGE_VAL);
}

/** Squared Sampson distance of (x1, y1) <-> (x2, y2) from F (x2^T F x1 = 0). */
inline double sampsonSquared(const Eigen::Matrix3d& F, double x1, double y1, double x2, double y2) {
    double g;
    return sampsonSquared(F, x1, y1, x2, y2, g);
}

/** Whether the squared Sampson distance is at most @p thr2, tested as r^2 <= thr2 * g, without
    the division (the same verdict as sampsonSquared(...) <= thr2, a zero gradient included). */
inline bool withinSampson(const Eigen::Matrix3d& F, double x1, double y1, double x2, double y2, double thr2) {
    double g;
    const double r = epipolarResidual(F, x1, y1, x2, y2, g);
    return r * r <= thr2 * g;
}

}  // namespace detail
}  // namespace beem
}  // namespace cv

#endif  // OPENCV_BEEM_FUNDAMENTAL_SOLVERS_HPP
