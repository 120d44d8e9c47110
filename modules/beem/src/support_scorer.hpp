// This file is part of the beem module. See README.md at the top of the repository.
#ifndef OPENCV_BEEM_SUPPORT_SCORER_HPP
#define OPENCV_BEEM_SUPPORT_SCORER_HPP

#include <Eigen/Core>
#include <vector>

#include "two_sift_points.hpp"

namespace cv {
namespace beem {
namespace detail {

/** Counts the SIFT correspondences consistent with a model: the centre point within the threshold,
    then the three other points within threshold * sqrt(s s'). The centre is tested first because
    it rejects nearly every outlier, so the other three are rarely evaluated. */
class SupportScorer {
public:
    SupportScorer(const std::vector<SiftCorrespondence>& corr, double threshold)
        : corr_(corr), thr2_(threshold * threshold) {}

    /** Support of F; members written to @p members when not null. */
    int score(const Eigen::Matrix3d& F, std::vector<int>* members) const;
    /** Whether correspondence i is consistent with F. */
    bool consistent(const Eigen::Matrix3d& F, int i) const;

private:
    const std::vector<SiftCorrespondence>& corr_;
    double thr2_;
};

}  // namespace detail
}  // namespace beem
}  // namespace cv

#endif  // OPENCV_BEEM_SUPPORT_SCORER_HPP
