#!/bin/sh
# Draws the curves of docs/guide/06-hardware-in-the-loop.md (case study 6, thesis 6.8): the
# software-only run and the run with leme-obc in the loop, ten times faster than real time with
# the OBC's cycle divided by ten (one OBC cycle per simulated second). The two pseudo-terminals
# are bridged by a few lines of Python (the tests use tests/hitl/pty_pair.h).
# Usage: tools/guide/case-06.sh [BUILD_DIR]   (default build/release; about 30 s)
set -eu
cd "$(dirname "$0")/../.."
build="${1:-build/release}"
cli="$build/app/leme-cli"
obc="$build/models/leme-obc"
folder=scenarios/case-studies/06-hardware-in-the-loop
out=docs/guide/images
tmp=$(mktemp -d)
bridge=""
board=""
trap 'kill $board $bridge 2>/dev/null || true; rm -rf "$tmp"' EXIT
deg=57.29577951308232
truth=Monitor.Mon_Y_SunPointingError,Controller.Ctrl_Y_PointingError,SCDynamics.SCDyn_Y_Rate_B

cat > "$tmp/bridge.py" <<'PY'
import os, select, sys
a, sa = os.openpty()
b, sb = os.openpty()
for fd in (sa, sb):
    import tty
    tty.setraw(fd)
with open(sys.argv[1], "w") as names:
    names.write(os.ttyname(sa) + " " + os.ttyname(sb) + "\n")
while True:
    ready, _, _ = select.select([a, b], [], [])
    for fd in ready:
        data = os.read(fd, 4096)
        os.write(b if fd == a else a, data)
PY
/usr/bin/python3 "$tmp/bridge.py" "$tmp/names" &
bridge=$!
while [ ! -s "$tmp/names" ]; do sleep 0.1; done
read -r sim_end obc_end < "$tmp/names"
"$obc" --device "$obc_end" --cycle 0.1 >"$tmp/obc.log" 2>&1 &
board=$!

"$cli" run "$folder" --journal "$folder/hitl.journal" --until 180 --mode accelerated:10 \
    --set "ObcIF.ObcIF_P_Device=$sim_end" --record "$tmp/hitl.csv" \
    --fields "$truth,ObcIF.ObcIF_Y_Torque_B" >/dev/null
"$cli" run "$folder/software-only.leme" --journal "$folder/software-only.journal" --until 180 \
    --record "$tmp/svf.csv" --fields "$truth,Controller.Ctrl_Y_Torque_B" >/dev/null

plot=tools/guide/plot_csv.py
/usr/bin/python3 $plot "$tmp/hitl.csv" "$out/case-06-hitl-torque.png" --from 55 --to 110 \
    --columns ObcIF.ObcIF_Y_Torque_B --ylabel "N m" \
    --title "leme-obc in the loop: the staircase torque of its 1 s cycle"
/usr/bin/python3 $plot "$tmp/svf.csv" "$out/case-06-svf-torque.png" --from 55 --to 110 \
    --columns Controller.Ctrl_Y_Torque_B --ylabel "N m" \
    --title "Software only: the on-board models' torque at 10 Hz"
/usr/bin/python3 $plot "$tmp/hitl.csv" "$out/case-06-hitl-errors.png" --from 0 --to 180 \
    --columns Monitor.Mon_Y_SunPointingError --columns Controller.Ctrl_Y_PointingError \
    --scale $deg --ylabel deg \
    --title "leme-obc: tumbling, Sun pointing at 60 s, Nadir at 90 s"
/usr/bin/python3 $plot "$tmp/hitl.csv" "$out/case-06-hitl-rate.png" --from 0 --to 180 \
    --columns SCDynamics.SCDyn_Y_Rate_B --ylabel rad/s --title "Body rate"
