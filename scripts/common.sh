# Shared by run.sh and test.sh: where we are, which preset, and the build.
set -euo pipefail
LEME_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
LEME_PRESET=${LEME_PRESET:-release}
LEME_BUILD_DIR="$LEME_ROOT/build/$LEME_PRESET"
export CCACHE_DIR=${CCACHE_DIR:-$LEME_ROOT/build/.ccache}

leme_build() {
  "$LEME_ROOT/scripts/deps.sh"
  # The tsan preset's tests load a ThreadSanitizer libQt6Core (scripts/tsan-qt.sh, built once).
  if [[ "$LEME_PRESET" == tsan ]]; then "$LEME_ROOT/scripts/tsan-qt.sh"; fi
  cd "$LEME_ROOT"
  if [[ ! -f "$LEME_BUILD_DIR/build.ninja" ]]; then
    cmake --preset "$LEME_PRESET"
  fi
  cmake --build --preset "$LEME_PRESET" "$@"
}
