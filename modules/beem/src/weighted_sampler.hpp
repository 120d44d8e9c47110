// This file is part of the beem module. See README.md at the top of the repository.
#ifndef OPENCV_BEEM_WEIGHTED_SAMPLER_HPP
#define OPENCV_BEEM_WEIGHTED_SAMPLER_HPP

#include <opencv2/core.hpp>
#include <vector>

namespace cv {
namespace beem {
namespace detail {

/** Draws members of a set with probability proportional to their weights (P_in), without
    replacement within one sample, by binary search in the cumulative weights. */
class WeightedSampler {
public:
    /** @param items the set; @param weights the weight of every correspondence, indexed by item */
    void reset(const std::vector<int>& items, const std::vector<double>& weights);
    int size() const { return (int)items_.size(); }
    /** Appends k distinct items to @p out (k <= size()). */
    void draw(RNG& rng, int k, std::vector<int>& out) const;

private:
    std::vector<int> items_;
    std::vector<double> cumulative_;
};

}  // namespace detail
}  // namespace beem
}  // namespace cv

#endif  // OPENCV_BEEM_WEIGHTED_SAMPLER_HPP
