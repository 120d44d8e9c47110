// This file is part of the beem module. See README.md at the top of the repository.
#ifndef OPENCV_BEEM_TWO_SIFT_POINTS_HPP
#define OPENCV_BEEM_TWO_SIFT_POINTS_HPP

#include "precomp.hpp"

namespace cv {
namespace beem {
namespace detail {

/** One keypoint as the estimator reads its four points: the centre, and the three points at
    distance l from it at the angle theta and theta + 120, + 240 degrees. Point k = 1..3 is
    centre + l * direction(k), computed on each read from the cosine and sine of theta, in the same
    double operations as beem::twoSiftPoints, so the values are the same. (With the sixteen
    coordinates stored, a correspondence took 136 bytes instead of 88. At |C| = 8261, 70% inliers,
    a call then touched 610 fresh pages instead of 433, and those page faults cost more time than
    the arithmetic on the memory.) */
struct SiftView {
    double x = 0, y = 0;  // the centre
    double l = 0;         // pointOffset * KeyPoint::size; 0: all four points are the centre
    double c = 1, s = 0;  // cos and sin of theta

    double px(int k) const { return k == 0 ? x : x + l * dx(k); }
    double py(int k) const { return k == 0 ? y : y + l * dy(k); }
    // The directions theta, theta + 120 and theta + 240 degrees for k = 1, 2, 3, the last two by
    // rotating the first (one sine and cosine per keypoint instead of three).
    double dx(int k) const { return k == 1 ? c : k == 2 ? c * kHalf - s * kRoot : c * kHalf + s * kRoot; }
    double dy(int k) const { return k == 1 ? s : k == 2 ? s * kHalf + c * kRoot : s * kHalf - c * kRoot; }

    static constexpr double kHalf = -0.5, kRoot = 0.86602540378443864676;  // cos and sin of 120 degrees
};

/** The four points of both keypoints of one SIFT correspondence and the squared threshold of its
    consistency test for the extra points, set up once per call of the estimator. */
struct SiftCorrespondence {
    SiftView v1, v2;       // first and second view
    double offThreshold2;  // (threshold * sqrt(s1 * s2))^2 for the three extra points

    // Point k of each view: 0 the centre, then the three points at 0, 120, 240 degrees.
    double x1(int k) const { return v1.px(k); }
    double y1(int k) const { return v1.py(k); }
    double x2(int k) const { return v2.px(k); }
    double y2(int k) const { return v2.py(k); }
};

/** The cosine and sine of the angle (KeyPoint::angle, degrees) of each listed keypoint
    (@p indices into @p keypoints), in single precision by a polynomial of the angle within 45
    degrees of a quarter turn: within 9e-8 of std::cos and std::sin in double precision. It
    replaced cv::polarToCart (within 2.3e-7): with warm caches 5.2 ns a keypoint against 9-10.6 for
    the same gather and polarToCart (250 and 8000 keypoints in a shuffled order), and after a cache
    flush 5.5-7 us for 250 keypoints against 16-21 us (polarToCart's code read cold at every call).
    One keypoint or many give the same values. */
void keypointDirections(const std::vector<KeyPoint>& keypoints, const std::vector<int>& indices,
                        std::vector<float>& c, std::vector<float>& s);

/** The view of @p keypoint with its extra points at pointOffset * KeyPoint::size, in the
    directions of keypointDirections (@p c, @p s). */
inline SiftView siftView(const KeyPoint& keypoint, double pointOffset, float c, float s) {
    SiftView v;
    v.x = keypoint.pt.x;
    v.y = keypoint.pt.y;
    v.l = pointOffset * keypoint.size;
    v.c = c;
    v.s = s;
    return v;
}

/** The same, for one keypoint. */
SiftView siftView(const KeyPoint& keypoint, double pointOffset);

}  // namespace detail
}  // namespace beem
}  // namespace cv

#endif  // OPENCV_BEEM_TWO_SIFT_POINTS_HPP
