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

namespace {
/** The centre test of correspondences [0, n) of the arrays: margin[i] = thr2 g - r^2 is >= 0 when
    the squared Sampson distance r^2 / g is at most thr2 (a NaN fails). The loop has no branch and
    writes doubles, so that the compiler vectorises it with SSE2 (with a byte per verdict, GCC 12
    does not). */
void centreTests(const Eigen::Matrix3d& F, const double* x1, const double* y1, const double* x2,
                 const double* y2, int n, double thr2, double* margin) {
    const double f00 = F(0, 0), f01 = F(0, 1), f02 = F(0, 2), f10 = F(1, 0), f11 = F(1, 1), f12 = F(1, 2);
    const double f20 = F(2, 0), f21 = F(2, 1), f22 = F(2, 2);
    for (int i = 0; i < n; i++) {
        const double a = f00 * x1[i] + f01 * y1[i] + f02;
        const double b = f10 * x1[i] + f11 * y1[i] + f12;
        const double c = f20 * x1[i] + f21 * y1[i] + f22;
        const double d = f00 * x2[i] + f10 * y2[i] + f20;
        const double e = f01 * x2[i] + f11 * y2[i] + f21;
        const double r = x2[i] * a + y2[i] * b + c;
        const double g = a * a + b * b + d * d + e * e;
        margin[i] = thr2 * g - r * r;
    }
}
}  // namespace

bool SupportScorer::extraPointsConsistent(const Eigen::Matrix3d& F, int i) const {
    const SiftCorrespondence& c = corr_[i];
    for (int k = 1; k < 4; k++)
        if (!withinSampson(F, c.x1[k], c.y1[k], c.x2[k], c.y2[k], c.offThreshold2)) return false;
    return true;
}

bool SupportScorer::consistent(const Eigen::Matrix3d& F, int i) const {
    return withinSampson(F, x1_[i], y1_[i], x2_[i], y2_[i], thr2_) && extraPointsConsistent(F, i);
}

int SupportScorer::score(const Eigen::Matrix3d& F, std::vector<int>* members) const {
    if (members) members->clear();
    const int n = (int)x1_.size();
    int count = 0;
    // Blocks of centre tests, then the extra points of the few centres that passed.
    const int block = 64;
    double margin[block];
    for (int start = 0; start < n; start += block) {
        const int end = std::min(n, start + block);
        centreTests(F, &x1_[start], &y1_[start], &x2_[start], &y2_[start], end - start, thr2_, margin);
        for (int i = start; i < end; i++) {
            if (!(margin[i - start] >= 0) || !extraPointsConsistent(F, i)) continue;
            count++;
            if (members) members->push_back(i);
        }
    }
    return count;
}

void SupportScorer::setTestOrder(const std::vector<int>& order) {
    order_ = order;
    const size_t n = order.size();
    ox1_.resize(n);
    oy1_.resize(n);
    ox2_.resize(n);
    oy2_.resize(n);
    for (size_t j = 0; j < n; j++) {
        const int i = order[j];
        CV_DbgAssert(0 <= i && i < (int)x1_.size());
        ox1_[j] = x1_[i];
        oy1_[j] = y1_[i];
        ox2_[j] = x2_[i];
        oy2_[j] = y2_[i];
    }
}

bool SupportScorer::sequentialTest(const Eigen::Matrix3d& F, double epsilon, double delta,
                                   double logA) const {
    const double consistentWeight = std::log(delta / epsilon);
    const double inconsistentWeight = std::log((1 - delta) / (1 - epsilon));
    double evidence = 0;  // log-likelihood ratio of "bad" over "good"
    const int n = (int)order_.size();
    // The test decides after tens of correspondences: blocks this small waste few centre tests.
    const int block = 16;
    double margin[block];
    for (int start = 0; start < n; start += block) {
        const int end = std::min(n, start + block);
        centreTests(F, &ox1_[start], &oy1_[start], &ox2_[start], &oy2_[start], end - start, thr2_, margin);
        for (int j = start; j < end; j++) {
            const bool ok = margin[j - start] >= 0 && extraPointsConsistent(F, order_[j]);
            evidence += ok ? consistentWeight : inconsistentWeight;
            if (evidence >= logA) return false;
            if (evidence <= -logA) return true;
        }
    }
    return true;
}

}  // namespace detail
}  // namespace beem
}  // namespace cv
