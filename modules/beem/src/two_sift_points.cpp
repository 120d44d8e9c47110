// This file is part of the beem module. See README.md at the top of the repository.
#include "two_sift_points.hpp"

#include "precomp.hpp"

namespace cv {
namespace beem {

namespace detail {

namespace {
// The cosine and sine of an angle of [0, 360] degrees, in single precision: the nearest multiple of
// 90 degrees taken out (k quarter turns; the rest, within +-45 degrees, is exact), the rest in
// radians into the Taylor polynomials of degree 9 (sine) and 10 (cosine), whose own error there is
// below 2e-9, then turned by the k quarter turns: a swap and two signs, as products with 0 and +-1
// (exact), so that a loop of it has no branch and is vectorised (its accuracy and cost:
// two_sift_points.hpp).
inline void direction(float degrees, float& c, float& s) {
    const int k = (int)(degrees * (1.f / 90) + 0.5f);
    const float x = (degrees - 90.f * k) * (float)(CV_PI / 180), x2 = x * x;
    const float sine =
        x * (1 + x2 * (-1.f / 6 + x2 * (1.f / 120 + x2 * (-1.f / 5040 + x2 * (1.f / 362880)))));
    const float cosine =
        1 + x2 * (-1.f / 2 + x2 * (1.f / 24 + x2 * (-1.f / 720 + x2 * (1.f / 40320 - x2 / 3628800))));
    const int q = k & 3;
    const float odd = (float)(q & 1), even = 1 - odd;
    c = (odd * sine + even * cosine) * (float)(1 - 2 * ((q ^ (q >> 1)) & 1));  // - on turns 1 and 2
    s = (odd * cosine + even * sine) * (float)(1 - 2 * (q >> 1));              // - on turns 2 and 3
}
}  // namespace

void keypointDirections(const std::vector<KeyPoint>& keypoints, const std::vector<int>& indices,
                        std::vector<float>& c, std::vector<float>& s) {
    const size_t n = indices.size();
    c.resize(n);
    s.resize(n);
    // The angles gathered into s, a finite one brought into [0, 360) (detectors give it already),
    // then their directions in a loop of their own, which the compiler vectorises (in one loop with
    // the gather, 23 ns a direction instead of 6).
    for (size_t j = 0; j < n; j++) {
        float a = keypoints[(size_t)indices[j]].angle;
        if (!(a >= 0 && a < 360)) {
            a = std::fmod(a, 360.f);
            if (a < 0) a += 360.f;
        }
        s[j] = a;
    }
    float* pc = c.data();
    float* ps = s.data();
    for (size_t j = 0; j < n; j++) direction(ps[j], pc[j], ps[j]);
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
