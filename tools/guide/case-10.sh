#!/bin/sh
# The curves of docs/guide/10-thermal.md (thesis scenario 10, 6.12): the heated bar's thermistors
# and target node over the first 6000 s (thesis Fig 6.57), the heater's first switching at 1 Hz
# (Fig 6.56's window) and the tank over three orbits with the change of emissivity (Fig 6.59),
# from runs of the thesis's sequence (scenarios/thermal/thesis-whole.journal); and the workbench
# at 1090 s of it, with the scenario's workbench.ini (an own config home, so no user layout of
# the scenario hides it).
#   tools/guide/case-10.sh [LEME_CLI [LEME]]   (defaults: build/release/app/leme-cli, .../gui/leme)
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
cli=${1:-$root/build/release/app/leme-cli}
gui=${2:-$root/build/release/app/gui/leme}
plot="/usr/bin/python3 $root/tools/guide/plot_csv.py"
case=$root/scenarios/thermal
out=$root/docs/guide/images
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"

"$cli" run "$case" --journal "$case/thesis-whole.journal" --until 17781 \
    --record "$tmp/orbits.csv" --every 10 \
    --fields 'Bar.Thermal_Y_Temperature,Tank.Thermal_Y_Temperature'
"$cli" run "$case" --journal "$case/thesis-whole.journal" --until 1200 \
    --record "$tmp/switching.csv" --every 1 --fields 'Bar.Thermal_Y_Temperature'

# Node T.k is element k-1 of Bar.Thermal_Y_Temperature.
$plot "$tmp/orbits.csv" "$out/case-10-bar.png" --to 6000 --ylabel 'temperature (K)' \
    --title 'Fig 6.57: T.25 [24], T.150 [149] and the target T.250 [249]' \
    --columns 'Bar.Thermal_Y_Temperature[24]' --columns 'Bar.Thermal_Y_Temperature[149]' \
    --columns 'Bar.Thermal_Y_Temperature[249]'
$plot "$tmp/switching.csv" "$out/case-10-switching.png" --from 990 --to 1200 \
    --ylabel 'temperature (K)' \
    --title 'Fig 6.56: the bar at 1 Hz from the first switch-on, T.1 [0], T.25 [24], T.150 [149]' \
    --columns 'Bar.Thermal_Y_Temperature[0]' --columns 'Bar.Thermal_Y_Temperature[24]' \
    --columns 'Bar.Thermal_Y_Temperature[149]'
$plot "$tmp/orbits.csv" "$out/case-10-tank.png" --ylabel 'temperature (K)' \
    --title 'Fig 6.59: the tank over three orbits, emissivity 0.7 then 0.6 from 11 860 s' \
    --columns 'Tank.Thermal_Y_Temperature'
echo "wrote $out/case-10-bar.png $out/case-10-switching.png $out/case-10-tank.png"
if [ -x "$gui" ]; then
    mkdir -p "$tmp/config"
    XDG_CONFIG_HOME="$tmp/config" xvfb-run -a -s "-screen 0 1920x1080x24" "$gui" "$case" \
        --journal "$case/thesis-whole.journal" --after 1090 --screenshot "$out/case-10-workbench.png"
    echo "wrote $out/case-10-workbench.png"
fi
