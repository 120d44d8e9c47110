// This file is part of the beem module. See LICENSE and README.md at the top of the repository.
#ifndef OPENCV_BEEM_GEOMETRY_HPP
#define OPENCV_BEEM_GEOMETRY_HPP

#include <opencv2/core.hpp>

namespace cv {
namespace beem {

//! @addtogroup beem_geometry
//! @{

/** @brief The four points of a keypoint (Section IV): its centre and three points at distance
l = pointOffset * KeyPoint::size, at the keypoint's angle theta and theta + 120, + 240 degrees
(OpenCV's angle convention: degrees, y axis down, the descriptor's x axis along (cos, sin)). */
CV_EXPORTS void twoSiftPoints(const KeyPoint& keypoint, double pointOffset, Point2d points[4]);

/** @brief Normalized eight-point algorithm (Hartley) on n >= 8 correspondences.
@param enforceRank2 project the solution onto the rank-2 matrices (false: the 2-SIFT-NSC model)
@return the number of solutions, 1, or 0 when the points are too few or degenerate. */
CV_EXPORTS int fundamentalFromEightPoints(const std::vector<Point2d>& points1,
                                          const std::vector<Point2d>& points2, bool enforceRank2, Matx33d& F);

/** @brief Seven-point algorithm on exactly seven correspondences.
@return the number of real solutions (1 to 3) written to @p Fs, 0 when degenerate. */
CV_EXPORTS int fundamentalFromSevenPoints(const std::vector<Point2d>& points1,
                                          const std::vector<Point2d>& points2, std::vector<Matx33d>& Fs);

/** @brief Sampson distance (px, not squared) of x1 <-> x2 from F, with x2^T F x1 = 0. */
CV_EXPORTS double sampsonDistance(const Matx33d& F, const Point2d& x1, const Point2d& x2);

/** @brief Whether a SIFT correspondence is consistent with F (Section IV): the centre within
@p threshold and the three other points within threshold * sqrt(s1 * s2), s = KeyPoint::size / 2. */
CV_EXPORTS bool isSiftConsistent(const Matx33d& F, const KeyPoint& k1, const KeyPoint& k2, double threshold,
                                 double pointOffset);

/** @brief The 2-SIFT-NSC hypothesis (Section IV): the normalized eight-point algorithm without
the rank-2 constraint on the four points of each of two SIFT correspondences a and b.
@return 1, or 0 when the eight points are degenerate. */
CV_EXPORTS int fundamentalFromTwoSift(const KeyPoint& a1, const KeyPoint& a2, const KeyPoint& b1,
                                      const KeyPoint& b2, double pointOffset, Matx33d& F);

/** @brief The support of models over a fixed set of SIFT correspondences, as the estimator scores
them (isSiftConsistent on every correspondence), with the four points computed once. */
class CV_EXPORTS SiftSupport {
public:
    SiftSupport(const std::vector<KeyPoint>& keypoints1, const std::vector<KeyPoint>& keypoints2,
                double threshold, double pointOffset);
    ~SiftSupport();
    /** Number of correspondences consistent with F. */
    int count(const Matx33d& F) const;
    /** Indices of the correspondences consistent with F. */
    void members(const Matx33d& F, std::vector<int>& out) const;

private:
    struct Impl;
    Ptr<Impl> impl_;
};

//! @}
}  // namespace beem
}  // namespace cv

#endif  // OPENCV_BEEM_GEOMETRY_HPP
