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
    std::vector<double> scaled(n);
    std::vector<int> small, large;
    for (int i = 0; i < n; i++) {
        scaled[i] = std::max(0.0, weights[items_[i]]) * n / sum;
        (scaled[i] < 1.0 ? small : large).push_back(i);
    }
    while (!small.empty() && !large.empty()) {
        const int s = small.back(), l = large.back();
        small.pop_back();
        threshold_[s] = (uint64)(scaled[s] * (double)whole);
        alias_[s] = l;
        scaled[l] -= 1.0 - scaled[s];
        if (scaled[l] < 1.0) {
            large.pop_back();
            small.push_back(l);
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
