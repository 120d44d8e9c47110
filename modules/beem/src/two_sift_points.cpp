// This file is part of the beem module. See README.md at the top of the repository.
#include "two_sift_points.hpp"

#include "precomp.hpp"

namespace cv {
namespace beem {

void twoSiftPoints(const KeyPoint& keypoint, double pointOffset, Point2d points[4]) {
    const double l = pointOffset * keypoint.size;
    const double theta = keypoint.angle * CV_PI / 180.0;
    points[0] = Point2d(keypoint.pt.x, keypoint.pt.y);
    for (int k = 1; k < 4; k++) {
        const double a = theta + (k - 1) * (2.0 * CV_PI / 3.0);
        points[k] = Point2d(keypoint.pt.x + l * std::cos(a), keypoint.pt.y + l * std::sin(a));
    }
}

}  // namespace beem
}  // namespace cv
