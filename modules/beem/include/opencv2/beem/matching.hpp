// This file is part of the beem module. See LICENSE and README.md at the top of the repository.
#ifndef OPENCV_BEEM_MATCHING_HPP
#define OPENCV_BEEM_MATCHING_HPP

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>

namespace cv {
namespace beem {

//! @addtogroup beem
//! @{

/** @brief knnMatch(k >= 2) output to BEEM's inputs: two keypoint lists and Lowe's ratio
@cite Lowe2004SIFT of each match.

Entry i of the outputs is query keypoint knnMatches[q][0].queryIdx <-> train keypoint
knnMatches[q][0].trainIdx, with ratio distance0 / distance1; matches[i] is that DMatch, so the mask
of findFundamentalMatBEEM marks matches[i] with mask[i]. Lists with fewer than two neighbours are
skipped (LSH, or a train set of one descriptor, can return them).

@param queryKeypoints keypoints of the query descriptors given to knnMatch.
@param trainKeypoints keypoints of the train descriptors.
@param knnMatches the output of DescriptorMatcher::knnMatch with k >= 2, each list sorted by
       distance as knnMatch returns it.
@param keypoints1 query keypoint of each kept list.
@param keypoints2 train keypoint of each kept list.
@param ratios distance0 / distance1 of each kept list, in [0, 1]; 1 when distance1 is 0 (two
       identical neighbours tell nothing apart).
@param matches knnMatches[q][0] of each kept list.

Every output may be empty (no list with two neighbours); the outputs are written only when the call
succeeds, and may be the same vectors as the inputs.

A queryIdx or trainIdx outside its keypoints, or a negative, NaN or unsorted pair of distances,
throws cv::Exception naming the list.
*/
CV_EXPORTS_W void fromKnnMatches(const std::vector<KeyPoint>& queryKeypoints,
                                 const std::vector<KeyPoint>& trainKeypoints,
                                 const std::vector<std::vector<DMatch>>& knnMatches,
                                 CV_OUT std::vector<KeyPoint>& keypoints1,
                                 CV_OUT std::vector<KeyPoint>& keypoints2, CV_OUT std::vector<float>& ratios,
                                 CV_OUT std::vector<DMatch>& matches);

/** @brief Parameters of ratioMatch; every field says its default.

The index is cv::flann's (FLANN @cite Muja2009FLANN): randomized kd-trees for float descriptors,
LSH for binary ones. On 5000 x 5000 descriptors of the aloe pair the defaults keep 96% (SIFT) and
97% (ORB) of the matches that exact 2-NN search accepts at ratio 0.8, SIFT about 11x faster than
cv::BFMatcher. On pairs with a strong viewpoint change they keep fewer (82-86% on graf1/graf3);
more trees and checks (SIFT) or a probe level of 2 (binary) keep more, at a cost in time.
@ref beem_matching has the measurements. */
struct CV_EXPORTS_W_SIMPLE RatioMatcherParams {
    /** @brief Every field at its default. */
    CV_WRAP RatioMatcherParams();

    /** @brief Randomized kd-trees searched together, for float descriptors (SIFT). Default 1. */
    CV_PROP_RW int trees;
    /** @brief Leaves of the kd-trees visited per query, for float descriptors: more find the true
        nearest neighbours more often, and cost time. Default 28. */
    CV_PROP_RW int checks;
    /** @brief Hash tables of the LSH index, for binary descriptors (ORB, AKAZE, BRISK). Default 8. */
    CV_PROP_RW int lshTables;
    /** @brief Bits of each LSH key. Default 16. */
    CV_PROP_RW int lshKeySize;
    /** @brief Neighbouring buckets probed: keys within this Hamming distance of the query's.
        Default 1. */
    CV_PROP_RW int lshMultiProbeLevel;
    /** @brief Seed of the random trees and hash functions: the same descriptors give the same
        matches. cv::theRNG() of the calling thread is used for them and left as it was. Default 0. */
    CV_PROP_RW int randomSeed;
};

/** @brief Approximate 2-NN matching with Lowe's ratio, as input for findFundamentalMatBEEM.

The ratio is Lowe's (nearest over second-nearest descriptor distance) @cite Lowe2004SIFT.

Each query descriptor is matched with its nearest train descriptor, approximately: float
descriptors (CV_32F, e.g. SIFT) by randomized kd-trees with L2 distance, binary ones (CV_8U, e.g.
ORB, AKAZE, BRISK) by LSH with Hamming distance (cv::flann @cite Muja2009FLANN). The outputs are those of
fromKnnMatches for the two nearest neighbours found; no ratio threshold is applied (the estimator
does that). The search runs on cv::getNumThreads() threads; the result does not depend on them.

@param queryKeypoints keypoints of the first image, one per row of @p queryDescriptors.
@param queryDescriptors N1 x D descriptors of the first image, CV_32F or CV_8U.
@param trainKeypoints keypoints of the second image, one per row of @p trainDescriptors.
@param trainDescriptors N2 x D descriptors of the second image, same type and width.
@param keypoints1 see fromKnnMatches.
@param keypoints2 see fromKnnMatches.
@param ratios see fromKnnMatches (distances as cv::BFMatcher reports them: L2, or Hamming bits).
@param matches see fromKnnMatches: queryIdx, trainIdx and distance of each nearest neighbour.
@param params index and search parameters. Default RatioMatcherParams() (one kd-tree, 28 checks;
       LSH with 8 tables, 16-bit keys, probe level 1).

With fewer than two train descriptors no ratio exists and the outputs are empty. Keypoints and
descriptors of different counts, or descriptors of another type or of different widths, throw
cv::Exception.
*/
CV_EXPORTS_W void ratioMatch(const std::vector<KeyPoint>& queryKeypoints, InputArray queryDescriptors,
                             const std::vector<KeyPoint>& trainKeypoints, InputArray trainDescriptors,
                             CV_OUT std::vector<KeyPoint>& keypoints1,
                             CV_OUT std::vector<KeyPoint>& keypoints2, CV_OUT std::vector<float>& ratios,
                             CV_OUT std::vector<DMatch>& matches,
                             const RatioMatcherParams& params = RatioMatcherParams());

/** @brief The detector and descriptor of a beem::PriorDetector, with the settings its shipped prior
was learned with.

cv::SIFT::create(), cv::ORB::create(5000) (OpenCV's default of 500 features is too few for a
fundamental matrix on a megapixel image), cv::AKAZE::create(). The shipped priors describe these;
other settings shift the ratios and call for a prior of their own (samples/beem_learn_prior).
@param detector a PriorDetector (DETECTOR_SIFT, DETECTOR_ORB or DETECTOR_AKAZE).
@return the Feature2D; throws cv::Exception for another value. */
CV_EXPORTS_W Ptr<Feature2D> createPriorFeatures(int detector);

//! @}
}  // namespace beem
}  // namespace cv

#endif  // OPENCV_BEEM_MATCHING_HPP
