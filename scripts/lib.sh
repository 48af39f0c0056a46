# Shared by scripts/*: configure and build percept in a build directory.
# Usage: . scripts/lib.sh; percept_build BUILD_DIR [cmake args...] ; then
# percept_make BUILD_DIR [targets...]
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
