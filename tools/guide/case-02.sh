#!/bin/sh
# The curves of docs/guide/02-obsw-verification.md (thesis scenario 2, 6.4.3): the FDIR error
# counters (thesis Fig 6.19) and the beta angle and pointing error (Fig 6.20) through the error
# investigation and tests T1-T3, from
# scenarios/case-studies/02-obsw-verification/obsw-verification.journal.
# and the workbench at 1299 s of the journal, with the case's workbench.ini (an own config home, so
# no user layout of the scenario hides it).
#   tools/guide/case-02.sh [LEME_CLI [LEME]]   (defaults: build/release/app/leme-cli, .../gui/leme)
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
cli=${1:-$root/build/release/app/leme-cli}
gui=${2:-$root/build/release/app/gui/leme}
plot="/usr/bin/python3 $root/tools/guide/plot_csv.py"
case=$root/scenarios/case-studies/02-obsw-verification
out=$root/docs/guide/images
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"

"$cli" run "$case" --journal "$case/obsw-verification.journal" --until 1800 \
    --record "$tmp/run.csv" --every 1 \
    --fields 'FDIR.FDIR_Y_BetaErrorCount,FDIR.FDIR_Y_SAG1ErrorCount,FDIR.FDIR_Y_PointingErrorCount,FDIR.FDIR_Y_BetaAngle,Controller.Ctrl_Y_PointingError'

$plot "$tmp/run.csv" "$out/case-02-counters.png" --from 1200 --ylabel 'errors counted' \
    --title 'Fig 6.19: FDIR counters (fault at 10): inversion, T1 beta, T2 SAG, T3 pointing' \
    --columns 'FDIR.FDIR_Y_BetaErrorCount' --columns 'FDIR.FDIR_Y_SAG1ErrorCount' \
    --columns 'FDIR.FDIR_Y_PointingErrorCount'
$plot "$tmp/run.csv" "$out/case-02-angles.png" --from 1200 --ylabel 'angle (deg)' --scale 57.29577951308232 \
    --title 'Fig 6.20: beta angle (limit 30 deg) and pointing error (limit 5 deg)' \
    --columns 'FDIR.FDIR_Y_BetaAngle' --columns 'Controller.Ctrl_Y_PointingError'
echo "wrote $out/case-02-counters.png $out/case-02-angles.png"
if [ -x "$gui" ]; then
    mkdir -p "$tmp/config"
    XDG_CONFIG_HOME="$tmp/config" xvfb-run -a -s "-screen 0 1920x1080x24" "$gui" "$case" \
        --journal "$case/obsw-verification.journal" --after 1299 --with-3d --screenshot "$out/case-02-workbench.png"
    echo "wrote $out/case-02-workbench.png"
fi
