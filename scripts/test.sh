#!/usr/bin/env bash
# Configures and builds everything (warnings in project code are errors), then runs CTest:
# opencv_test_beem (and its scoring and estimator tests again with AVX2 disabled), a short
# validation run of opencv_perf_beem, the samples on aloe and the install-and-consume test. No tests
# found (no OpenCV source for ts) is a failure.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BEEM_BUILD_DIR:-build}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DBEEM_WARNINGS_AS_ERRORS=ON
cmake --build "$build"
ctest --test-dir "$build" --output-on-failure --no-tests=error
