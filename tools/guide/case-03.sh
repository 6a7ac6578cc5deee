#!/bin/sh
# The curves of docs/guide/03-recurrent-effects.md (thesis scenario 3, 6.5, Table 6.5): the Sun
# determination error, the wing angle and the CSS currents through the four steps, from
# scenarios/case-studies/03-recurrent-effects/recurrent-effects.journal.
# and the workbench at 12 s of the journal, with the case's workbench.ini (an own config home, so
# no user layout of the scenario hides it).
#   tools/guide/case-03.sh [LEME_CLI [LEME]]   (defaults: build/release/app/leme-cli, .../gui/leme)
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
cli=${1:-$root/build/release/app/leme-cli}
gui=${2:-$root/build/release/app/gui/leme}
plot="/usr/bin/python3 $root/tools/guide/plot_csv.py"
case=$root/scenarios/case-studies/03-recurrent-effects
out=$root/docs/guide/images
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"

"$cli" run "$case" --journal "$case/recurrent-effects.journal" --until 14 \
    --record "$tmp/run.csv" --every 0.1 \
    --fields 'CSSAsbShadow.CSS_Y_Currents,SAG1.SAG_Y_Angle,Monitor.Mon_Y_SunDetError'

$plot "$tmp/run.csv" "$out/case-03-error.png" --ylabel 'deg' --scale 57.29577951308232 \
    --title 'Table 6.5: Sun determination error; (a) 0 s, (b) 5 s, (c) 10 s, (d) 10.2 s' \
    --columns 'Monitor.Mon_Y_SunDetError'
$plot "$tmp/run.csv" "$out/case-03-currents.png" --ylabel 'current (mA)' \
    --title 'Table 6.5: CSS1..CSS8 [0..7]; CSS6 [5] shadowed at (b), CSS5 [4] at (d)' \
    --columns 'CSSAsbShadow.CSS_Y_Currents'
echo "wrote $out/case-03-error.png $out/case-03-currents.png"
if [ -x "$gui" ]; then
    mkdir -p "$tmp/config"
    XDG_CONFIG_HOME="$tmp/config" xvfb-run -a -s "-screen 0 1920x1080x24" "$gui" "$case" \
        --journal "$case/recurrent-effects.journal" --after 12 --with-3d --screenshot "$out/case-03-workbench.png"
    echo "wrote $out/case-03-workbench.png"
fi
