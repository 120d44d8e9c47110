// This file is part of the beem module. See README.md at the top of the repository.
//
// The evaluation kit (beem_eval_kit; not installed, not part of opencv2/beem.hpp): synthetic
// two-view scenes after the paper's Table I, with their labels and true F.
#ifndef BEEM_EVAL_SYNTHETIC_SCENE_HPP
#define BEEM_EVAL_SYNTHETIC_SCENE_HPP

#include <opencv2/beem/two_view_case.hpp>
#include <opencv2/core.hpp>

namespace cv {
namespace beem {

/** @brief Kinds of synthetic scene, after the paper's Table I. */
enum SceneKind {
    SCENE_GENERAL = 0,          //!< no degeneracy: inliers spread over a 3-D volume
    SCENE_DOMINANT_PLANE = 1,   //!< a share of the inliers lie on one plane
    SCENE_SMALL_REGION = 2,     //!< a share of the inliers lie in one small image region
    SCENE_SEVERAL_REGIONS = 3,  //!< a share of the inliers lie in three small image regions
    /** A share of the inliers lie on a plane with a repeated texture (a facade), as in
        SCENE_DOMINANT_PLANE, and some outliers are wrong matches of that texture: a plane point's
        true match shifted in image 2 by one repetition period (a fixed vector of 40 to 80 px), with
        the size and angle of the true local mapping and an inlier's ratio. The keypoint-shape test
        cannot reject them, and with the plane's inliers they fit one wrong F (the epipole at
        infinity along the period); there are half as many of them as inliers off the plane (as
        many as there are outliers, if fewer), so that the true F keeps the largest support. */
    SCENE_REPEATED_STRUCTURE = 4
};

/** @brief Parameters of makeSyntheticScene; every field says its default. */
struct SyntheticSceneParams {
    int numCorrespondences = 300;     //!< N, inliers and outliers together
    double inlierRate = 0.2;          //!< fraction of inliers
    double degenerateShare = 0.7;     //!< fraction of the inliers in the degenerate configuration
    int kind = SCENE_DOMINANT_PLANE;  //!< a SceneKind
    Size imageSize = Size(640, 480);  //!< both images
    double focalLength = 600;         //!< px, both cameras
    double positionNoise = 0.3;       //!< px, std. dev. of the keypoint location noise in each view
    double scaleNoise = 0.05;         //!< relative std. dev. of the keypoint size noise
    double angleNoise = 3;            //!< degrees, std. dev. of the keypoint angle noise
    double inlierRatioScale = 1;      //!< > 1 shifts the inlier ratios up, as a blurred, noisy pair does
    uint64 seed = 1;                  //!< random seed; same seed, same scene
};

/** @brief A synthetic two-view scene of SIFT-like correspondences.

Two calibrated cameras look at 3-D points; each inlier's second-view keypoint size and angle come
from the local image transformation of its surface patch (the Jacobian of the patch's homography),
plus noise. Outliers have random positions, sizes and angles. Ratios are drawn from inlier and
outlier distributions shaped like real SIFT ratios but independent of the shipped prior samples.
Labels and the true F are filled in.
*/
TwoViewCase makeSyntheticScene(const SyntheticSceneParams& params);

/** @brief Appends location twins to @p c: for each correspondence, with probability @p share, a
second one at the same two keypoint locations and sizes, both angles turned by the same amount
(uniform in [40, 320) degrees), with the first one's label and its ratio times a uniform factor in
[0.9, 1.1) (below 1).

SIFT gives a keypoint one copy per dominant orientation of its neighbourhood, and when two such
keypoints correspond, their copies match each other too: right matches and wrong ones alike (a
wrong match joins two places that look alike, and so do their other orientations). On the prior's
real training pairs (modules/beem/doc/priors.md) 9-14% of the usable matches are such twins (0% on
aero1/aero3); the scenes of makeSyntheticScene have none. Deterministic for a fixed @p seed.
*/
void addLocationTwins(TwoViewCase& c, double share, uint64 seed);

}  // namespace beem
}  // namespace cv

#endif  // BEEM_EVAL_SYNTHETIC_SCENE_HPP
