// This file is part of the beem module. See README.md at the top of the repository.
#ifndef OPENCV_BEEM_SIFT_CORRESPONDENCES_HPP
#define OPENCV_BEEM_SIFT_CORRESPONDENCES_HPP

#include "two_sift_points.hpp"

namespace cv {
namespace beem {
namespace detail {

/** The four points of every correspondence k1[i] <-> k2[i] and its threshold for the extra three
    points, threshold * sqrt(s1 s2) with s = KeyPoint::size / 2, the SIFT scale sigma. */
inline SiftCorrespondence makeSiftCorrespondence(const KeyPoint& k1, const KeyPoint& k2, double threshold,
                                                 double pointOffset) {
    SiftCorrespondence c;
    c.v1 = siftView(k1, pointOffset);
    c.v2 = siftView(k2, pointOffset);
    c.offThreshold2 = threshold * threshold * (0.5 * k1.size) * (0.5 * k2.size);
    return c;
}

inline std::vector<SiftCorrespondence> makeSiftCorrespondences(const std::vector<KeyPoint>& k1,
                                                               const std::vector<KeyPoint>& k2,
                                                               double threshold, double pointOffset) {
    std::vector<SiftCorrespondence> out(k1.size());
    for (size_t i = 0; i < k1.size(); i++)
        out[i] = makeSiftCorrespondence(k1[i], k2[i], threshold, pointOffset);
    return out;
}

}  // namespace detail
}  // namespace beem
}  // namespace cv

#endif  // OPENCV_BEEM_SIFT_CORRESPONDENCES_HPP
