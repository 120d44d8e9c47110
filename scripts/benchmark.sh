#!/usr/bin/env bash
# Regenerates the benchmark report: builds samples/beem_benchmark and runs it on the synthetic grid
# of issue #5 (N x inlier rate x degenerate share, BEEM against USAC and RANSAC), writing
# modules/beem/doc/benchmark.md and modules/beem/doc/benchmark.png. Options go to beem_benchmark as
# --key=value, e.g.
#
#   scripts/benchmark.sh --runs=5 --easy-runs=0
#   scripts/benchmark.sh --runs=3 --sizes=300,3000 --rates=0.1,0.4 --shares=0.7 --methods=BEEM,USAC_DEFAULT
#   scripts/benchmark.sh --rates=0.7 --methods=BEEM,USAC_DEFAULT,USAC_PROSAC --real=false --profile-sizes= --out-md=/tmp/b.md --out-png=/tmp/b.png
#   scripts/benchmark.sh --out-md=/tmp/b.md --out-png=/tmp/b.png --out-csv=/tmp/b.csv
#
# (build/samples/beem_benchmark --help lists them all). Every method runs on one thread
# (cv::setNumThreads(1)); the machine should otherwise be idle for times that mean something, but
# the BEEM / USAC_DEFAULT ratio is measured in one process, runs interleaved, so it survives load.
#
#   BEEM_BUILD_DIR  build folder (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BEEM_BUILD_DIR:-build}
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
fi
# Two jobs at most: the benchmark machine has two cores, and a build in the way skews the times.
cmake --build "$build" --target beem_benchmark --parallel 2
mkdir -p modules/beem/doc
# The report quotes this script's command line, which is what regenerates it.
"$build/samples/beem_benchmark" --command="scripts/benchmark.sh${*:+ $*}" "$@"
