// This file is part of the beem module. See README.md at the top of the repository.
#ifndef OPENCV_BEEM_MODEL_FROM_SAMPLE_HPP
#define OPENCV_BEEM_MODEL_FROM_SAMPLE_HPP

#include <Eigen/Core>
#include <vector>

#include "fundamental_solvers.hpp"
#include "support_moments.hpp"
#include "two_sift_points.hpp"

namespace cv {
namespace beem {
namespace detail {

/** The fundamental-matrix generation rule of Section VI for a sample S of SIFT correspondences:
    2 <= |S| < 7: normalized eight-point on the four points of each, without the rank-2 constraint
    (2-SIFT-NSC); |S| = 7 without an extra: seven-point on the centres; otherwise (|S| >= 7)
    normalized eight-point on the centres. @p extra, when >= 0, is local exploration's
    correspondence from outside S_best: it belongs to S and always contributes its four points.
    Returns the number of models written to @p F (0..3). With @p pointSamples (point
    correspondences, no SIFT points: the search's point samples), every member, the extra too,
    contributes its centre alone: |S| = 7 seven-point, |S| > 7 eight-point, and |S| < 7 gives no
    model. */
int modelFromSample(const std::vector<SiftCorrespondence>& corr, const std::vector<int>& sample, int extra,
                    std::vector<PointPair>& buffer, Eigen::Matrix3d F[3], bool pointSamples = false);

/** The normalized eight-point fit, without the rank-2 constraint, to the four points of every
    member of @p set and of @p extra (when >= 0): the 2-SIFT-NSC rule on a whole small set. Returns
    0 or 1. */
int modelFromWholeSet(const std::vector<SiftCorrespondence>& corr, const std::vector<int>& set, int extra,
                      std::vector<PointPair>& buffer, Eigen::Matrix3d& F);

/** The linear fit on a support set (increasing indices): normalized eight-point with rank 2 on the
    centres, from @p moments moved to this set, or the 2-SIFT-NSC rule when the set has fewer than
    eight members (with @p pointSamples, no model then). Returns 0 or 1. */
int modelFromSupport(const std::vector<SiftCorrespondence>& corr, const std::vector<int>& support,
                     SupportMoments& moments, std::vector<PointPair>& buffer, Eigen::Matrix3d& F,
                     bool pointSamples = false);

}  // namespace detail
}  // namespace beem
}  // namespace cv

#endif  // OPENCV_BEEM_MODEL_FROM_SAMPLE_HPP
