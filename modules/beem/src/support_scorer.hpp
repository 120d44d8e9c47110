// This file is part of the beem module. See README.md at the top of the repository.
#ifndef OPENCV_BEEM_SUPPORT_SCORER_HPP
#define OPENCV_BEEM_SUPPORT_SCORER_HPP

#include <Eigen/Core>
#include <vector>

#include "two_sift_points.hpp"

namespace cv {
namespace beem {
namespace detail {

/** Counts the SIFT correspondences consistent with a model: the centre point within the threshold,
    then the three other points within threshold * sqrt(s s'). The centres are kept in contiguous
    arrays and tested first, because that test rejects nearly every outlier: the other three points
    are evaluated only for the centres that pass. */
class SupportScorer {
public:
    SupportScorer(const std::vector<SiftCorrespondence>& corr, double threshold);

    int size() const { return (int)corr_.size(); }
    /** Support of F; members written to @p members when not null. */
    int score(const Eigen::Matrix3d& F, std::vector<int>* members) const;
    /** Whether correspondence i is consistent with F. */
    bool consistent(const Eigen::Matrix3d& F, int i) const;

    /** Sets the order in which sequentialTest visits the correspondences (a permutation of 0..n-1,
        or any list of indices). The centres are copied in that order, so that the test reads
        contiguous arrays like score() does. */
    void setTestOrder(const std::vector<int>& order);

    /** A sequential probability ratio test (Wald; Chum and Matas' R-RANSAC with SPRT) of whether F
        can match a support rate @p epsilon: correspondences are tested in the order given to
        setTestOrder, each consistent one weighing for "good" (rate epsilon) and each other one for
        "bad" (rate @p delta < epsilon). Returns false once the evidence for "bad" reaches @p logA,
        so a model with a support rate of at least epsilon is rejected with probability at most
        exp(-logA); true once the evidence for "good" reaches it, or at the end of the order. */
    bool sequentialTest(const Eigen::Matrix3d& F, double epsilon, double delta, double logA) const;

private:
    bool extraPointsConsistent(const Eigen::Matrix3d& F, int i) const;

    const std::vector<SiftCorrespondence>& corr_;
    std::vector<double> x1_, y1_, x2_, y2_;      // centres, structure of arrays
    std::vector<int> order_;                     // the order of sequentialTest
    std::vector<double> ox1_, oy1_, ox2_, oy2_;  // the centres in that order
    double thr2_;
};

}  // namespace detail
}  // namespace beem
}  // namespace cv

#endif  // OPENCV_BEEM_SUPPORT_SCORER_HPP
