#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole CTest suite (GUI tests under xvfb-run).
# LEME_PRESET=debug|release|asan-ubsan picks the build (release by default).
source "$(dirname "$0")/common.sh"
leme_build
cd "$LEME_ROOT"
# One X server for the whole suite: GUI tests need a display, the others ignore it.
xvfb-run -a -s "-screen 0 1920x1080x24" ctest --preset "$LEME_PRESET" -j 2 "$@"
