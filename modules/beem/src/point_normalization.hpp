// This file is part of the beem module. See README.md at the top of the repository.
#ifndef OPENCV_BEEM_POINT_NORMALIZATION_HPP
#define OPENCV_BEEM_POINT_NORMALIZATION_HPP

#include <Eigen/Core>
#include <cmath>

#include "fundamental_solvers.hpp"

namespace cv {
namespace beem {
namespace detail {

/** Hartley's normalization: translate to the centroid, scale to a root-mean-square distance of
    sqrt(2) (the mean distance would need a square root per point). */
struct Normalization {
    double cx = 0, cy = 0, s = 1;
    Eigen::Matrix3d matrix() const {
        Eigen::Matrix3d T;
        T << s, 0, -s * cx, 0, s, -s * cy, 0, 0, 1;
        return T;
    }
};

/** The normalizations of both views of the (optionally weighted) pairs; false when a view has no
    weight or no spread. */
inline bool computeNormalizations(const PointPair* pairs, const double* weights, int n, Normalization& t1,
                                  Normalization& t2) {
    double sw = 0, s[4] = {0, 0, 0, 0};
    for (int i = 0; i < n; i++) {
        const double w = weights ? weights[i] : 1.0;
        sw += w;
        for (int k = 0; k < 4; k++) s[k] += w * pairs[i][k];
    }
    if (!(sw > 0)) return false;
    t1.cx = s[0] / sw;
    t1.cy = s[1] / sw;
    t2.cx = s[2] / sw;
    t2.cy = s[3] / sw;
    double d1 = 0, d2 = 0;
    for (int i = 0; i < n; i++) {
        const double w = weights ? weights[i] : 1.0;
        const double dx1 = pairs[i][0] - t1.cx, dy1 = pairs[i][1] - t1.cy;
        const double dx2 = pairs[i][2] - t2.cx, dy2 = pairs[i][3] - t2.cy;
        d1 += w * (dx1 * dx1 + dy1 * dy1);
        d2 += w * (dx2 * dx2 + dy2 * dy2);
    }
    d1 /= sw;
    d2 /= sw;
    if (!(d1 > 1e-24) || !(d2 > 1e-24)) return false;
    t1.s = std::sqrt(2.0 / d1);
    t2.s = std::sqrt(2.0 / d2);
    return true;
}

}  // namespace detail
}  // namespace beem
}  // namespace cv

#endif  // OPENCV_BEEM_POINT_NORMALIZATION_HPP
