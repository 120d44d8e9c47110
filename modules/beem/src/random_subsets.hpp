// This file is part of the beem module. See README.md at the top of the repository.
#ifndef OPENCV_BEEM_RANDOM_SUBSETS_HPP
#define OPENCV_BEEM_RANDOM_SUBSETS_HPP

#include <opencv2/core.hpp>

namespace cv {
namespace beem {
namespace detail {

/** Four distinct indices in [0, m) (m >= 4), uniformly: the samples of the homography tests. */
inline void drawFourDistinct(RNG& rng, int m, int idx[4]) {
    for (int k = 0; k < 4; k++) {
        bool repeated;
        do {
            idx[k] = rng.uniform(0, m);
            repeated = false;
            for (int l = 0; l < k; l++) repeated = repeated || idx[l] == idx[k];
        } while (repeated);
    }
}

}  // namespace detail
}  // namespace beem
}  // namespace cv

#endif  // OPENCV_BEEM_RANDOM_SUBSETS_HPP
