// This file is part of the beem module. See README.md at the top of the repository.
#include "precomp.hpp"

#include "fundamental_solvers.hpp"

namespace cv {
namespace beem {

static Eigen::Matrix3d toEigen(const Matx33d& F) {
    Eigen::Matrix3d E;
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++) E(r, c) = F(r, c);
    return E;
}

double sampsonDistance(const Matx33d& F, const Point2d& x1, const Point2d& x2) {
    return std::sqrt(detail::sampsonSquared(toEigen(F), x1.x, x1.y, x2.x, x2.y));
}

bool isSiftConsistent(const Matx33d& F, const KeyPoint& k1, const KeyPoint& k2, double threshold,
                      double pointOffset) {
    Point2d p1[4], p2[4];
    twoSiftPoints(k1, pointOffset, p1);
    twoSiftPoints(k2, pointOffset, p2);
    const Eigen::Matrix3d E = toEigen(F);
    if (detail::sampsonSquared(E, p1[0].x, p1[0].y, p2[0].x, p2[0].y) > threshold * threshold) return false;
    // Sizes are diameters; the paper's SIFT scale s is the radius-like sigma, size / 2.
    const double off2 = threshold * threshold * (0.5 * k1.size) * (0.5 * k2.size);
    for (int k = 1; k < 4; k++)
        if (detail::sampsonSquared(E, p1[k].x, p1[k].y, p2[k].x, p2[k].y) > off2) return false;
    return true;
}

}  // namespace beem
}  // namespace cv
