// This file is part of the beem module. See README.md at the top of the repository.
#include "support_moments.hpp"

#include "precomp.hpp"

namespace cv {
namespace beem {
namespace detail {

void SupportMoments::add(const SiftCorrespondence& c, double weight) {
    addCentre(moments_, c, t1_, t2_, weight);
}

void SupportMoments::recompute(const std::vector<SiftCorrespondence>& corr) {
    moments_ = EpipolarMoments();
    for (int i : members_) add(corr[i], 1.0);
    changes_ = 0;
}

void SupportMoments::reset(const std::vector<SiftCorrespondence>& corr, const std::vector<int>& support) {
    members_ = support;
    std::vector<PointPair> centres;
    centres.reserve(support.size());
    for (int i : support) centres.emplace_back(corr[i].x1(0), corr[i].y1(0), corr[i].x2(0), corr[i].y2(0));
    valid_ = computeNormalizations(centres.data(), nullptr, (int)centres.size(), t1_, t2_);
    if (valid_) recompute(corr);
}

int SupportMoments::ownFit(CentresFit& fit) const {
    if (!valid_ || members_.size() < 8) return 0;
    const Matrix9d M = moments_.normalMatrix();
    // Entry 3 r + c of the monomials is x2_r x1_c (x = (u, v, 1) in the normalized frame): with the
    // other view's 1, view 1's u and v are entries 6 and 7, view 2's 2 and 5, and entry 8 is 1.
    const double n = M(8, 8);
    const int uAt[2] = {6, 2}, vAt[2] = {7, 5};
    const Normalization* from[2] = {&t1_, &t2_};
    Normalization* to[2] = {&fit.t1, &fit.t2};
    Eigen::Matrix3d A[2];  // from this frame to the set's own, per view
    for (int v = 0; v < 2; v++) {
        const double cu = M(uAt[v], 8) / n, cv = M(vAt[v], 8) / n;
        const double d = (M(uAt[v], uAt[v]) + M(vAt[v], vAt[v])) / n - cu * cu - cv * cv;
        const double s = from[v]->s;
        if (!(d / (s * s) > 1e-24)) return 0;  // computeNormalizations's test, in pixels
        const double k = std::sqrt(2.0 / d);
        to[v]->cx = from[v]->cx + cu / s;
        to[v]->cy = from[v]->cy + cv / s;
        to[v]->s = s * k;
        A[v] << k, 0, -k * cu, 0, k, -k * cv, 0, 0, 1;
    }
    // The monomials move by A2 (x) A1, the normal matrix by it on both sides.
    Matrix9d T;
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            for (int r2 = 0; r2 < 3; r2++)
                for (int c2 = 0; c2 < 3; c2++) T(3 * r + c, 3 * r2 + c2) = A[1](r, r2) * A[0](c, c2);
    // Coefficient-based products: a 9x9 product otherwise goes through Eigen's general matrix
    // product, whose kernels were 98 lines of code (6 KB) read from memory in a call after a cache
    // flush (N = 300, 70% inliers, callgrind's cache model).
    const Matrix9d TM = T.lazyProduct(M);
    return fundamentalFromNormalMatrix(TM.lazyProduct(T.transpose()), fit.t1, fit.t2, true, fit.F);
}

void SupportMoments::moveTo(const std::vector<SiftCorrespondence>& corr, const std::vector<int>& support) {
    if (!valid_) {
        reset(corr, support);
        return;
    }
    // Both lists are increasing: one merge finds the rows to take out and to put in.
    size_t a = 0, b = 0;
    while (a < members_.size() || b < support.size()) {
        if (b == support.size() || (a < members_.size() && members_[a] < support[b])) {
            add(corr[members_[a++]], -1.0);
            changes_++;
        } else if (a == members_.size() || support[b] < members_[a]) {
            add(corr[support[b++]], 1.0);
            changes_++;
        } else {
            a++;
            b++;
        }
    }
    members_ = support;
    // Taking rows out again leaves rounding behind; sums computed afresh once the changes add up to
    // the size of the set keep it at the level of one summation, at O(1) per change.
    if (changes_ > members_.size()) recompute(corr);
}

}  // namespace detail
}  // namespace beem
}  // namespace cv
