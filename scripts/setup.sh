#!/usr/bin/env bash
# One-command setup for a fresh Debian 12 machine. Run it as root, or as the user who builds and
# tests (the apt steps then use sudo, and the cache is that user's). Idempotent: a second run finds
# everything in place and downloads nothing.
#
# Installs: the compiler tool chain (and clang with its sanitizer and libFuzzer runtimes), CMake,
# Ninja, OpenCV 4.6, Eigen 3, Doxygen (with bibtex, for the doc target), Python 3's headers and
# numpy (for the in-tree cv2 build); unpacks Debian's OpenCV source (for the ts test/perf harness,
# which Debian does not package, and the in-tree build) and the real sample images of Debian's
# opencv-doc package into the beem cache folder.
#
#   BEEM_CACHE_DIR  where the OpenCV source and the data go (default: ~/.cache/beem)
set -euo pipefail

cache_dir=${BEEM_CACHE_DIR:-$HOME/.cache/beem}
src_dir=$cache_dir/opencv-source
data_dir=$cache_dir/data
packages=(build-essential cmake ninja-build pkg-config libopencv-dev libeigen3-dev
          clang-format xz-utils
          clang libclang-rt-14-dev   # scripts/sanitize.sh, scripts/fuzz.sh: ASan, UBSan, libFuzzer
          python3-dev python3-numpy  # scripts/build-in-opencv-tree.sh --python: OpenCV's cv2
          doxygen texlive-binaries)  # the doc target: Doxygen, and bibtex for its @cite
# The images of the tests (modules/beem/doc/priors.md, "test images")...
data_files=(aloeL.jpg aloeR.jpg aloeGT.png graf1.png graf3.png H1to3p.xml box.png box_in_scene.png)
for i in 01 02 03 04 05 06 07 08 09 11 12 13 14; do data_files+=("left$i.jpg" "right$i.jpg"); done
# ... and those that samples/beem_learn_prior learns the default priors from, disjoint from them
# (modules/beem/doc/priors.md, "training images"; beem::priorTrainingImages()). Not left.jpg / right.jpg: the
# chessboard rig takes every left*.jpg with its right*.jpg.
data_files+=(building.jpg home.jpg fruits.jpg baboon.jpg messi5.jpg board.jpg butterfly.jpg starry_night.jpg
             squirrel_cls.jpg aero1.jpg aero3.jpg leuvenA.jpg leuvenB.jpg basketball1.png basketball2.png
             rubberwhale1.png rubberwhale2.png Blender_Suzanne1.jpg Blender_Suzanne2.jpg)

log() { printf '[setup] %s\n' "$*"; }
as_root() { if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi; }

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done

apt_updated=0
apt_update() {
  if [ $apt_updated -eq 0 ]; then as_root apt-get update -qq; apt_updated=1; fi
}

# A deb-src entry for the same mirrors and suites as the machine's own binary sources, so that
# the OpenCV source matches the installed libopencv-dev exactly.
add_deb_src() {
  local out=/etc/apt/sources.list.d/beem-deb-src.sources
  [ -f "$out" ] && return 0
  if [ -f /etc/apt/sources.list.d/debian.sources ]; then
    sed -E 's/^Types:.*/Types: deb-src/' /etc/apt/sources.list.d/debian.sources | as_root tee "$out" >/dev/null
  elif [ -f /etc/apt/sources.list ]; then
    grep -E '^deb ' /etc/apt/sources.list | sed -E 's/^deb /deb-src /' |
      as_root tee /etc/apt/sources.list.d/beem-deb-src.list >/dev/null
  else
    echo "setup: no apt sources found to derive a deb-src entry from" >&2; exit 1
  fi
  apt_updated=0
}

if [ ${#missing[@]} -gt 0 ]; then
  log "installing: ${missing[*]}"
  apt_update
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  log "packages already installed"
fi

mkdir -p "$cache_dir"
if [ ! -f "$src_dir/modules/ts/src/ts.cpp" ]; then
  add_deb_src
  apt_update
  work=$(mktemp -d)
  log "fetching the OpenCV source package"
  (cd "$work" && apt-get source --download-only -qq opencv)
  orig=$(ls "$work"/opencv_*.orig.tar.xz)
  installed=$(dpkg-query -W -f='${Version}' libopencv-dev | sed -E 's/^[0-9]+://; s/-[^-]*$//')
  case "$orig" in
    *"opencv_${installed}.orig.tar.xz") ;;
    *) echo "setup: source $orig does not match installed libopencv-dev $installed" >&2; exit 1 ;;
  esac
  rm -rf "$src_dir.tmp" && mkdir -p "$src_dir.tmp"
  tar -xJf "$orig" -C "$src_dir.tmp" --strip-components=1
  rm -rf "$src_dir" && mv "$src_dir.tmp" "$src_dir"
  rm -rf "$work"
else
  log "OpenCV source already in $src_dir"
fi

have_all_data=1
for f in "${data_files[@]}"; do [ -f "$data_dir/$f" ] || have_all_data=0; done
if [ $have_all_data -eq 0 ]; then
  apt_update
  work=$(mktemp -d)
  log "fetching opencv-doc for the sample images"
  (cd "$work" && apt-get download -qq opencv-doc)
  dpkg-deb -x "$work"/opencv-doc_*.deb "$work/x"
  mkdir -p "$data_dir"
  for f in "${data_files[@]}"; do
    p=$(find "$work/x/usr/share/doc/opencv-doc/examples/data" -name "$f" -o -name "$f.gz" | head -1)
    [ -n "$p" ] || { echo "setup: $f not found in opencv-doc" >&2; exit 1; }
    case "$p" in *.gz) gunzip -c "$p" >"$data_dir/$f" ;; *) cp "$p" "$data_dir/$f" ;; esac
  done
  rm -rf "$work"
else
  log "sample images already in $data_dir"
fi
log "done: OpenCV source in $src_dir, data in $data_dir"
