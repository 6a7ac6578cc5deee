#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole CTest suite (GUI tests under xvfb-run).
# LEME_PRESET=debug|release|asan-ubsan|tsan picks the build (release by default); a sanitizer
# preset's options and suppressions (tests/tsan.supp, tests/lsan.supp) come with its test preset
# in CMakePresets.json, which the ctest line below uses.
source "$(dirname "$0")/common.sh"
leme_build
cd "$LEME_ROOT"
# One X server for the whole suite: GUI tests need a display, the others ignore it.
xvfb-run -a -s "-screen 0 1920x1080x24" ctest --preset "$LEME_PRESET" -j 2 "$@"
