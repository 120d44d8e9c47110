// This file is part of the beem module. See README.md at the top of the repository.
#ifndef OPENCV_BEEM_TWO_SIFT_POINTS_HPP
#define OPENCV_BEEM_TWO_SIFT_POINTS_HPP

#include "precomp.hpp"

namespace cv {
namespace beem {
namespace detail {

/** The four points of both keypoints of one SIFT correspondence and the squared thresholds of its
    consistency test, computed once per call of the estimator. */
struct SiftCorrespondence {
    double x1[4], y1[4];   // first view: centre, then the three points at 0, 120, 240 degrees
    double x2[4], y2[4];   // second view
    double offThreshold2;  // (threshold * sqrt(s1 * s2))^2 for the three extra points
};

}  // namespace detail
}  // namespace beem
}  // namespace cv

#endif  // OPENCV_BEEM_TWO_SIFT_POINTS_HPP
