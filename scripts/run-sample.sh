#!/usr/bin/env bash
# The main job: set up (idempotent), build, and fit F to the aloe pair with BEEM. Arguments go to
# beem_fit (build/samples/beem_fit --help), e.g. `scripts/run-sample.sh --runs=1` for one timed call.
#
#   BEEM_BUILD_DIR  build folder (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
build=${BEEM_BUILD_DIR:-build}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" --target beem_fit
"$build/samples/beem_fit" "$@"
