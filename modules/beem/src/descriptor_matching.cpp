// This file is part of the beem module. See README.md at the top of the repository.
#include <opencv2/flann.hpp>

#include "precomp.hpp"

namespace cv {
namespace beem {

static Mat checkedDescriptors(InputArray descriptors, size_t keypoints, const char* name) {
    const Mat d = descriptors.getMat();
    if (keypoints == 0 && d.empty()) return d;
    if (d.type() != CV_32FC1)
        CV_Error(Error::StsUnsupportedFormat,
                 format("matchDescriptors: %s must be CV_32FC1 (float descriptors such as SIFT's)", name));
    if ((size_t)d.rows != keypoints)
        CV_Error(Error::StsUnmatchedSizes,
                 format("matchDescriptors: %s has %d rows for %zu keypoints", name, d.rows, keypoints));
    return d;
}

TwoViewCase matchDescriptors(const std::vector<KeyPoint>& keypoints1, InputArray descriptors1,
                             const std::vector<KeyPoint>& keypoints2, InputArray descriptors2) {
    const Mat d1 = checkedDescriptors(descriptors1, keypoints1.size(), "descriptors1");
    const Mat d2 = checkedDescriptors(descriptors2, keypoints2.size(), "descriptors2");
    if (d2.rows < 2)
        CV_Error(
            Error::StsBadSize,
            format("matchDescriptors: the second image has %d descriptors; Lowe's ratio needs at least 2",
                   d2.rows));
    TwoViewCase c;
    if (d1.empty()) return c;
    if (d1.cols != d2.cols)
        CV_Error(Error::StsUnmatchedSizes,
                 format("matchDescriptors: descriptors1 has %d columns, descriptors2 %d", d1.cols, d2.cols));

    // More checks than FlannBasedMatcher's default (32): an approximate second neighbour that is too
    // far would make the ratio look more distinctive than it is.
    FlannBasedMatcher matcher(makePtr<flann::KDTreeIndexParams>(4), makePtr<flann::SearchParams>(128));
    std::vector<std::vector<DMatch>> matches;
    // FLANN draws the split dimensions of its randomized trees from cv::theRNG(): without a fixed
    // state the matches (and every result computed from them) would depend on what ran before.
    RNG& rng = theRNG();
    const uint64 callerState = rng.state;
    rng.state = 0x5eed5eedu;
    try {
        matcher.knnMatch(d1, d2, matches, 2);
    } catch (...) {
        rng.state = callerState;
        throw;
    }
    rng.state = callerState;
    CV_Assert(matches.size() == keypoints1.size());

    c.keypoints1 = keypoints1;
    c.keypoints2.resize(keypoints1.size());
    c.ratios.resize(keypoints1.size());
    for (size_t i = 0; i < matches.size(); i++) {
        const std::vector<DMatch>& m = matches[i];
        CV_Assert(!m.empty());
        c.keypoints2[i] = keypoints2[m[0].trainIdx];
        // Without a second neighbour the match cannot be told from chance.
        float ratio = 1.f;
        if (m.size() >= 2 && m[1].distance > 0) ratio = std::min(1.f, m[0].distance / m[1].distance);
        c.ratios[i] = ratio;
    }
    return c;
}

}  // namespace beem
}  // namespace cv
