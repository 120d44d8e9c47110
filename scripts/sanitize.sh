#!/usr/bin/env bash
# Builds everything under AddressSanitizer and UndefinedBehaviorSanitizer, in a build folder of its
# own, and runs the whole test suite there (the same CTest tests as scripts/test.sh). Any sanitizer
# finding ends the test program, so it fails CTest. The compiler is the default one (GCC), as in
# scripts/test.sh: the tests' tolerances are those of its arithmetic (built with clang, two tests
# of the solvers and the synthetic scenes fail on rounding, without a sanitizer finding).
#
#   BEEM_SANITIZE_BUILD_DIR  build folder (default: build-sanitize)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BEEM_SANITIZE_BUILD_DIR:-build-sanitize}
# RelWithDebInfo: optimised as the release build is (the tests' run time), with line numbers in the
# sanitizers' reports.
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBEEM_SANITIZE=address,undefined \
  -DBEEM_BUILD_SAMPLES=OFF
cmake --build "$build"
# OpenCV's own libraries are not instrumented; leaks are still looked for in all of the process.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# All but the install test: its consumer is a plain program that loads the instrumented library, which
# ASan refuses (its runtime must come first); scripts/test.sh runs that test on the plain build.
ctest --test-dir "$build" --output-on-failure -E '^beem_install_consumer$'
