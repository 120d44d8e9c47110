#!/usr/bin/env bash
# The main job: set up (idempotent), build, and fit F to the aloe pair with BEEM.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
build=${BEEM_BUILD_DIR:-build}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" --target beem_fit
"$build/beem_fit" "$@"
