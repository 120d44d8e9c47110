// This file is part of the beem module. See README.md at the top of the repository.
#ifndef OPENCV_BEEM_FINAL_REFINEMENT_HPP
#define OPENCV_BEEM_FINAL_REFINEMENT_HPP

#include <Eigen/Core>
#include <vector>

#include "fundamental_solvers.hpp"
#include "support_moments.hpp"
#include "two_sift_points.hpp"

namespace cv {
namespace beem {
namespace detail {

/** A support from which the centres alone give a well-posed fit, when it is not degenerate: eight
    times the eight-point minimum. */
const size_t kWellPosedSupport = 64;

/** The returned model. Three rank-2 starts: the search's model projected to rank 2, the
    normalized eight-point fit on the centres of @p support, and the fit on all four points of each
    member (the only well-posed one when the support is small or clustered, as it is at low inlier
    rates; left out when the support has 64 members or more and is @p wellSpread, not degenerate, and
    always left out without @p siftPoints: point correspondences have no extra points). The start
    with the lowest truncated Sampson cost over all centres is kept, then at most @p iterations
    rounds of Sampson-weighted least squares (IRLS) on the centres within @p threshold, in the
    normalization of the centres of @p support, the inlier set being re-evaluated after each round;
    they stop when a round does not lower the cost, or lowers it by less than a relative 1e-4.
    With @p siftPoints, a support of fewer than 16 members also tries the rank-2 members of its
    four points' pencil (fundamentalPencil) and, with @p planeParallax, the plane-and-parallax
    model of its plane (plane_parallax.hpp). @p supportFit, when given, is the eight-point fit on the
    centres of @p support and their normalization, as the search computed them
    (SupportMoments::ownFit), used instead of computing them again. Returns false when no rank-2 model could
   be fitted. @p inliers: indices into @p corr. */
bool refineFinalModel(const std::vector<SiftCorrespondence>& corr, const Eigen::Matrix3d& start,
                      const std::vector<int>& support, bool wellSpread, double threshold, int iterations,
                      Eigen::Matrix3d& F, std::vector<int>& inliers, bool siftPoints = true,
                      bool planeParallax = true, const CentresFit* supportFit = nullptr);

}  // namespace detail
}  // namespace beem
}  // namespace cv

#endif  // OPENCV_BEEM_FINAL_REFINEMENT_HPP
