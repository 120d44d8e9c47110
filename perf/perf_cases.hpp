// This file is part of the beem module. See README.md at the top of the repository.
#ifndef OPENCV_BEEM_PERF_CASES_HPP
#define OPENCV_BEEM_PERF_CASES_HPP

#include <map>
#include <opencv2/beem.hpp>
#include <tuple>

#include "beem_eval/evaluation.hpp"
#include "beem_eval/synthetic_scene.hpp"

namespace opencv_test {

/** The synthetic scene of a perf test: N putative correspondences at the given inlier rate, the
    degenerate share of the inliers on a dominant plane (a general scene when the share is 0).

    Cached: a perf run instantiates the same scene for several methods, and generating a 10000-point
    scene costs more than some of the calls being timed; the generation is never inside TEST_CYCLE. */
inline const cv::beem::TwoViewCase& perfScene(int n, double inlierRate, double degenerateShare) {
    static std::map<std::tuple<int, double, double>, cv::beem::TwoViewCase> cache;
    const auto key = std::make_tuple(n, inlierRate, degenerateShare);
    auto it = cache.find(key);
    if (it == cache.end()) {
        cv::beem::SyntheticSceneParams p;
        p.numCorrespondences = n;
        p.inlierRate = inlierRate;
        p.degenerateShare = degenerateShare;
        p.kind = degenerateShare > 0 ? cv::beem::SCENE_DOMINANT_PLANE : cv::beem::SCENE_GENERAL;
        p.seed = 1;  // one fixed scene per cell, so that runs before and after a change compare
        it = cache.emplace(key, cv::beem::makeSyntheticScene(p)).first;
    }
    return it->second;
}

/** What every estimator is given for perfScene(n, ...): its correspondences with ratio <= 0.8. */
inline const cv::beem::TwoViewCase& perfCase(int n, double inlierRate, double degenerateShare) {
    static std::map<std::tuple<int, double, double>, cv::beem::TwoViewCase> cache;
    const auto key = std::make_tuple(n, inlierRate, degenerateShare);
    auto it = cache.find(key);
    if (it == cache.end())
        it = cache.emplace(key, cv::beem::usableSubset(perfScene(n, inlierRate, degenerateShare), 0.8)).first;
    return it->second;
}

}  // namespace opencv_test

#endif  // OPENCV_BEEM_PERF_CASES_HPP
