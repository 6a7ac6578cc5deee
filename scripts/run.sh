#!/usr/bin/env bash
# Installs what is missing, builds, and opens the Leme workbench on the baseline scenario.
# Without a display (no DISPLAY or WAYLAND_DISPLAY), it runs the baseline headless with leme-cli
# instead and saves a screenshot of the workbench taken under Xvfb. Extra arguments go to leme.
source "$(dirname "$0")/common.sh"
leme_build --target leme leme-cli
cd "$LEME_ROOT"
if [[ -n "${DISPLAY:-}" || -n "${WAYLAND_DISPLAY:-}" ]]; then
  exec "$LEME_BUILD_DIR/app/gui/leme" scenarios/baseline "$@"
fi
echo "leme: no display; running the baseline headless (one simulated minute at 10x real time)"
"$LEME_BUILD_DIR/app/leme-cli" run scenarios/baseline --until 60 --mode accelerated:10 \
  --print-final 'SCDynamics.*_Y_*,Sun.Sun_Y_Position_J,Eclipse.Eclipse_Y_Status,CSSAsbShadow.CSS_Y_Currents,AttDet.AttDet_Y_Mode,Monitor.*_Y_*'
shot="$LEME_BUILD_DIR/leme-baseline.png"
xvfb-run -a -s "-screen 0 1600x1000x24" "$LEME_BUILD_DIR/app/gui/leme" scenarios/baseline \
  --screenshot "$shot" --after 60 "$@"
echo "leme: the workbench after 60 s of the baseline: $shot"
