#!/bin/sh
# Draws the curves of docs/guide/04-sun-pointing.md from the eight journals of case study 4
# (thesis 6.6, Table 6.6). Usage: tools/guide/case-04.sh [BUILD_DIR]   (default build/release)
set -eu
cd "$(dirname "$0")/../.."
cli="${1:-build/release}/app/leme-cli"
gui="${1:-build/release}/app/gui/leme"
folder=scenarios/case-studies/04-sun-pointing
out=docs/guide/images
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
deg=57.29577951308232
fields=Monitor.Mon_Y_SunPointingError,Monitor.Mon_Y_SunDetError,SunDet.SunDet_Y_SensorsUsed,Controller.Ctrl_Y_Torque_B
for m in a b c d e f g h; do
    "$cli" run "$folder" --journal "$folder/$m.journal" --until 420 --record "$tmp/$m.csv" \
        --fields "$fields" >/dev/null
done
plot=tools/guide/plot_csv.py
for m in a c e h; do
    /usr/bin/python3 $plot "$tmp/$m.csv" "$out/case-04-$m-errors.png" --from 295 --to 400 \
        --columns Monitor.Mon_Y_SunPointingError --columns Monitor.Mon_Y_SunDetError \
        --scale $deg --ylabel deg --title "Manoeuvre $m: Sun pointing and determination errors"
done
/usr/bin/python3 $plot "$tmp/c.csv" "$out/case-04-c-torque.png" --from 299 --to 312 \
    --columns Controller.Ctrl_Y_Torque_B --ylabel "N m" \
    --title "Manoeuvre c: commanded torque (the failed CSS6 sends it the wrong way first)"
/usr/bin/python3 $plot "$tmp/g.csv" "$out/case-04-g-sensors.png" --from 299 --to 320 \
    --columns SunDet.SunDet_Y_SensorsUsed --ylabel sensors \
    --title "Manoeuvre g: sensors used with the 20 deg elevation mask"
# The workbench with the case's workbench.ini, when the GUI is built.
if [ -x "$gui" ]; then
    mkdir -p "$tmp/config"
    XDG_CONFIG_HOME="$tmp/config" xvfb-run -a -s "-screen 0 1920x1080x24" "$gui" "$folder" \
        --journal "$folder/c.journal" --after 302 --with-3d \
        --screenshot "$out/case-04-workbench.png"
fi
