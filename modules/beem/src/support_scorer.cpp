// This file is part of the beem module. See README.md at the top of the repository.
#include "support_scorer.hpp"

#include "fundamental_solvers.hpp"
#include "precomp.hpp"

namespace cv {
namespace beem {
namespace detail {

SupportScorer::SupportScorer(const std::vector<SiftCorrespondence>& corr, double threshold)
    : corr_(corr), thr2_(threshold * threshold) {
    const size_t n = corr.size();
    x1_.resize(n);
    y1_.resize(n);
    x2_.resize(n);
    y2_.resize(n);
    for (size_t i = 0; i < n; i++) {
        x1_[i] = corr[i].x1[0];
        y1_[i] = corr[i].y1[0];
        x2_[i] = corr[i].x2[0];
        y2_[i] = corr[i].y2[0];
    }
}

bool SupportScorer::extraPointsConsistent(const Eigen::Matrix3d& F, int i) const {
    const SiftCorrespondence& c = corr_[i];
    for (int k = 1; k < 4; k++)
        if (!(sampsonSquared(F, c.x1[k], c.y1[k], c.x2[k], c.y2[k]) <= c.offThreshold2)) return false;
    return true;
}

bool SupportScorer::consistent(const Eigen::Matrix3d& F, int i) const {
    return sampsonSquared(F, x1_[i], y1_[i], x2_[i], y2_[i]) <= thr2_ && extraPointsConsistent(F, i);
}

int SupportScorer::score(const Eigen::Matrix3d& F, std::vector<int>* members) const {
    if (members) members->clear();
    const int n = (int)x1_.size();
    const double f00 = F(0, 0), f01 = F(0, 1), f02 = F(0, 2), f10 = F(1, 0), f11 = F(1, 1), f12 = F(1, 2);
    const double f20 = F(2, 0), f21 = F(2, 1), f22 = F(2, 2);
    const double* x1 = x1_.data();
    const double* y1 = y1_.data();
    const double* x2 = x2_.data();
    const double* y2 = y2_.data();
    int count = 0;
    // Blocks of centre tests without branches (the compiler vectorises them), then the extra points
    // of the few centres that passed.
    const int block = 64;
    unsigned char pass[block];
    for (int start = 0; start < n; start += block) {
        const int end = std::min(n, start + block);
        for (int i = start; i < end; i++) {
            const double a = f00 * x1[i] + f01 * y1[i] + f02;
            const double b = f10 * x1[i] + f11 * y1[i] + f12;
            const double c = f20 * x1[i] + f21 * y1[i] + f22;
            const double d = f00 * x2[i] + f10 * y2[i] + f20;
            const double e = f01 * x2[i] + f11 * y2[i] + f21;
            const double r = x2[i] * a + y2[i] * b + c;
            const double g = a * a + b * b + d * d + e * e;
            pass[i - start] = (unsigned char)(r * r <= thr2_ * g);
        }
        for (int i = start; i < end; i++) {
            if (!pass[i - start] || !extraPointsConsistent(F, i)) continue;
            count++;
            if (members) members->push_back(i);
        }
    }
    return count;
}

bool SupportScorer::sequentialTest(const Eigen::Matrix3d& F, const std::vector<int>& order, double epsilon,
                                   double delta, double logA) const {
    const double consistentWeight = std::log(delta / epsilon);
    const double inconsistentWeight = std::log((1 - delta) / (1 - epsilon));
    double evidence = 0;  // log-likelihood ratio of "bad" over "good"
    for (int i : order) {
        evidence += consistent(F, i) ? consistentWeight : inconsistentWeight;
        if (evidence >= logA) return false;
        if (evidence <= -logA) return true;
    }
    return true;
}

}  // namespace detail
}  // namespace beem
}  // namespace cv
