// This file is part of the beem module. See README.md at the top of the repository.
#ifndef OPENCV_BEEM_SUPPORT_SCORER_HPP
#define OPENCV_BEEM_SUPPORT_SCORER_HPP

#include <Eigen/Core>
#include <vector>

#include "sampson_margins.hpp"
#include "two_sift_points.hpp"

namespace cv {
namespace beem {
namespace detail {

/** The double-precision verdicts of the scorer on correspondence @p c, F given by its coefficients
    row by row (rowMajorCoefficients): its centre within the threshold (@p thr2, squared), and its
    three other points within theirs (SiftCorrespondence::offThreshold2). */
inline bool siftCentreConsistent(const double* f, const SiftCorrespondence& c, double thr2) {
    return sampsonMargin(f, c.x1(0), c.y1(0), c.x2(0), c.y2(0), thr2) >= 0;
}
inline bool siftExtraPointsConsistent(const double* f, const SiftCorrespondence& c) {
    bool all = true;  // all three tested, without a branch per point
    for (int k = 1; k < 4; k++)
        all &= sampsonMargin(f, c.x1(k), c.y1(k), c.x2(k), c.y2(k), c.offThreshold2) >= 0;
    return all;
}

/** Counts the SIFT correspondences consistent with a model: the centre point within the threshold,
    then the three other points within threshold * sqrt(s s'). The points are kept in contiguous
    arrays (one per point and coordinate) and tested a block at a time: first every centre, in a
    loop the compiler vectorises, because that test rejects nearly every outlier; then the three
    other points of the centres that passed, without a branch per point.
    The vectorised loops run in single precision, on coordinates centred and scaled to order one:
    twice the points per instruction, half the memory. They give a verdict only where a bound on
    their rounding error allows it; the few points within that bound of the threshold are tested
    again in double precision, so the verdicts are those of sampsonMargin in doubles, bit for bit. */
class SupportScorer {
public:
    /** @p corr must outlive the scorer (the double-precision verdicts read it). With
        @p centresOnly, every correspondence's three other points are its centre (point
        correspondences), and only the centre is tested. The single-precision arrays are kept in
        @p storage when given (it must outlive the scorer and not be shared with another one alive),
        in the scorer's own vector otherwise. */
    SupportScorer(const std::vector<SiftCorrespondence>& corr, double threshold, bool centresOnly = false,
                  std::vector<float>* storage = nullptr);

    int size() const { return n_; }
    /** Support of F; members written to @p members, in increasing order, when not null. With
        @p bar >= 0 the count stops, and -1 is returned with no members, as soon as the support
        cannot exceed @p bar any more (the caller only wants supports above it). @p expected, a
        guess of the support, only chooses how the first block is tested (the verdicts are the
        same either way). */
    int score(const Eigen::Matrix3d& F, std::vector<int>* members, int bar = -1, int expected = -1) const;

    /** A sequential probability ratio test (Wald; Chum and Matas' R-RANSAC with SPRT) of whether F
        can match a support rate @p epsilon: correspondences are tested in index order (which the
        caller makes a random order), each consistent one weighing for "good" (rate epsilon) and
        each other one for "bad" (rate @p delta < epsilon). Returns false once the evidence for
        "bad" reaches @p logA, so a model with a support rate of at least epsilon is rejected with
        probability at most exp(-logA); true once the evidence for "good" reaches it, or at the end. */
    bool sequentialTest(const Eigen::Matrix3d& F, double epsilon, double delta, double logA) const;

private:
    /** The correspondences start + j (j < count <= kBlock) consistent with F (given row by row in
        @p f, and as @p model for the single-precision pass), written to @p consistent in increasing
        order; returns their number. All four points are tested together when @p dense (many
        centres are expected to pass), the centres first otherwise. @p centres is set to what
        chooses how the next block is tested: the number consistent when @p dense (or when only
        centres are tested), otherwise the number of centres the single-precision pass did not
        rule out. */
    int verdicts(const double* f, const FloatModel& model, int start, int count, bool dense, int* consistent,
                 int& centres) const;
    /** F for the single-precision pass: in the frame of the float arrays, with its error bound. */
    FloatModel floatModel(const Eigen::Matrix3d& F) const;
    /** The double-precision verdicts on the centre of correspondence i and on its three other
        points, F given by its coefficients row by row. */
    bool centreConsistent(const double* f, int i) const;
    bool extraPointsConsistent(const double* f, int i) const;

    static const int kBlock = 64;
    // A block is tested densely (all four points in single precision at once) when at least
    // 1 / kDenseShare of the block before passed: from there on that pass costs less than the
    // double-precision test of the three other points of each centre that passed. Interleaved
    // against a third (the earlier choice) on the benchmark grid's scenes (N = 300-10000, 10-70%
    // inliers), an eighth gave a lower median time in every cell, 4% over the grid and up to 13% at
    // N = 10000 with 20% inliers; a twelfth and a sixteenth were within 0.5% of it, a fifth 2%
    // slower. The verdicts are the same either way.
    static const int kDenseShare = 8;
    const std::vector<SiftCorrespondence>& corr_;  // outlives the scorer
    int n_;
    double thr2_;
    bool centresOnly_;
    // The single-precision copies, in the frame x~ = (x - centre) * scale_ of each view, and the
    // thresholds in that frame (times scale_^2).
    std::vector<float> ownStorage_;
    const float *fx1_[4], *fy1_[4], *fx2_[4], *fy2_[4], *fOffThreshold2_;
    float fThr2_;
    double centre1_[2], centre2_[2], scale_;
    double maxFloat_[4], maxPixel_[4];  // the largest |x1|, |y1|, |x2|, |y2| of all points, in each frame
};

}  // namespace detail
}  // namespace beem
}  // namespace cv

#endif  // OPENCV_BEEM_SUPPORT_SCORER_HPP
