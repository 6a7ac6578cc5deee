#!/bin/sh
# The curves of docs/guide/05-steady-state.md (thesis scenario 5, 6.7): the Sun pointing error
# under the albedo vector (thesis Fig 6.38), the perturbation torques (Fig 6.39) and the Sun
# sensor failures (Fig 6.40), from scenarios/case-studies/05-steady-state/steady-state.journal.
# and the workbench at 500 s of the journal, with the case's workbench.ini (an own config home, so
# no user layout of the scenario hides it).
#   tools/guide/case-05.sh [LEME_CLI [LEME]]   (defaults: build/release/app/leme-cli, .../gui/leme)
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
cli=${1:-$root/build/release/app/leme-cli}
gui=${2:-$root/build/release/app/gui/leme}
plot="/usr/bin/python3 $root/tools/guide/plot_csv.py"
case=$root/scenarios/case-studies/05-steady-state
out=$root/docs/guide/images
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"

"$cli" run "$case" --journal "$case/steady-state.journal" --until 2400 \
    --record "$tmp/run.csv" --every 1 \
    --fields 'Monitor.Mon_Y_SunPointingError,Monitor.Mon_Y_SunDetError'

deg=57.29577951308232
$plot "$tmp/run.csv" "$out/case-05-albedo.png" --from 300 --to 1000 --ylabel 'deg' --scale $deg \
    --title 'Fig 6.38: 100 W/m^2 albedo vector at 400, 550, 700 s, removed at 850 s' \
    --columns 'Monitor.Mon_Y_SunPointingError' --columns 'Monitor.Mon_Y_SunDetError'
$plot "$tmp/run.csv" "$out/case-05-torque.png" --from 950 --to 1650 --ylabel 'deg' --scale $deg \
    --title 'Fig 6.39: 1 N m at 1000 s, 1.9 N m at 1200 s (about -Y at 1350 s), none at 1500 s' \
    --columns 'Monitor.Mon_Y_SunPointingError'
$plot "$tmp/run.csv" "$out/case-05-failures.png" --from 1650 --ylabel 'deg' --scale $deg \
    --title 'Fig 6.40: CSS1 fails at 1700 s, CSS2 at 1900 s, both back at 2100 s' \
    --columns 'Monitor.Mon_Y_SunPointingError'
echo "wrote $out/case-05-albedo.png $out/case-05-torque.png $out/case-05-failures.png"
if [ -x "$gui" ]; then
    mkdir -p "$tmp/config"
    XDG_CONFIG_HOME="$tmp/config" xvfb-run -a -s "-screen 0 1920x1080x24" "$gui" "$case" \
        --journal "$case/steady-state.journal" --after 500 --with-3d --screenshot "$out/case-05-workbench.png"
    echo "wrote $out/case-05-workbench.png"
fi
