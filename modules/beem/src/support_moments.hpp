// This file is part of the beem module. See README.md at the top of the repository.
#ifndef OPENCV_BEEM_SUPPORT_MOMENTS_HPP
#define OPENCV_BEEM_SUPPORT_MOMENTS_HPP

#include <vector>

#include "normal_matrix.hpp"
#include "two_sift_points.hpp"

namespace cv {
namespace beem {
namespace detail {

/** Adds the centre of @p c, normalized by t1 and t2, to @p moments with @p weight. */
inline void addCentre(EpipolarMoments& moments, const SiftCorrespondence& c, const Normalization& t1,
                      const Normalization& t2, double weight) {
    moments.add((c.x1(0) - t1.cx) * t1.s, (c.y1(0) - t1.cy) * t1.s, (c.x2(0) - t2.cx) * t2.s,
                (c.y2(0) - t2.cy) * t2.s, weight);
}

/** An eight-point fit on the centres of a set and the normalization it was fitted in (Hartley's,
    of those centres). */
struct CentresFit {
    Eigen::Matrix3d F;
    Normalization t1, t2;
};

/** The normal matrix of the eight-point fit on the centres of a support set, kept up to date as
    the set changes. The supports that exploitation re-fits differ from each other by a few
    correspondences out of |S|, so moving from one to the next costs O(changes) instead of
    O(|S|) (at |C| in the thousands this was most of the cost of a re-fit). The normalization is
    Hartley's for the set the moments were started from; the sets that follow share nearly all of
    its members, so it stays a normalization of theirs in all but name. */
class SupportMoments {
public:
    /** Starts from @p support (increasing indices into @p corr): its normalization and sums. */
    void reset(const std::vector<SiftCorrespondence>& corr, const std::vector<int>& support);
    /** Moves to another support set, increasing indices too. */
    void moveTo(const std::vector<SiftCorrespondence>& corr, const std::vector<int>& support);

    /** The normalized eight-point fit on the centres of the current set (rank 2), as fundamental8pt
        fits them: in the set's own normalization (Hartley's), which the sums give, and to which the
        normal matrix moves exactly. Returns the number of models (0 or 1). */
    int ownFit(CentresFit& fit) const;

    bool valid() const { return valid_; }
    Matrix9d normalMatrix() const { return moments_.normalMatrix(); }
    const Normalization& normalization1() const { return t1_; }
    const Normalization& normalization2() const { return t2_; }

private:
    void add(const SiftCorrespondence& c, double weight);
    void recompute(const std::vector<SiftCorrespondence>& corr);

    bool valid_ = false;
    Normalization t1_, t2_;
    EpipolarMoments moments_;
    std::vector<int> members_;
    size_t changes_ = 0;  // rows added or removed since the sums were last computed afresh
};

}  // namespace detail
}  // namespace beem
}  // namespace cv

#endif  // OPENCV_BEEM_SUPPORT_MOMENTS_HPP
