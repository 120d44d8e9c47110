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
