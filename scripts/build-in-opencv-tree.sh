#!/usr/bin/env bash
# Builds the beem module inside an OpenCV 4.6 source build, the way opencv_contrib modules are
# built (-DOPENCV_EXTRA_MODULES_PATH=<repo>/modules), and only the targets opencv_test_beem,
# opencv_perf_beem and the module's samples (BUILD_EXAMPLES; plus the OpenCV modules they need).
# --python also builds OpenCV's cv2 with the beem module and runs its Python test. Idempotent: a
# second run reconfigures and rebuilds incrementally in the same build folder.
#
#   scripts/build-in-opencv-tree.sh [--opencv-source DIR] [--build-dir DIR] [--jobs N] [--run]
#                                   [--python] [-- ARGS for opencv_test_beem]
#
#   BEEM_CACHE_DIR  default root of the source and the build folder (default: ~/.cache/beem)
#   BEEM_DATA_DIR   test data for --run (default: $BEEM_CACHE_DIR/data)
#
# On a shared machine, run it as `nice -n 19 scripts/build-in-opencv-tree.sh --jobs 2`.
set -euo pipefail

cache_dir=${BEEM_CACHE_DIR:-$HOME/.cache/beem}
repo_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
opencv_source=$cache_dir/opencv-source
build_dir=$cache_dir/opencv-intree-build
jobs=$(nproc)
run_tests=0
python=0
test_args=()

usage() { sed -n '2,14s/^# \{0,1\}//p' "${BASH_SOURCE[0]}"; }
die() { printf 'build-in-opencv-tree: %s\n' "$*" >&2; exit 1; }
log() { printf '[in-tree] %s\n' "$*"; }

while [ $# -gt 0 ]; do
  case "$1" in
    --opencv-source) [ $# -ge 2 ] || die "$1 needs a folder"; opencv_source=$2; shift 2 ;;
    --build-dir) [ $# -ge 2 ] || die "$1 needs a folder"; build_dir=$2; shift 2 ;;
    --jobs) [[ $# -ge 2 && $2 =~ ^[1-9][0-9]*$ ]] || die "$1 needs a positive number"; jobs=$2; shift 2 ;;
    --run) run_tests=1; shift ;;
    --python) python=1; shift ;;
    -h|--help) usage; exit 0 ;;
    --) shift; test_args=("$@"); break ;;
    *) usage >&2; die "unknown option: $1" ;;
  esac
done

if [ ! -f "$opencv_source/CMakeLists.txt" ] || [ ! -f "$opencv_source/modules/ts/src/ts.cpp" ]; then
  die "no OpenCV source tree in '$opencv_source'.
Run 'sudo scripts/setup.sh' (it unpacks Debian's OpenCV 4.6 source into ~/.cache/beem/opencv-source),
or pass --opencv-source <unpacked opencv-4.6.x>."
fi
opencv_source=$(cd "$opencv_source" && pwd)
command -v cmake >/dev/null || die "cmake not found; run 'sudo scripts/setup.sh'"
command -v ninja >/dev/null || die "ninja not found; run 'sudo scripts/setup.sh'"

mkdir -p "$build_dir"
build_dir=$(cd "$build_dir" && pwd)
if [ -f "$build_dir/CMakeCache.txt" ]; then
  gen=$(sed -n 's/^CMAKE_GENERATOR:INTERNAL=//p' "$build_dir/CMakeCache.txt")
  src=$(sed -n 's/^CMAKE_HOME_DIRECTORY:INTERNAL=//p' "$build_dir/CMakeCache.txt")
  [ "$gen" = Ninja ] || die "'$build_dir' was configured with generator '$gen'; remove it or pick another --build-dir"
  [ "$src" = "$opencv_source" ] || die "'$build_dir' belongs to the source '$src'; remove it or pick another --build-dir"
fi

# Only the modules that ts and beem (and its samples) need. The dfsg source has no 3rdparty/ folder, so everything
# OpenCV would otherwise build or download from there is off; image codecs come from the system.
modules=core,imgproc,imgcodecs,videoio,highgui,flann,features2d,calib3d,ts,beem
cmake_args=(
  -G Ninja
  -DCMAKE_BUILD_TYPE=Release
  -DOPENCV_EXTRA_MODULES_PATH="$repo_dir/modules"
  -DBUILD_TESTS=ON -DBUILD_PERF_TESTS=ON
  -DOPENCV_BUILD_TEST_MODULES_LIST=beem -DOPENCV_BUILD_PERF_TEST_MODULES_LIST=beem
  -DWITH_EIGEN=ON
  -DWITH_IPP=OFF -DWITH_ITT=OFF -DBUILD_ITT=OFF -DWITH_OPENCL=OFF -DWITH_ADE=OFF
  -DWITH_OPENJPEG=OFF -DWITH_JASPER=OFF -DWITH_PROTOBUF=OFF -DWITH_QUIRC=OFF
  -DWITH_OPENEXR=OFF -DWITH_WEBP=OFF -DWITH_TIFF=OFF
  -DBUILD_ZLIB=OFF -DBUILD_PNG=OFF -DBUILD_JPEG=OFF
  -DWITH_GTK=OFF -DWITH_FFMPEG=OFF -DWITH_GSTREAMER=OFF -DWITH_V4L=OFF -DWITH_1394=OFF
  -DBUILD_opencv_python2=OFF -DBUILD_JAVA=OFF -DBUILD_opencv_apps=OFF
  -DBUILD_EXAMPLES=ON -DBUILD_DOCS=OFF
)
targets=(opencv_test_beem opencv_perf_beem opencv_samples_beem)
if [ $python -eq 1 ]; then
  # Debian's Python 3 and numpy (python3-dev, python3-numpy), not whichever python3 is first on PATH.
  py=/usr/bin/python3
  [ -x $py ] && $py -c 'import numpy' 2>/dev/null ||
    die "--python needs Debian's python3-dev and python3-numpy; run 'sudo scripts/setup.sh'"
  modules=$modules,python3,python_tests
  cmake_args+=(-DBUILD_opencv_python3=ON -DPYTHON3_EXECUTABLE=$py -DPYTHON_DEFAULT_EXECUTABLE=$py
               -DOPENCV_PYTHON3_VERSION=3)
  targets+=(opencv_python3)
else
  cmake_args+=(-DBUILD_opencv_python3=OFF)
fi
cmake_args+=(-DBUILD_LIST=$modules)

log "configuring OpenCV $(sed -n 's/^#define CV_VERSION_\(MAJOR\|MINOR\|REVISION\) *\([0-9]*\).*/\2/p' \
  "$opencv_source/modules/core/include/opencv2/core/version.hpp" | paste -sd.) in $build_dir"
cmake -S "$opencv_source" -B "$build_dir" "${cmake_args[@]}" > "$build_dir/beem-configure.log" 2>&1 ||
  { tail -n 40 "$build_dir/beem-configure.log" >&2; die "configure failed; see $build_dir/beem-configure.log"; }
grep -q '^HAVE_opencv_beem:INTERNAL=ON' "$build_dir/CMakeCache.txt" ||
  { grep -n -i 'beem\|eigen' "$build_dir/beem-configure.log" >&2 || true
    die "OpenCV configured, but the beem module is disabled (is Eigen found? see $build_dir/beem-configure.log)"; }

log "building ${targets[*]} with $jobs jobs"
start=$SECONDS
cmake --build "$build_dir" --target "${targets[@]}" -- -j "$jobs"
log "build finished in $((SECONDS - start)) s"

test_bin=$build_dir/bin/opencv_test_beem
perf_bin=$build_dir/bin/opencv_perf_beem
[ -x "$test_bin" ] && [ -x "$perf_bin" ] || die "the build did not produce $test_bin and $perf_bin"

status=0
export BEEM_DATA_DIR=${BEEM_DATA_DIR:-$cache_dir/data}
if [ $run_tests -eq 1 ]; then
  [ -d "$BEEM_DATA_DIR" ] || log "warning: BEEM_DATA_DIR '$BEEM_DATA_DIR' does not exist; data tests may fail or skip"
  log "running opencv_test_beem (BEEM_DATA_DIR=$BEEM_DATA_DIR)"
  "$test_bin" "${test_args[@]}" || status=$?
fi

if [ $python -eq 1 ]; then
  # OpenCV's own runner (modules/python/test/test.py), which finds the module's tests in
  # modules/beem/misc/python/test through opencv_python_tests.cfg of the build folder.
  if [ -f "$build_dir/python_loader/cv2/__init__.py" ]; then pypath=$build_dir/python_loader
  else pypath=$build_dir/lib/python3; fi
  log "running the Python test test_beem.py (PYTHONPATH=$pypath, BEEM_DATA_DIR=$BEEM_DATA_DIR)"
  (cd "$build_dir" && PYTHONPATH=$pypath LD_LIBRARY_PATH=$build_dir/lib OPENCV_PYTEST_FILTER=test_beem \
     $py "$opencv_source/modules/python/test/test.py" --repo "$opencv_source" -v) || status=1
fi

log "binaries:"
log "  $test_bin"
log "  $perf_bin"
log "  $build_dir/bin/example_beem_* (the samples)"
[ $python -eq 1 ] && log "  cv2 in $pypath (PYTHONPATH)"
log "  libraries in $build_dir/lib (opencv_beem: $(ls "$build_dir"/lib/libopencv_beem.so 2>/dev/null || echo '?'))"
exit $status
