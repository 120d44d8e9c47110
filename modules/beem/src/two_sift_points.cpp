// This file is part of the beem module. See README.md at the top of the repository.
#include "two_sift_points.hpp"

#include "precomp.hpp"

namespace cv {
namespace beem {

namespace detail {

void keypointDirections(const std::vector<KeyPoint>& keypoints, const std::vector<int>& indices,
                        std::vector<float>& c, std::vector<float>& s) {
    const size_t n = indices.size();
    std::vector<float> angle(n);
    for (size_t j = 0; j < n; j++) {
        float a = keypoints[(size_t)indices[j]].angle;
        // polarToCart's range reduction gives infinities for angles of about 1e30 degrees (std::cos
        // a direction): a finite angle is brought into [0, 360) first (detectors give it already).
        if (!(a >= 0 && a < 360)) {
            a = std::fmod(a, 360.f);
            if (a < 0) a += 360.f;
        }
        angle[j] = a;
    }
    c.resize(n);
    s.resize(n);
    if (n == 0) return;
    // Unit magnitudes (none given), the outputs written in place.
    Mat x(1, (int)n, CV_32F, c.data()), y(1, (int)n, CV_32F, s.data());
    polarToCart(noArray(), Mat(1, (int)n, CV_32F, angle.data()), x, y, true);
}

SiftView siftView(const KeyPoint& keypoint, double pointOffset) {
    std::vector<float> c, s;
    keypointDirections(std::vector<KeyPoint>(1, keypoint), std::vector<int>(1, 0), c, s);
    return siftView(keypoint, pointOffset, c[0], s[0]);
}

}  // namespace detail

void twoSiftPoints(const KeyPoint& keypoint, double pointOffset, Point2d points[4]) {
    // The estimator's own reading of the points (detail::SiftView), so both give the same values.
    const detail::SiftView v = detail::siftView(keypoint, pointOffset);
    for (int k = 0; k < 4; k++) points[k] = Point2d(v.px(k), v.py(k));
}

}  // namespace beem
}  // namespace cv
