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

    /** A sequential probability ratio test (Wald) that F keeps the members of a trusted support:
        @p order's members are tested in turn, each consistent one weighing for "good" (a member is
        kept with probability 1 - eta) and each lost one for "bad" (kept with probability delta).
        Returns false once the evidence for "bad" reaches @p logA (so a good model is rejected with
        probability at most exp(-logA)), true once the evidence for "good" does, or at the end.
        @p tested receives the number of members evaluated. */
    bool keepsSupport(const Eigen::Matrix3d& F, const std::vector<int>& order, double eta, double delta,
                      double logA, int& tested) const;

private:
    bool extraPointsConsistent(const Eigen::Matrix3d& F, int i) const;

    const std::vector<SiftCorrespondence>& corr_;
    std::vector<double> x1_, y1_, x2_, y2_;  // centres, structure of arrays
    double thr2_;
};

}  // namespace detail
}  // namespace beem
}  // namespace cv

#endif  // OPENCV_BEEM_SUPPORT_SCORER_HPP
