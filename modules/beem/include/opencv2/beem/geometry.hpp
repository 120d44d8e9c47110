// This file is part of the beem module. See LICENSE and README.md at the top of the repository.
#ifndef OPENCV_BEEM_GEOMETRY_HPP
#define OPENCV_BEEM_GEOMETRY_HPP

#include <opencv2/core.hpp>

namespace cv {
namespace beem {

//! @addtogroup beem_geometry
//! @{

/** @brief The four points of a keypoint (Section IV of @cite Goshen2008BEEM): its centre and three
points at distance l = pointOffset * KeyPoint::size, at the keypoint's angle theta and theta + 120,
+ 240 degrees (OpenCV's angle convention: degrees, y axis down, the descriptor's x axis along
(cos, sin)). The direction's cosine and sine are taken in single precision, as the angle is given
(within 1e-6 of the exact ones).
@param keypoint the keypoint: KeyPoint::pt, KeyPoint::size (> 0) and KeyPoint::angle (degrees).
@param pointOffset l in KeyPoint::size units (BEEMParams::pointOffset, default 2.625).
@param points output: the centre, then the three points in the order of their angles. */
CV_EXPORTS void twoSiftPoints(const KeyPoint& keypoint, double pointOffset, Point2d points[4]);

/** @brief Normalized eight-point algorithm (Hartley @cite Hartley1997EightPoint) on n >= 8
correspondences.
@param points1 n points of the first image.
@param points2 the n corresponding points of the second image.
@param enforceRank2 project the solution onto the rank-2 matrices (false: the 2-SIFT-NSC model)
@param F output: the solution, with x2^T F x1 = 0 (written only when one is returned).
@return the number of solutions, 1, or 0 when the points are too few or degenerate. */
CV_EXPORTS int fundamentalFromEightPoints(const std::vector<Point2d>& points1,
                                          const std::vector<Point2d>& points2, bool enforceRank2, Matx33d& F);

/** @brief Seven-point algorithm @cite Hartley2004MVG on exactly seven correspondences.
@param points1 seven points of the first image.
@param points2 the seven corresponding points of the second image.
@param Fs output: the real solutions, each of rank 2 with x2^T F x1 = 0.
@return the number of real solutions (1 to 3) written to @p Fs, 0 when degenerate. */
CV_EXPORTS int fundamentalFromSevenPoints(const std::vector<Point2d>& points1,
                                          const std::vector<Point2d>& points2, std::vector<Matx33d>& Fs);

/** @brief Sampson distance @cite Hartley2004MVG (px, not squared) of x1 <-> x2 from F, with
x2^T F x1 = 0.
@param F the fundamental matrix.
@param x1 the point in the first image.
@param x2 the point in the second image.
@return the first-order geometric distance of the correspondence from F, in pixels. */
CV_EXPORTS double sampsonDistance(const Matx33d& F, const Point2d& x1, const Point2d& x2);

/** @brief Whether a SIFT correspondence is consistent with F (Section IV of @cite Goshen2008BEEM):
the centre within @p threshold and the three other points within threshold * sqrt(s1 * s2),
s = KeyPoint::size / 2.
@param F the fundamental matrix, x2^T F x1 = 0.
@param k1 the keypoint of the first image.
@param k2 the keypoint of the second image.
@param threshold Sampson distance of the centres, px (BEEMParams::threshold, default 1.5).
@param pointOffset l in KeyPoint::size units (BEEMParams::pointOffset, default 2.625).
@return true when all four points of the correspondence are within their thresholds. */
CV_EXPORTS bool isSiftConsistent(const Matx33d& F, const KeyPoint& k1, const KeyPoint& k2, double threshold,
                                 double pointOffset);

/** @brief The 2-SIFT-NSC hypothesis (Section IV of @cite Goshen2008BEEM): the normalized
eight-point algorithm without the rank-2 constraint on the four points of each of two SIFT
correspondences a and b.
@param a1 the first correspondence's keypoint in the first image.
@param a2 the first correspondence's keypoint in the second image.
@param b1 the second correspondence's keypoint in the first image.
@param b2 the second correspondence's keypoint in the second image.
@param pointOffset l in KeyPoint::size units (BEEMParams::pointOffset, default 2.625).
@param F output: the hypothesis (not of rank 2).
@return 1, or 0 when the eight points are degenerate. */
CV_EXPORTS int fundamentalFromTwoSift(const KeyPoint& a1, const KeyPoint& a2, const KeyPoint& b1,
                                      const KeyPoint& b2, double pointOffset, Matx33d& F);

/** @brief The support of models over a fixed set of SIFT correspondences, as the estimator scores
them (isSiftConsistent on every correspondence), with the four points computed once. */
class CV_EXPORTS SiftSupport {
public:
    /** @brief Computes the four points of every correspondence once.
        @param keypoints1 keypoints of the first image; keypoints1[i] corresponds to keypoints2[i].
        @param keypoints2 keypoints of the second image, same length.
        @param threshold Sampson distance of the centres, px (BEEMParams::threshold, default 1.5).
        @param pointOffset l in KeyPoint::size units (BEEMParams::pointOffset, default 2.625). */
    SiftSupport(const std::vector<KeyPoint>& keypoints1, const std::vector<KeyPoint>& keypoints2,
                double threshold, double pointOffset);
    /** @brief Releases the points. */
    ~SiftSupport();
    /** @brief Number of correspondences consistent with F.
        @param F the model, x2^T F x1 = 0.
        @return how many correspondences isSiftConsistent accepts. */
    int count(const Matx33d& F) const;
    /** @brief Indices of the correspondences consistent with F.
        @param F the model, x2^T F x1 = 0.
        @param out output: the indices, ascending. */
    void members(const Matx33d& F, std::vector<int>& out) const;

private:
    struct Impl;
    Ptr<Impl> impl_;
};

//! @}
}  // namespace beem
}  // namespace cv

#endif  // OPENCV_BEEM_GEOMETRY_HPP
