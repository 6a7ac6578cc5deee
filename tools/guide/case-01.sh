#!/bin/sh
# The curves of docs/guide/01-model-verification.md (thesis scenario 1, 6.3): the CSS currents
# while the Sun, the knob and the wings' geometry are steered (Figs 6.9-6.11), and the wing angles
# the BAPTA commands for the Sun along the diagonals and at the year's irradiance extremes
# (Figs 6.12, 6.13), from scenarios/case-studies/01-model-verification/model-verification.journal.
# and the workbench at 9 s of the journal, with the case's workbench.ini (an own config home, so
# no user layout of the scenario hides it).
#   tools/guide/case-01.sh [LEME_CLI [LEME]]   (defaults: build/release/app/leme-cli, .../gui/leme)
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
cli=${1:-$root/build/release/app/leme-cli}
gui=${2:-$root/build/release/app/gui/leme}
plot="/usr/bin/python3 $root/tools/guide/plot_csv.py"
case=$root/scenarios/case-studies/01-model-verification
out=$root/docs/guide/images
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"

"$cli" run "$case" --journal "$case/model-verification.journal" --until 160 \
    --record "$tmp/run.csv" --every 0.5 \
    --fields 'CSSAsbShadow.CSS_Y_Currents,SAG1.SAG_Y_Angle,SAG2.SAG_Y_Angle,SunIrradiance.SunIrr_Y_Irradiance,Monitor.Mon_Y_SunDetError'

# CSSk is element k-1 of CSSAsbShadow.CSS_Y_Currents.
$plot "$tmp/run.csv" "$out/case-01-shadows.png" --to 80 --ylabel 'current (mA)' \
    --title 'Figs 6.9-6.11: CSS1 [0], CSS2 [1], CSS7 [6] as the Sun, knob and wing geometry change' \
    --columns 'CSSAsbShadow.CSS_Y_Currents[0]' --columns 'CSSAsbShadow.CSS_Y_Currents[1]' \
    --columns 'CSSAsbShadow.CSS_Y_Currents[6]'
$plot "$tmp/run.csv" "$out/case-01-bapta.png" --from 80 --ylabel 'wing angle (deg)' --scale 57.29577951308232 \
    --title 'Figs 6.12, 6.13: wing angles commanded from the determined Sun' \
    --columns 'SAG1.SAG_Y_Angle' --columns 'SAG2.SAG_Y_Angle'
$plot "$tmp/run.csv" "$out/case-01-irradiance.png" --from 80 --ylabel 'irradiance (W/m^2)' \
    --title 'Fig 6.13: the Sun at 1405 W/m^2 (December side) and 1310 W/m^2 (June side)' \
    --columns 'SunIrradiance.SunIrr_Y_Irradiance'
echo "wrote $out/case-01-shadows.png $out/case-01-bapta.png $out/case-01-irradiance.png"
if [ -x "$gui" ]; then
    mkdir -p "$tmp/config"
    XDG_CONFIG_HOME="$tmp/config" xvfb-run -a -s "-screen 0 1920x1080x24" "$gui" "$case" \
        --journal "$case/model-verification.journal" --after 9 --with-3d --screenshot "$out/case-01-workbench.png"
    echo "wrote $out/case-01-workbench.png"
fi
