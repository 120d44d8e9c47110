// This file is part of the beem module. See README.md at the top of the repository.
#ifndef OPENCV_BEEM_PLANE_PARALLAX_HPP
#define OPENCV_BEEM_PLANE_PARALLAX_HPP

#include <Eigen/Core>
#include <vector>

#include "two_sift_points.hpp"

namespace cv {
namespace beem {
namespace detail {

/** Plane and parallax for a small support that one scene plane holds but for a few members (a change
    to Algorithm 1 and to the final refinement; not in the paper). Its F is then not pinned down by its
   members, and neither a rank-2 least-squares fit nor a local sample of half of it with one extra
    correspondence finds the inliers off the plane: the extra's four points lie within a few pixels
    of each other, and fix the epipole only along one line. With the plane's homography H, every F
    that holds the plane is [e']_x H, and two correspondences off the plane fix e' (DEGENSAC's
    plane-and-parallax step; Hartley and Zisserman, section 13.3). */

/** The homography that holds the most members of @p support (all four points within twice the
    scorer's tolerances), from the centres of four of them (samples enough to find a plane that
    holds half of them but for a 1/1000 chance), refitted on all four points of the members it
    holds, and in @p off the members it does not hold. False when none holds four members; a plane
    of fewer than half of them is returned too
    (on scenes without a dominant plane, four members on one homography still give epipoles to try:
    at N = 100 and 10% inliers without a plane, 962 successes of 1000 against 958 when half were
    asked for, 983 against 983 with a plane). Deterministic. */
bool supportPlane(const std::vector<SiftCorrespondence>& corr, const std::vector<int>& support,
                  double threshold, Eigen::Matrix3d& H, std::vector<int>& off);

/** Whether H maps correspondence @p c's four points within twice the scorer's tolerances. */
bool onPlane(const SiftCorrespondence& c, const Eigen::Matrix3d& H, double threshold);

/** F = [e']_x H, e' where the lines of most of @p candidates meet: each two of the first
    @p maxPairs candidates fix one e' (the meeting point of their centres' lines x2 x H x1), whose F
    is counted on all candidates (all four points within the scorer's tolerances); the best is
    refitted on the four points of the candidates it holds. False when no F holds two. */
bool parallaxModel(const std::vector<SiftCorrespondence>& corr, const Eigen::Matrix3d& H,
                   const std::vector<int>& candidates, int maxPairs, double threshold, Eigen::Matrix3d& F);

}  // namespace detail
}  // namespace beem
}  // namespace cv

#endif  // OPENCV_BEEM_PLANE_PARALLAX_HPP
