#!/usr/bin/env bash
# Installs the Debian 12 packages Simple Fluids builds and tests with.
# Idempotent: when every package is already installed it does nothing (and needs no root).
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake pkg-config git
  # a cache of compiled objects: a second build of the same sources compiles only what differs
  ccache
  # the scene fuzzer (tests/fuzz, fuzz.scenes): clang++ and its libFuzzer runtime (in Debian 12's
  # libclang-rt-14-dev, which libclang-rt-dev names); the rest of the course builds with g++
  clang libclang-rt-dev
  # libraries (headers + shared objects)
  libeigen3-dev libepoxy-dev libegl-dev libgl-dev libglfw3-dev libimgui-dev libstb-dev
  libcli11-dev libtomlplusplus-dev libgtest-dev
  # software OpenGL 4.5 (Mesa llvmpipe) through EGL, and a virtual display for the window tests
  libgl1-mesa-dri libegl-mesa0 libegl1 xvfb xauth
  # the book
  pandoc
  # the book's plots (book/plots/*.gp, drawn from the benchmarks' CSVs into SVG)
  gnuplot-nox
  # the book's browser test (headless Chromium: links, images, console errors, MathML)
  chromium
  # tools/mutants (Python 3.11's tomllib reads its catalogues), the book's diagrams and browser check
  python3
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "setup: installing ${missing[*]}" >&2
sudo=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "setup: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
  sudo="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -q
$sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
