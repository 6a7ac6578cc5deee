#!/bin/sh
# Draws the curves of docs/guide/09-spatial-resolution.md (case study 9, thesis 6.11): the Sun
# determination error over the South American coast at 10 deg and at 1 deg albedo cells, and the
# eight CSS albedo currents. Usage: tools/guide/case-09.sh [BUILD_DIR]   (default build/release)
set -eu
cd "$(dirname "$0")/../.."
cli="${1:-build/release}/app/leme-cli"
gui="${1:-build/release}/app/gui/leme"
folder=scenarios/case-studies/09-spatial-resolution
out=docs/guide/images
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
deg=57.29577951308232
one=0.017453292519943295
albedo=""
columns=""
for n in 1 2 3 4 5 6 7 8; do
    albedo="$albedo${albedo:+,}CSSAsbShadow/CSS$n.CSS_Y_AlbedoCurrent"
    columns="$columns --columns CSSAsbShadow/CSS$n.CSS_Y_AlbedoCurrent"
done
"$cli" run "$folder" --until 160 --record "$tmp/low.csv" --fields Monitor.Mon_Y_SunDetError >/dev/null
"$cli" run "$folder" --until 160 --set Albedo.Albedo_P_LatResolution=$one \
    --set Albedo.Albedo_P_LonResolution=$one --record "$tmp/high.csv" \
    --fields "Monitor.Mon_Y_SunDetError,$albedo" >/dev/null
"$cli" run "$folder" --journal "$folder/spatial-resolution.journal" --until 200 \
    --record "$tmp/journal.csv" --fields Monitor.Mon_Y_SunDetError >/dev/null
plot=tools/guide/plot_csv.py
/usr/bin/python3 $plot "$tmp/low.csv" "$out/case-09-low-resolution.png" --from 60 --to 160 \
    --columns Monitor.Mon_Y_SunDetError --scale $deg --ylabel deg \
    --title "Sun determination error over the coast, 10 deg albedo cells"
/usr/bin/python3 $plot "$tmp/high.csv" "$out/case-09-high-resolution.png" --from 60 --to 160 \
    --columns Monitor.Mon_Y_SunDetError --scale $deg --ylabel deg \
    --title "The same pass, 1 deg albedo cells"
# shellcheck disable=SC2086
/usr/bin/python3 $plot "$tmp/high.csv" "$out/case-09-css-currents.png" --from 60 --to 160 \
    $columns --ylabel mA --title "CSS1..CSS8 albedo currents, nadir over the lit coast"
/usr/bin/python3 $plot "$tmp/journal.csv" "$out/case-09-journal.png" --from 0 --to 200 \
    --columns Monitor.Mon_Y_SunDetError --scale $deg --ylabel deg \
    --title "spatial-resolution.journal: +1 sigma, -1 sigma, mean, then 1 deg cells"
# The workbench with the case's workbench.ini, when the GUI is built.
if [ -x "$gui" ]; then
    mkdir -p "$tmp/config"
    XDG_CONFIG_HOME="$tmp/config" xvfb-run -a -s "-screen 0 1920x1080x24" "$gui" "$folder" \
        --journal "$folder/spatial-resolution.journal" --after 135 --with-3d \
        --screenshot "$out/case-09-workbench.png"
fi
