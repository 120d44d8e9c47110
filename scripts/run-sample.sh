#!/usr/bin/env bash
# The main job: set up (idempotent), build, and run the sample beem_two_view on the aloe pair:
# SIFT, cv::beem::ratioMatch, BEEM and USAC_DEFAULT on the same matches; it prints F, the inliers
# and the time of each stage, and writes the picture of BEEM's inliers and epipolar lines to
# <build>/beem_two_view.png. Arguments go to beem_two_view (build/samples/beem_two_view --help);
# without any, it times 20 calls of each estimator (`--runs=20`); `scripts/run-sample.sh --runs=1`
# is the short form that CI runs.
#
#   BEEM_BUILD_DIR  build folder (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
build=${BEEM_BUILD_DIR:-build}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" --target beem_two_view
args=("$@")
[ $# -gt 0 ] || args=(--runs=20)
out_given=0
for a in "$@"; do case $a in --out=*|-out=*) out_given=1 ;; esac; done
[ $out_given -eq 1 ] || args+=("--out=$build/beem_two_view.png")
"$build/samples/beem_two_view" "${args[@]}"
