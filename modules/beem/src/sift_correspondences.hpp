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

/** Those of the correspondences k1[i] <-> k2[i] listed in @p indices, in @p out (its earlier content
    replaced, its memory kept). */
inline void makeSiftCorrespondences(const std::vector<KeyPoint>& k1, const std::vector<KeyPoint>& k2,
                                    const std::vector<int>& indices, double threshold, double pointOffset,
                                    std::vector<SiftCorrespondence>& out) {
    std::vector<float> c1, s1, c2, s2;
    keypointDirections(k1, indices, c1, s1);
    keypointDirections(k2, indices, c2, s2);
    out.clear();
    out.reserve(indices.size());
    for (size_t j = 0; j < indices.size(); j++) {
        const size_t i = (size_t)indices[j];
        const float c[2] = {c1[j], c2[j]}, s[2] = {s1[j], s2[j]};
        out.push_back(makeSiftCorrespondence(k1[i], k2[i], c, s, threshold, pointOffset));
    }
}

}  // namespace detail
}  // namespace beem
}  // namespace cv

#endif  // OPENCV_BEEM_SIFT_CORRESPONDENCES_HPP
