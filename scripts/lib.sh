# Shared by scripts/*: configure and build percept in a build directory.
# Usage: . scripts/lib.sh; percept_configure BUILD_DIR [cmake args...] ; then
# percept_make BUILD_DIR [targets...]; percept_dataset BUILD_DIR FOLDER
# [percept-sim dataset options...]
set -euo pipefail
PERCEPT_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
PERCEPT_JOBS=${PERCEPT_JOBS:-$(nproc)}

percept_configure() {
  local dir=$1; shift
  local launcher=()
  if command -v ccache >/dev/null; then
    launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  fi
  local werror=OFF
  [ -n "${CI:-}" ] && werror=ON   # warnings are errors in CI
  cmake -S "$PERCEPT_ROOT" -B "$dir" -G Ninja "${launcher[@]}" -DPERCEPT_WERROR=$werror "$@" >/dev/null
}

percept_make() {
  local dir=$1; shift
  cmake --build "$dir" --parallel "$PERCEPT_JOBS" ${1:+--target "$@"}
}

# A simulator dataset, (re)made when missing or older than the marker pixel
# counts the team classifier learns "no marker in view" from.
percept_dataset() {
  local bin=$1 out=$2; shift 2
  grep -qs '"marker_px"' "$out/manifest.jsonl" && return
  rm -rf "$out"
  "$bin/sim/tool/percept-sim" dataset --out "$out" "$@"
}
