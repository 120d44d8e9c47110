// This file is part of the beem module. See README.md at the top of the repository.
#include "two_sift_points.hpp"

#include "precomp.hpp"

namespace cv {
namespace beem {

void twoSiftPoints(const KeyPoint& keypoint, double pointOffset, Point2d points[4]) {
    // The estimator's own reading of the points (detail::SiftView), so both give the same values.
    const detail::SiftView v = detail::siftView(keypoint, pointOffset);
    for (int k = 0; k < 4; k++) points[k] = Point2d(v.px(k), v.py(k));
}

}  // namespace beem
}  // namespace cv
