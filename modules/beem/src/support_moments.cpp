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
