// This file is part of the beem module. See README.md at the top of the repository.
#include "precomp.hpp"

#include "support_scorer.hpp"

#include "fundamental_solvers.hpp"

namespace cv {
namespace beem {
namespace detail {

bool SupportScorer::consistent(const Eigen::Matrix3d& F, int i) const {
    const SiftCorrespondence& c = corr_[i];
    if (!(sampsonSquared(F, c.x1[0], c.y1[0], c.x2[0], c.y2[0]) <= thr2_)) return false;
    for (int k = 1; k < 4; k++)
        if (!(sampsonSquared(F, c.x1[k], c.y1[k], c.x2[k], c.y2[k]) <= c.offThreshold2)) return false;
    return true;
}

int SupportScorer::score(const Eigen::Matrix3d& F, std::vector<int>* members) const {
    if (members) members->clear();
    int count = 0;
    const int n = (int)corr_.size();
    for (int i = 0; i < n; i++) {
        if (consistent(F, i)) {
            count++;
            if (members) members->push_back(i);
        }
    }
    return count;
}

}  // namespace detail
}  // namespace beem
}  // namespace cv
