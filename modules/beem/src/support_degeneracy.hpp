// This file is part of the beem module. See README.md at the top of the repository.
#ifndef OPENCV_BEEM_SUPPORT_DEGENERACY_HPP
#define OPENCV_BEEM_SUPPORT_DEGENERACY_HPP

#include <functional>
#include <vector>

#include "two_sift_points.hpp"

namespace cv {
namespace beem {
namespace detail {

/** What S_best looks like: whether one homography or one small image region holds most of it. */
struct SupportShape {
    double planarFraction = 0;  // the largest share of the members one homography explains
    double spread = 1;          // their spread over that of all of C (see SupportDegeneracy)
    bool degenerate = false;    // planar (see SupportDegeneracy), fewer than kMinOffPlane members off
                                // the plane, or spread < kRegionSpread
    // Not degenerate, but two planes with few members on the second: planarFraction is
    // kTwoPlaneShare or more, that of the members off the best homography (a second homography, or a
    // line) too and five of them or more, and those members are no more than chance gives (P_om < 1
    // for their count). Both shares are sampled for kDegenerateShare (ten samples): a four-point
    // sample of a plane of half of the members comes in about half of the assessments, of one of
    // 70% in 94%.
    bool twoPlanes = false;
};

/** Evidence about S_best that decides whether the final sweep of local exploration (Section VI: a
    sample of S_best plus each correspondence of C \ S_best in turn) can still change it. The sweep
    exists for an S_best that holds only the inliers of a plane or of a small region: their F is
    not pinned down by them, and the inliers off the degeneracy are found one by one. An S_best
    that is neither is explained by one F, which the sweep only confirms.

    Both tests look at a random subset of S_best (its first kSubset members: C is in a random
    order) and at the keypoint centres:
    - planar: the largest share of the subset that one homography maps from view 1 to view 2
      within twice the threshold (4-point samples from the subset, each best one that holds a
      quarter of the subset or more re-fitted on its inliers by least squares, and the best of all
      re-fitted until it holds no more; enough samples to find a plane holding kDegenerateShare of
      them but for a 1/1000 chance);
    - region: the radius around their median that holds kDegenerateShare of them, over the same
      radius for C; below kRegionSpread they sit in one small region.
    S_best is planar when a plane holds kDegenerateShare of it and its members off the plane are no
    more than chance could give a wrong model: their P_om (@p pom, the search's P_om of a support of
    that size) is below 1. Members off the plane that no outlier model could have (P_om = 1) pin F
    down off the plane themselves. This is a change to the share alone: on aloe at 1/2 scale (2800
    inliers, 80-86% of them within 3 px of one homography) 2 of 20 seeds measured a share of 0.85
    and swept 370 samples (4-8 ms instead of 1) with 390 members off the plane, and found 1 inlier
    more.
    Deterministic: the same C and support give the same shape (the latest one is remembered). */
class SupportDegeneracy {
public:
    /** The share of S_best a plane or a region must hold for the sweep to run. With 70% of the
        inliers on a plane (the benchmark's hard scenes) the right S_best is not degenerate, and
        the planar S_best that misses the other 30% is. */
    static constexpr double kDegenerateShare = 0.85;
    /** Fewer members off the plane than the eight-point minimum do not determine F on their own:
        on one scene of the accuracy table's dominant-plane set (N = 300), S_best had 23 members,
        19 of them on the plane, and was missing the other inliers off it. On the training sets of
        samples/beem_search_training (no test uses them): 356 of 360 successes with 8, 355 with 0,
        354 with 4, 12 or 16. */
    static const int kMinOffPlane = 8;
    /** A region is small when its radius is under this share of C's (one region of the synthetic
        scenes, 12% of the image's width and height: about 0.15). The training sets give 356 of 360
        successes from 0.2 to 0.5, 355 at 0.15. */
    static constexpr double kRegionSpread = 0.3;
    /** The members both tests look at. The planar share of 128 has a standard deviation of at most
        0.044 (at a share of 0.5), 3.4 of them between the 70% plane of the hard scenes and
        kDegenerateShare. Halving the earlier 256 left the training sets' successes as they were
        with four sets of searches (17912 of 18240; beem_search_training --search-seed 0, 7000,
        13000, 29000) and took 3-9% off the time at 40-70% inliers, N = 300-1000 (in-process A/B),
        where the tests were a fifth of a call. */
    static const int kSubset = 128;
    /** The share of S_best a plane must hold, and a second one of the members off it, for S_best to
        look like two planes (SupportShape::twoPlanes; BEEMParams::completeTwoPlanes).
        Half: any four points lie on a homography, so at 0.4 every S_best with ten members off its
        plane or fewer would look like two planes, the right one of a low-rate dominant-plane scene
        too. On the search's training sets (four search seeds) 0.4 gave 18092 of 18240 successes,
        0.5 18086 and 0.7 18072, against 18026 without the rule. */
    static constexpr double kTwoPlaneShare = 0.5;

    /** @p pom: P_om of a support of the given size (none: the share alone decides). */
    SupportDegeneracy(const std::vector<SiftCorrespondence>& corr, double threshold,
                      std::function<double(int)> pom = nullptr);
    SupportShape assess(const std::vector<int>& support) const;

private:
    // The planar share of the members; with @p off, the members the best homography does not hold.
    double planarFraction(const std::vector<int>& members, std::vector<int>* off) const;
    // The radius around the coordinate-wise median of view 1 that holds kDegenerateShare of them.
    double regionRadius(const std::vector<int>& members) const;

    const std::vector<SiftCorrespondence>& corr_;
    double threshold_;
    std::function<double(int)> pom_;
    double allRadius_;
    // The latest support assessed, and its shape.
    mutable bool assessed_ = false;
    mutable std::vector<int> lastSupport_;
    mutable SupportShape lastShape_;
};

}  // namespace detail
}  // namespace beem
}  // namespace cv

#endif  // OPENCV_BEEM_SUPPORT_DEGENERACY_HPP
