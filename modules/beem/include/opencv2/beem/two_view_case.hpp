// This file is part of the beem module. See LICENSE and README.md at the top of the repository.
#ifndef OPENCV_BEEM_TWO_VIEW_CASE_HPP
#define OPENCV_BEEM_TWO_VIEW_CASE_HPP

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>

namespace cv {
namespace beem {

//! @addtogroup beem_data
//! @{

/** @brief Labels of a correspondence in a TwoViewCase. */
enum CorrespondenceLabel {
    LABEL_OUTLIER = 0,
    LABEL_INLIER = 1,            //!< inlier outside the degenerate configuration
    LABEL_DEGENERATE_INLIER = 2  //!< inlier on the dominant plane or in the small region
};

/** @brief One image pair's putative correspondences with the ground truth known for it
(the case files of shared/case-format.md). */
struct CV_EXPORTS TwoViewCase {
    std::vector<KeyPoint> keypoints1, keypoints2;  //!< keypoints1[i] <-> keypoints2[i]
    std::vector<float> ratios;                     //!< Lowe's ratio of each correspondence
    std::vector<int> labels;                       //!< CorrespondenceLabel, or empty if unknown
    Mat F;                                         //!< ground-truth F (3x3 CV_64F) or empty
    Size image1Size, image2Size;                   //!< (0, 0) when unknown
    String image1, image2, description;
};

/** Writes a case file (YAML or JSON by extension, .gz allowed). */
CV_EXPORTS void writeCase(const String& filename, const TwoViewCase& c);
/** Reads a case file; throws cv::Exception when the file or a required node is missing or the
    sizes do not agree. */
CV_EXPORTS TwoViewCase readCase(const String& filename);

/** @brief The success rule of the paper's Table II: the accepted correspondences include at least
75% of all labelled inliers and at least 50% of the inliers outside the degenerate configuration
(label 1; the second condition holds trivially when there are none). */
CV_EXPORTS bool isSuccess(const TwoViewCase& c, InputArray mask);

/** @brief Kinds of synthetic scene, after the paper's Table I. */
enum SceneKind {
    SCENE_GENERAL = 0,         //!< no degeneracy: inliers spread over a 3-D volume
    SCENE_DOMINANT_PLANE = 1,  //!< a share of the inliers lie on one plane
    SCENE_SMALL_REGION = 2,    //!< a share of the inliers lie in one small image region
    SCENE_SEVERAL_REGIONS = 3  //!< a share of the inliers lie in three small image regions
};

/** @brief Parameters of makeSyntheticScene; every field says its default. */
struct CV_EXPORTS SyntheticSceneParams {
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
CV_EXPORTS TwoViewCase makeSyntheticScene(const SyntheticSceneParams& params);

/** @brief Putative correspondences by nearest-neighbour matching of descriptors (FLANN kd-trees),
each keypoint of the first image with its nearest neighbour in the second and Lowe's ratio of the
two nearest distances. No ratio threshold is applied: the estimator does that. The randomized
kd-trees are built from a fixed seed (cv::theRNG() is restored afterwards), so the same descriptors
give the same matches whatever ran before. */
CV_EXPORTS TwoViewCase matchDescriptors(const std::vector<KeyPoint>& keypoints1, InputArray descriptors1,
                                        const std::vector<KeyPoint>& keypoints2, InputArray descriptors2);

//! @}
}  // namespace beem
}  // namespace cv

#endif  // OPENCV_BEEM_TWO_VIEW_CASE_HPP
