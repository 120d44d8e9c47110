// This file is part of the beem module. See README.md at the top of the repository.
#ifndef OPENCV_BEEM_TEST_PRECOMP_HPP
#define OPENCV_BEEM_TEST_PRECOMP_HPP

#include <opencv2/beem.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/ts.hpp>

#include "beem_eval/evaluation.hpp"
#include "beem_eval/real_scenes.hpp"
#include "beem_eval/synthetic_scene.hpp"

namespace opencv_test {
using namespace cv::beem;
}  // namespace opencv_test

#endif  // OPENCV_BEEM_TEST_PRECOMP_HPP
