// This file is part of the beem module. See README.md at the top of the repository.
#ifndef OPENCV_BEEM_FINAL_REFINEMENT_HPP
#define OPENCV_BEEM_FINAL_REFINEMENT_HPP

#include <Eigen/Core>
#include <vector>

#include "fundamental_solvers.hpp"

namespace cv {
namespace beem {
namespace detail {

/** The returned model: a rank-2 normalized eight-point fit on the centres of @p support, then
    @p iterations rounds of Sampson-weighted least squares (IRLS) on the centres within
    @p threshold, the inlier set being re-evaluated after each round. Returns false when no
    rank-2 model could be fitted. @p inliers: indices into @p centres. */
bool refineFinalModel(const std::vector<PointPair>& centres, const Eigen::Matrix3d& start,
                      const std::vector<int>& support, double threshold, int iterations, Eigen::Matrix3d& F,
                      std::vector<int>& inliers);

}  // namespace detail
}  // namespace beem
}  // namespace cv

#endif  // OPENCV_BEEM_FINAL_REFINEMENT_HPP
