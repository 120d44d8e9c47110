// This file is part of the beem module. See README.md at the top of the repository.
#ifndef OPENCV_BEEM_POINT_NORMALIZATION_HPP
#define OPENCV_BEEM_POINT_NORMALIZATION_HPP

#include <Eigen/Core>
#include <cmath>

#include "fundamental_solvers.hpp"

namespace cv {
namespace beem {
namespace detail {

/** Hartley's normalization: translate to the centroid, scale to a mean distance of sqrt(2). */
struct Normalization {
    double cx = 0, cy = 0, s = 1;
    Eigen::Matrix3d matrix() const {
        Eigen::Matrix3d T;
        T << s, 0, -s * cx, 0, s, -s * cy, 0, 0, 1;
        return T;
    }
};

/** Normalization of one view of the pairs (offset 0: first view, 2: second view). */
inline bool computeNormalization(const PointPair* pairs, const double* weights, int n, int offset,
                                 Normalization& t) {
    double sw = 0, sx = 0, sy = 0;
    for (int i = 0; i < n; i++) {
        const double w = weights ? weights[i] : 1.0;
        sw += w;
        sx += w * pairs[i][offset];
        sy += w * pairs[i][offset + 1];
    }
    if (!(sw > 0)) return false;
    t.cx = sx / sw;
    t.cy = sy / sw;
    double sd = 0;
    for (int i = 0; i < n; i++) {
        const double w = weights ? weights[i] : 1.0;
        const double dx = pairs[i][offset] - t.cx, dy = pairs[i][offset + 1] - t.cy;
        sd += w * std::sqrt(dx * dx + dy * dy);
    }
    sd /= sw;
    if (!(sd > 1e-12)) return false;
    t.s = std::sqrt(2.0) / sd;
    return true;
}

}  // namespace detail
}  // namespace beem
}  // namespace cv

#endif  // OPENCV_BEEM_POINT_NORMALIZATION_HPP
