#!/usr/bin/env bash
# Installs what is missing, builds, and opens Leme on the baseline scenario.
# Until the workbench GUI lands, this runs the baseline headless with leme-cli: one simulated
# minute at ten times real time, then the final values of every output.
source "$(dirname "$0")/common.sh"
leme_build --target leme-cli
cd "$LEME_ROOT"
exec "$LEME_BUILD_DIR/app/leme-cli" run scenarios/baseline --until 60 --mode accelerated:10 \
  --print-final '*_Y_*' "$@"
