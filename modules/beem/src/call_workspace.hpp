// This file is part of the beem module. See README.md at the top of the repository.
#ifndef OPENCV_BEEM_CALL_WORKSPACE_HPP
#define OPENCV_BEEM_CALL_WORKSPACE_HPP

#include <vector>

#include "two_sift_points.hpp"

namespace cv {
namespace beem {
namespace detail {

/** The largest buffers of one call of findFundamentalMatBEEM, kept from call to call on each thread
    (callWorkspace()): C with the four points of each correspondence, and the scorer's
    single-precision copy of them (SupportScorer's storage), 156 bytes a correspondence.

    Why: glibc returns the top of its heap to the system once a call has freed more than its trim
    threshold (128 KB unless the process freed a larger mapped block before), so a process that
    calls the estimator again and again touches fresh pages in every call, and each first touch
    is a page fault. At |C| = 8261 (N = 10000, 70% inliers) a call took 397 faults, at |C| = 2494
    87; with the trimming turned off (mallopt, measured only) the calls took 30% less time (3.95 ->
    2.75 ms and 1.27 -> 0.84 ms). With these two buffers kept, 29 and 7 faults are left. A process
    that frees large images between calls (a detection pipeline) raises glibc's thresholds and
    mostly does not see those faults anyway. The memory stays with the thread until it ends. */
struct CallWorkspace {
    std::vector<SiftCorrespondence> correspondences;
    std::vector<float> scorerStorage;
};

/** This thread's workspace. */
CallWorkspace& callWorkspace();

}  // namespace detail
}  // namespace beem
}  // namespace cv

#endif  // OPENCV_BEEM_CALL_WORKSPACE_HPP
