// This file is part of the beem module. See README.md at the top of the repository.
#include "two_sift_points.hpp"

#include "precomp.hpp"

namespace cv {
namespace beem {

void twoSiftPoints(const KeyPoint& keypoint, double pointOffset, Point2d points[4]) {
    const double l = pointOffset * keypoint.size;
    const double theta = keypoint.angle * CV_PI / 180.0;
    points[0] = Point2d(keypoint.pt.x, keypoint.pt.y);
    // The directions theta, theta + 120 and theta + 240 degrees, the last two by rotating the first
    // (one sine and cosine per keypoint instead of three: the estimator computes 2 |C| of these).
    const double c = std::cos(theta), s = std::sin(theta);
    const double half = -0.5, root = 0.86602540378443864676;  // cos and sin of 120 degrees
    const double directions[3][2] = {
        {c, s}, {c * half - s * root, s * half + c * root}, {c * half + s * root, s * half - c * root}};
    for (int k = 1; k < 4; k++)
        points[k] =
            Point2d(keypoint.pt.x + l * directions[k - 1][0], keypoint.pt.y + l * directions[k - 1][1]);
}

}  // namespace beem
}  // namespace cv
