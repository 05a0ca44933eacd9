#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine for Unbolt: installs the Debian packages that are missing,
# configures and builds, then runs the main job on a bundled example (`demo`) or the whole test
# suite (`test`). Run as root or as a user with sudo.
#
#   bash scripts/bootstrap.sh demo    # build, then generate and process the bundled example
#   bash scripts/bootstrap.sh test    # build, then run every test (GUI tests under xvfb-run)
#   bash scripts/bootstrap.sh build   # build only
set -euo pipefail

mode=${1:-build}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${UNBOLT_BUILD_DIR:-$root/build}

packages=(
  build-essential cmake ninja-build ccache pkg-config git
  qt6-base-dev libqt6opengl6-dev qt6-svg-dev qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools
  libqt6sql6-sqlite libgl-dev libegl-dev libglx-dev libgl1-mesa-dri
  libassimp-dev libeigen3-dev libcgal-dev libgmp-dev libmpfr-dev libboost-dev libsqlite3-dev sqlite3
  libgtest-dev xvfb xauth clang-format poppler-utils
  # STEP, IGES and BREP import (UNBOLT_OCCT): Open CASCADE and the libraries its CMake targets name
  libocct-data-exchange-dev libocct-modeling-algorithms-dev libocct-visualization-dev libocct-ocaf-dev
  libtbb-dev libfreetype-dev libfreeimage-dev
  # volumetric repair of open LDraw parts (UNBOLT_OPENVDB)
  libopenvdb-dev
  # the web manual: three.js from npm bundled at build time, its test in headless Chromium
  nodejs npm chromium
)

# A command that stands for a package where another source (NodeSource's nodejs brings its own
# npm) already provides it: installing Debian's would conflict.
declare -A provided_by=([nodejs]=node [npm]=npm [chromium]=chromium)

install_missing_packages() {
  local missing=()
  for package in "${packages[@]}"; do
    [ -n "${provided_by[$package]:-}" ] && command -v "${provided_by[$package]}" >/dev/null && continue
    dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "bootstrap: installing ${missing[*]}"
  local sudo=()
  [ "$(id -u)" -ne 0 ] && sudo=(sudo)
  "${sudo[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
}

# The pinned JavaScript packages of resources/web/package-lock.json, once per lock file. Without
# them (no registry in reach) everything but the web manual still builds.
install_web_packages() {
  local web="$root/resources/web"
  local stamp="$web/node_modules/.unbolt-installed-lock"
  cmp -s "$web/package-lock.json" "$stamp" 2>/dev/null && return 0
  if (cd "$web" && npm ci --no-audit --no-fund); then
    cp "$web/package-lock.json" "$stamp"
  else
    echo "bootstrap: npm ci failed in $web: building without the web manual" >&2
  fi
}

configure_and_build() {
  local launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_CUDA_COMPILER_LAUNCHER=ccache)
  cmake -G Ninja -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DUNBOLT_CUDA="${UNBOLT_CUDA:-AUTO}" "${launcher[@]}"
  cmake --build "$build" -j2
}

check_format() {
  local files
  mapfile -t files < <(cd "$root" && git ls-files '*.cpp' '*.h' '*.cu' '*.cuh' 2>/dev/null || true)
  [ ${#files[@]} -eq 0 ] && return 0
  (cd "$root" && clang-format --dry-run --Werror "${files[@]}")
  echo "bootstrap: clang-format check passed (${#files[@]} files)"
}

run_demo() {
  local out="$build/demo" cli="$build/app/unbolt-cli"
  mkdir -p "$out"
  "$cli" generate press -o "$out/press.glb"
  "$cli" info "$out/press.glb"
  "$cli" preprocess "$out/press.glb" -o "$out/press.unbolt"
  "$cli" stats "$out/press.unbolt"
  # Exit status 3: some parts stay stuck (the press's rack and pinion interlock); the sequence
  # of everything else is planned and saved all the same.
  "$cli" plan "$out/press.unbolt" --save || [ $? -eq 3 ]
  # The manual's pictures need OpenGL: without a display, draw them on a virtual one.
  local display=()
  [ -z "${DISPLAY:-}" ] && display=(xvfb-run -a -s "-screen 0 1920x1080x24")
  "${display[@]}" "$cli" export "$out/press.unbolt" --manual-title "Press" --pdf "$out/press-manual.pdf" \
    --gltf "$out/press-animated.glb" --html "$out/press-web-manual"
  echo "bootstrap: the bundled example, its project and its manual ($out/press-manual.pdf, and to open in a" \
    "browser $out/press-web-manual/index.html) are in $out"
}

run_tests() {
  check_format
  # GUI tests need a display: run the whole suite under a virtual X server with Mesa.
  xvfb-run -a -s "-screen 0 1920x1080x24" ctest --test-dir "$build" --output-on-failure -j2 --timeout 900
}

install_missing_packages
install_web_packages
configure_and_build
case "$mode" in
  demo) run_demo ;;
  test) run_tests ;;
  build) ;;
  *) echo "usage: $0 demo|test|build" >&2; exit 2 ;;
esac
