// This file is part of the beem module. See README.md at the top of the repository.
#ifndef OPENCV_BEEM_PRECOMP_HPP
#define OPENCV_BEEM_PRECOMP_HPP

#include <algorithm>
#include <cmath>
#include <opencv2/beem.hpp>
#include <opencv2/core/utility.hpp>
#include <vector>

#endif  // OPENCV_BEEM_PRECOMP_HPP
