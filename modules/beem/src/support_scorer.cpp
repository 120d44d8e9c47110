// This file is part of the beem module. See README.md at the top of the repository.
#include "support_scorer.hpp"

#include "precomp.hpp"
#include "sampson_margins.hpp"

namespace cv {
namespace beem {
namespace detail {

SupportScorer::SupportScorer(const std::vector<SiftCorrespondence>& corr, double threshold)
    : n_((int)corr.size()), thr2_(threshold * threshold) {
    for (int k = 0; k < 4; k++) {
        x1_[k].resize(n_);
        y1_[k].resize(n_);
        x2_[k].resize(n_);
        y2_[k].resize(n_);
        for (int i = 0; i < n_; i++) {
            x1_[k][i] = corr[i].x1[k];
            y1_[k][i] = corr[i].y1[k];
            x2_[k][i] = corr[i].x2[k];
            y2_[k][i] = corr[i].y2[k];
        }
    }
    offThreshold2_.resize(n_);
    for (int i = 0; i < n_; i++) offThreshold2_[i] = corr[i].offThreshold2;
}

int SupportScorer::verdicts(const Eigen::Matrix3d& F, int start, int count, bool dense,
                            unsigned char* ok) const {
    double margin[kBlock];
    if (dense) {
        // Most centres pass: all four points of the whole block in one vectorised pass.
        const double* x1[4] = {&x1_[0][start], &x1_[1][start], &x1_[2][start], &x1_[3][start]};
        const double* y1[4] = {&y1_[0][start], &y1_[1][start], &y1_[2][start], &y1_[3][start]};
        const double* x2[4] = {&x2_[0][start], &x2_[1][start], &x2_[2][start], &x2_[3][start]};
        const double* y2[4] = {&y2_[0][start], &y2_[1][start], &y2_[2][start], &y2_[3][start]};
        siftConsistency(F, x1, y1, x2, y2, count, thr2_, &offThreshold2_[start], margin);
        int m = 0;
        for (int j = 0; j < count; j++) {
            ok[j] = margin[j] >= 0;
            m += ok[j];
        }
        return m;
    }
    sampsonMargins(F, &x1_[0][start], &y1_[0][start], &x2_[0][start], &y2_[0][start], count, thr2_, margin);
    int passed[kBlock], m = 0;
    for (int j = 0; j < count; j++) {
        ok[j] = 0;
        passed[m] = start + j;
        m += margin[j] >= 0;
    }
    // Few passed: their other three points, gathered without branches and all tested, which costs
    // less than the mispredicted exits of testing them one by one.
    double f[9];
    rowMajorCoefficients(F, f);
    for (int t = 0; t < m; t++) {
        const int i = passed[t];
        bool all = true;
        for (int k = 1; k < 4; k++)
            all &= sampsonMargin(f, x1_[k][i], y1_[k][i], x2_[k][i], y2_[k][i], offThreshold2_[i]) >= 0;
        ok[i - start] = (unsigned char)all;
    }
    return m;
}

int SupportScorer::score(const Eigen::Matrix3d& F, std::vector<int>* members, int bar) const {
    if (!F.allFinite()) {  // no correspondence is consistent with a model that is not finite
        if (members) members->clear();
        return 0;
    }
    if (members) members->resize(n_);
    int* out = members ? members->data() : nullptr;
    int count = 0;
    unsigned char ok[kBlock];
    bool dense = false;
    for (int start = 0; start < n_; start += kBlock) {
        const int size = std::min(kBlock, n_ - start);
        // The centres that passed in a block choose how the next one is tested.
        dense = 2 * verdicts(F, start, size, dense, ok) >= size;
        if (out) {
            for (int j = 0; j < size; j++) {  // written without a branch, kept when consistent
                out[count] = start + j;
                count += ok[j];
            }
        } else {
            for (int j = 0; j < size; j++) count += ok[j];
        }
        if (bar >= 0 && count + (n_ - start - size) <= bar) {
            if (members) members->clear();
            return -1;
        }
    }
    if (members) members->resize(count);
    return count;
}

bool SupportScorer::sequentialTest(const Eigen::Matrix3d& F, double epsilon, double delta,
                                   double logA) const {
    if (!F.allFinite()) return false;
    const double consistentWeight = std::log(delta / epsilon);
    const double inconsistentWeight = std::log((1 - delta) / (1 - epsilon));
    double evidence = 0;  // log-likelihood ratio of "bad" over "good"
    // The test decides after tens of correspondences: blocks this small waste few tests.
    const int block = 16;
    unsigned char ok[block];
    bool dense = false;
    for (int start = 0; start < n_; start += block) {
        const int size = std::min(block, n_ - start);
        dense = 2 * verdicts(F, start, size, dense, ok) >= size;
        for (int j = 0; j < size; j++) {
            evidence += ok[j] ? consistentWeight : inconsistentWeight;
            if (evidence >= logA) return false;
            if (evidence <= -logA) return true;
        }
    }
    return true;
}

}  // namespace detail
}  // namespace beem
}  // namespace cv
