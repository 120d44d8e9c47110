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
    LABEL_OUTLIER = 0,           //!< a wrong match
    LABEL_INLIER = 1,            //!< inlier outside the degenerate configuration
    LABEL_DEGENERATE_INLIER = 2  //!< inlier on the dominant plane or in the small region
};

/** @brief One image pair's putative correspondences with the ground truth known for it, as a case
file holds them (writeCase, readCase; the format: @ref beem_case_files).

The evaluation kit, the tests and samples/beem_make_cases and samples/beem_eval use it; a user
needs it only for matchDescriptors. */
struct CV_EXPORTS TwoViewCase {
    std::vector<KeyPoint> keypoints1, keypoints2;  //!< keypoints1[i] <-> keypoints2[i]
    std::vector<float> ratios;                     //!< Lowe's ratio of each correspondence
    std::vector<int> labels;                       //!< CorrespondenceLabel, or empty if unknown
    Mat F;                                         //!< ground-truth F (3x3 CV_64F) or empty
    Size image1Size, image2Size;                   //!< (0, 0) when unknown
    String image1, image2, description;
};
/** @var TwoViewCase::keypoints1
    @brief Keypoints of the first image; keypoints1[i] corresponds to keypoints2[i]. */
/** @var TwoViewCase::keypoints2
    @brief Keypoints of the second image, one per correspondence. */
/** @var TwoViewCase::image1Size
    @brief Size of the first image, (0, 0) when unknown. */
/** @var TwoViewCase::image2Size
    @brief Size of the second image, (0, 0) when unknown. */
/** @var TwoViewCase::image1
    @brief File name of the first image, or empty. */
/** @var TwoViewCase::image2
    @brief File name of the second image, or empty. */
/** @var TwoViewCase::description
    @brief Free text: what the case is and where its ground truth comes from. */

/** @brief Writes a case file (YAML or JSON by extension, .gz allowed).
    @param filename the file to write.
    @param c the case. */
CV_EXPORTS void writeCase(const String& filename, const TwoViewCase& c);
/** @brief Reads a case file; throws cv::Exception when the file or a required node is missing or the
    sizes do not agree.
    @param filename a file that writeCase (or another writer of the same format) wrote.
    @return the case. */
CV_EXPORTS TwoViewCase readCase(const String& filename);

/** @brief Putative correspondences by nearest-neighbour matching of descriptors (FLANN kd-trees),
each keypoint of the first image with its nearest neighbour in the second and Lowe's ratio of the
two nearest distances. No ratio threshold is applied: the estimator does that. The randomized
kd-trees are built from a fixed seed (cv::theRNG() is restored afterwards), so the same descriptors
give the same matches whatever ran before. For the user's own matches prefer ratioMatch, which also
takes binary descriptors and returns the DMatch of each correspondence.
@param keypoints1 keypoints of the first image, one per row of @p descriptors1.
@param descriptors1 N1 x D CV_32F descriptors of the first image (SIFT).
@param keypoints2 keypoints of the second image, one per row of @p descriptors2.
@param descriptors2 N2 x D CV_32F descriptors of the second image.
@return the correspondences and ratios; labels empty, F empty, image sizes (0, 0). */
CV_EXPORTS TwoViewCase matchDescriptors(const std::vector<KeyPoint>& keypoints1, InputArray descriptors1,
                                        const std::vector<KeyPoint>& keypoints2, InputArray descriptors2);

//! @}
}  // namespace beem
}  // namespace cv

#endif  // OPENCV_BEEM_TWO_VIEW_CASE_HPP
