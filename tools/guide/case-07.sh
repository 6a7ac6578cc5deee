#!/bin/sh
# The curves of docs/guide/07-history-tree-wheels.md (thesis scenario 7, 6.9, Table 6.7): the
# history tree of 18 nodes built as a user would, with `leme-cli run --session` and
# `leme-cli branch` from the journals listed in branches.txt, each node's composed history
# exported, and the Sun pointing error of every node drawn beside the thesis's Figs 6.43 and 6.44,
# with the wheel speeds of node 0.2.1.1.1 (the saturated X wheel) and 0.2.1.1.2 (the frozen one).
# The session is left in /tmp/leme/case-07-tree for the workbench (File > Open session...), and
# the workbench is shot playing it back at 90 s, with the case's workbench.ini (an own config home,
# so no user layout of the scenario hides it).
#   tools/guide/case-07.sh [LEME_CLI [LEME]]   (defaults: build/release/app/leme-cli, .../gui/leme)
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
cli=${1:-$root/build/release/app/leme-cli}
gui=${2:-$root/build/release/app/gui/leme}
plot="/usr/bin/python3 $root/tools/guide/plot_csv.py"
case=$root/scenarios/case-studies/07-history-tree-wheels
out=$root/docs/guide/images
session=/tmp/leme/case-07-tree
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out" /tmp/leme
rm -rf "$session"

fields='Monitor.Mon_Y_SunPointingError,Monitor.Mon_Y_SunDetError,Controller.Ctrl_Y_Torque_B,SCDynamics.SCDyn_Y_AngularMomentum_J,SCDynamics.SCDyn_Y_RotationalEnergy,SunDet.SunDet_Y_Valid,CSSAsbShadow.CSS_Y_Currents,Albedo.Albedo_Y_SensorIrradiance'
grep -v '^#' "$case/branches.txt" | while read -r node parent at journal; do
    if [ "$parent" = - ]; then
        "$cli" run "$case" --journal "$case/$journal" --until 300 --session "$session" \
            --session-fields "$fields" --title "$node"
    else
        "$cli" branch "$session" --from "$parent" --at "$at" --journal "$case/$journal" --title "$node"
    fi
done
"$cli" tree "$session"

# One CSV per node (its composed history), then the pointing errors side by side, one column a node.
nodes=$(grep -v '^#' "$case/branches.txt" | awk '{print $1}')
for node in $nodes; do
    "$cli" export "$session" --node "$node" --csv "$tmp/$node.csv" \
        --fields 'Monitor.Mon_Y_SunPointingError,RW.RW_Y_Speed,SCDynamics.SCDyn_Y_Rate_B'
done
join_errors() {  # join_errors OUT NODE...: time, then each node's pointing error named by the node
    target=$1
    shift
    cut -d, -f1 "$tmp/0.csv" > "$target"
    for node in "$@"; do
        { echo "node $node"; tail -n +2 "$tmp/$node.csv" | cut -d, -f2; } | paste -d, "$target" - > "$tmp/joined"
        mv "$tmp/joined" "$target"
    done
}
join_errors "$tmp/first.csv" 0 0.1 0.1.1 0.1.2 0.1.2.1 0.1.2.2 0.2 0.2.1 0.2.1.1
join_errors "$tmp/second.csv" 0.2.1.1.1 0.2.1.1.2 0.2.2 0.2.3 0.2.4 0.2.4.1 0.2.4.2 0.2.4.2.1 0.2.4.3

deg=57.29577951308232
rpm=9.549296585513721
$plot "$tmp/first.csv" "$out/case-07-first-half.png" --scale $deg --ylabel 'Sun pointing error (deg)' \
    --title 'Fig 6.43: nodes 0 to 0.2.1.1 (orientation, residual rates, gains)' \
    --columns 'node 0' --columns 'node 0.1' --columns 'node 0.1.1' --columns 'node 0.1.2' \
    --columns 'node 0.1.2.1' --columns 'node 0.1.2.2' --columns 'node 0.2' --columns 'node 0.2.1' \
    --columns 'node 0.2.1.1'
$plot "$tmp/second.csv" "$out/case-07-second-half.png" --scale $deg --ylabel 'Sun pointing error (deg)' \
    --title 'Fig 6.44: nodes 0.2.1.1.1 to 0.2.4.3 (wheels, eclipse, albedo, noise, CSS swaps)' \
    --columns 'node 0.2.1.1.1' --columns 'node 0.2.1.1.2' --columns 'node 0.2.2' --columns 'node 0.2.3' \
    --columns 'node 0.2.4' --columns 'node 0.2.4.1' --columns 'node 0.2.4.2' --columns 'node 0.2.4.2.1' \
    --columns 'node 0.2.4.3'
$plot "$tmp/0.2.1.1.1.csv" "$out/case-07-saturated-wheel.png" --scale $rpm --ylabel 'wheel speed (rpm)' \
    --title 'Node 0.2.1.1.1: RWx set to -5000 rpm and driven on to its -6000 rpm limit at 30 s' \
    --columns 'RW.RW_Y_Speed'
$plot "$tmp/0.2.1.1.2.csv" "$out/case-07-frozen-wheel.png" --ylabel 'body rate (rad/s)' \
    --title 'Node 0.2.1.1.2: RWx frozen at 30 s, the body left spinning about X' \
    --columns 'SCDynamics.SCDyn_Y_Rate_B'
echo "wrote $out/case-07-first-half.png $out/case-07-second-half.png $out/case-07-saturated-wheel.png $out/case-07-frozen-wheel.png"
if [ -x "$gui" ]; then
    mkdir -p "$tmp/config"
    XDG_CONFIG_HOME="$tmp/config" xvfb-run -a -s "-screen 0 1920x1080x24" "$gui" "$session" \
        --after 90 --screenshot "$out/case-07-workbench.png"
    echo "wrote $out/case-07-workbench.png"
fi
