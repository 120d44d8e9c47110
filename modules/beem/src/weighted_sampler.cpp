// This file is part of the beem module. See README.md at the top of the repository.
#include "weighted_sampler.hpp"

#include "precomp.hpp"

namespace cv {
namespace beem {
namespace detail {

void WeightedSampler::reset(const std::vector<int>& items, const std::vector<double>& weights) {
    items_ = items;
    cumulative_.resize(items_.size());
    double sum = 0;
    for (size_t i = 0; i < items_.size(); i++) {
        sum += std::max(0.0, weights[items_[i]]);
        cumulative_[i] = sum;
    }
    if (!(sum > 0))  // all weights zero: sample uniformly
        for (size_t i = 0; i < items_.size(); i++) cumulative_[i] = (double)(i + 1);
}

void WeightedSampler::draw(RNG& rng, int k, std::vector<int>& out) const {
    const int n = (int)items_.size();
    CV_DbgAssert(k <= n);
    const size_t start = out.size();
    const double total = n ? cumulative_.back() : 0;
    int attempts = 0;
    while ((int)(out.size() - start) < k) {
        int pos;
        if (attempts++ < 20 * k + 20) {
            const double u = rng.uniform(0.0, total);
            pos = (int)(std::upper_bound(cumulative_.begin(), cumulative_.end(), u) - cumulative_.begin());
            pos = std::min(pos, n - 1);
        } else {
            // A few items hold nearly all the weight: fill the rest uniformly.
            pos = rng.uniform(0, n);
        }
        const int item = items_[pos];
        if (std::find(out.begin() + start, out.end(), item) == out.end()) out.push_back(item);
    }
}

}  // namespace detail
}  // namespace beem
}  // namespace cv
