// This file is part of the beem module. See README.md at the top of the repository.
#ifndef OPENCV_BEEM_WEIGHTED_SAMPLER_HPP
#define OPENCV_BEEM_WEIGHTED_SAMPLER_HPP

#include <opencv2/core.hpp>
#include <vector>

namespace cv {
namespace beem {
namespace detail {

/** Draws members of a set with probability proportional to their weights (P_in), without
    replacement within one sample: successive weighted draws, a repeated item drawn again. A draw
    costs one 32-bit random number, integer arithmetic and no unpredictable branch (Walker's alias
    method, Vose's construction, and a mark per item for the repeats), where a binary search in the
    cumulative weights and a search of the sample cost several mispredicted branches. The sampler
    is rebuilt only when S_best changes, and draws in every iteration. */
class WeightedSampler {
public:
    /** @param items the set; @param weights the weight of every correspondence, indexed by item */
    void reset(const std::vector<int>& items, const std::vector<double>& weights);
    int size() const { return (int)items_.size(); }
    /** Appends k distinct items to @p out (k <= size()). Items already in @p out before the call
        may be drawn again. */
    void draw(RNG& rng, int k, std::vector<int>& out);

private:
    std::vector<int> items_;
    std::vector<uint64> threshold_;  // position i is kept when the 32-bit fraction of the draw is below
    std::vector<int> alias_;         // this, and replaced by alias_[i] otherwise
    std::vector<unsigned> mark_;     // mark_[position] == epoch_: drawn in the current call
    unsigned epoch_ = 0;
    std::vector<double> scaled_;  // reset's work: the scaled weights, and Vose's two stacks
    std::vector<int> small_, large_;
};

}  // namespace detail
}  // namespace beem
}  // namespace cv

#endif  // OPENCV_BEEM_WEIGHTED_SAMPLER_HPP
