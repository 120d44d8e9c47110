// This file is part of the beem module. See README.md at the top of the repository.
#ifndef OPENCV_BEEM_SIFT_CORRESPONDENCES_HPP
#define OPENCV_BEEM_SIFT_CORRESPONDENCES_HPP

#include "two_sift_points.hpp"

namespace cv {
namespace beem {
namespace detail {

/** The four points of the correspondence k1 <-> k2 (with the directions of keypointDirections) and
    its threshold for the extra three points, threshold * sqrt(s1 s2) with s = KeyPoint::size / 2,
    the SIFT scale sigma. */
inline SiftCorrespondence makeSiftCorrespondence(const KeyPoint& k1, const KeyPoint& k2, const float c[2],
                                                 const float s[2], double threshold, double pointOffset) {
    SiftCorrespondence out;
    out.v1 = siftView(k1, pointOffset, c[0], s[0]);
    out.v2 = siftView(k2, pointOffset, c[1], s[1]);
    out.offThreshold2 = threshold * threshold * (0.5 * k1.size) * (0.5 * k2.size);
    return out;
}

/** Those of every correspondence k1[i] <-> k2[i]. */
inline std::vector<SiftCorrespondence> makeSiftCorrespondences(const std::vector<KeyPoint>& k1,
                                                               const std::vector<KeyPoint>& k2,
                                                               double threshold, double pointOffset) {
    std::vector<float> c1, s1, c2, s2;
    keypointDirections(k1, std::vector<int>(), c1, s1);
    keypointDirections(k2, std::vector<int>(), c2, s2);
    std::vector<SiftCorrespondence> out(k1.size());
    for (size_t i = 0; i < k1.size(); i++) {
        const float c[2] = {c1[i], c2[i]}, s[2] = {s1[i], s2[i]};
        out[i] = makeSiftCorrespondence(k1[i], k2[i], c, s, threshold, pointOffset);
    }
    return out;
}

}  // namespace detail
}  // namespace beem
}  // namespace cv

#endif  // OPENCV_BEEM_SIFT_CORRESPONDENCES_HPP
