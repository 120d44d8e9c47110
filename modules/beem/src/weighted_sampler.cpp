// This file is part of the beem module. See README.md at the top of the repository.
#include "weighted_sampler.hpp"

#include "precomp.hpp"

namespace cv {
namespace beem {
namespace detail {

void WeightedSampler::reset(const std::vector<int>& items, const std::vector<double>& weights) {
    items_ = items;
    const int n = (int)items_.size();
    const uint64 whole = (uint64)1 << 32;
    threshold_.assign(n, whole);
    alias_.resize(n);
    for (int i = 0; i < n; i++) alias_[i] = i;
    mark_.assign(n, 0);
    epoch_ = 0;
    double sum = 0;
    for (int i = 0; i < n; i++) sum += std::max(0.0, weights[items_[i]]);
    if (!(sum > 0) || !std::isfinite(sum)) return;  // all weights zero: sample uniformly
    // Every position holds mass 1 of the n scaled weights: its own share, topped up from one item
    // that has more than 1.
    // Each position goes to the small or the large stack by a counted step, not a branch (the
    // weights' side of 1 is unpredictable: the branch and the push_backs were most of a reset of
    // 3170 items, 5% of a call on aloe at 1/2 scale).
    std::vector<double>& scaled = scaled_;
    std::vector<int>& small = small_;
    std::vector<int>& large = large_;
    scaled.resize(n);
    small.resize(n);
    large.resize(n);
    int smalls = 0, larges = 0;
    const double toMass = n / sum;
    for (int i = 0; i < n; i++) {
        const double m = std::max(0.0, weights[items_[i]]) * toMass;
        scaled[i] = m;
        small[smalls] = i;
        large[larges] = i;
        smalls += m < 1.0;
        larges += !(m < 1.0);
    }
    while (smalls > 0 && larges > 0) {
        const int s = small[--smalls], l = large[larges - 1];
        threshold_[s] = (uint64)(scaled[s] * (double)whole);
        alias_[s] = l;
        scaled[l] -= 1.0 - scaled[s];
        if (scaled[l] < 1.0) {
            larges--;
            small[smalls++] = l;
        }
    }
    // What is left holds mass 1 up to rounding, and keeps its whole threshold.
}

void WeightedSampler::draw(RNG& rng, int k, std::vector<int>& out) {
    const int n = (int)items_.size();
    CV_DbgAssert(k <= n);
    if (++epoch_ == 0) {  // the marks wrapped around: clear them
        std::fill(mark_.begin(), mark_.end(), 0u);
        epoch_ = 1;
    }
    int drawn = 0, attempts = 0;
    while (drawn < k) {
        int pos;
        if (attempts++ < 20 * k + 20) {
            // The high half of r * n is a uniform position, the low half a uniform fraction.
            const uint64 r = (uint64)rng.next() * (uint64)n;
            const int i = (int)(r >> 32);
            pos = (r & 0xffffffffu) < threshold_[i] ? i : alias_[i];
        } else {
            // A few items hold nearly all the weight: fill the rest uniformly.
            pos = rng.uniform(0, n);
        }
        if (mark_[pos] == epoch_) continue;
        mark_[pos] = epoch_;
        out.push_back(items_[pos]);
        drawn++;
    }
}

}  // namespace detail
}  // namespace beem
}  // namespace cv
