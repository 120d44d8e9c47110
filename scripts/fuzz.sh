#!/usr/bin/env bash
# Builds the libFuzzer target fuzz_find_fundamental_beem with Debian's clang (ASan and UBSan on; only
# the library and the target, in a build folder of its own) and fuzzes findFundamentalMatBEEM for a
# while, starting from the seed corpus in fuzz/corpus. New inputs go to a scratch folder, not into
# the repository; a crash leaves its input in the build folder (crash-*, timeout-*, oom-*) and
# fails the script.
#
#   scripts/fuzz.sh [SECONDS] [-- libFuzzer options]     (default: 60 s)
#
#   BEEM_FUZZ_BUILD_DIR  build folder (default: build-fuzz)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BEEM_FUZZ_BUILD_DIR:-build-fuzz}
seconds=${1:-60}
[ $# -gt 0 ] && shift
[ "${1:-}" = -- ] && shift
command -v clang++ >/dev/null || { echo "fuzz: clang++ not found; run scripts/setup.sh" >&2; exit 1; }
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DBEEM_SANITIZE=address,undefined -DBEEM_BUILD_FUZZERS=ON -DBEEM_BUILD_TESTS=OFF -DBEEM_BUILD_SAMPLES=OFF
cmake --build "$build" --target fuzz_find_fundamental_beem
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# One input at most 10 s (the target bounds maxIterations) and 2 GiB.
"$build/fuzz/fuzz_find_fundamental_beem" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -artifact_prefix="$build/" -print_final_stats=1 "$@" "$work" fuzz/corpus
