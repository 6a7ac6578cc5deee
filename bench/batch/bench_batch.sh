#!/usr/bin/env bash
# leme-batch's speed-up from 1 to 2 MPI ranks and its overhead per run (docs/batch.md,
# "Benchmark"). usage: bench/batch/bench_batch.sh [BUILD_DIR]   (default build/release)
# Prints the wall time of each (best of three, as the machine may be shared) and the CPU time
# of all ranks: a wall-clock speed-up needs the two cores free; the CPU time says whether a
# second rank costs anything more (it should not: the dispatcher sleeps between polls).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/../../scripts/env.sh" "${1:-build/release}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT

# "WALL CPU" into $out/best: the least wall time of three runs of "$@" (a fresh --out each)
# and the CPU time (user + sys, every rank) of that run, in seconds. Called as a plain command,
# not inside $(...), so that a failing batch stops the benchmark (set -e) instead of feeding
# time's "Command exited with non-zero status" line to awk as a figure.
best_of_three() {
  local best="1e9 0"
  for i in 1 2 3; do
    rm -rf "$out/r"
    if ! /usr/bin/time -f "%e %U %S" -o "$out/time" "$@" --out "$out/r" --quiet 2>"$out/err"; then
      echo "bench_batch.sh: $* failed:" >&2
      cat "$out/err" >&2
      exit 1
    fi
    best=$(awk -v best="$best" '{split(best, b, " "); if ($1 < b[1]) print $1, $2 + $3;
                                 else print best}' "$out/time")
  done
  echo "$best" >"$out/best"
}

sweep="$here/speedup.sweep"
best_of_three mpirun -np 1 leme-batch "$sweep"
read -r t1 c1 <"$out/best"
best_of_three mpirun -np 2 leme-batch "$sweep"
read -r t2 c2 <"$out/best"
echo "speedup.sweep, 16 runs of 1800 s: 1 rank $t1 s wall ($c1 s CPU), 2 ranks $t2 s wall" \
  "($c2 s CPU): speed-up $(echo "$t1 $t2" | awk '{printf "%.2f", $1 / $2}')x"
best_of_three leme-batch "$sweep"
read -r serial cs <"$out/best"
echo "speedup.sweep without mpirun (one process): $serial s wall ($cs s CPU)"

overhead="$here/overhead.sweep"
best_of_three mpirun -np 1 leme-batch "$overhead"
read -r t0 c0 <"$out/best"
echo "overhead.sweep, 200 runs of 0 s on 1 rank: $t0 s," \
  "$(echo "$t0" | awk '{printf "%.1f", $1 / 200 * 1000}') ms a run (load, record, message)"
start=$(date +%s.%N)
for i in $(seq 1 20); do leme-cli run "$here/../../scenarios/baseline" --until 0 >/dev/null 2>&1; done
end=$(date +%s.%N)
echo "for comparison, leme-cli run --until 0: $(echo "$start $end" |
  awk '{printf "%.1f", ($2 - $1) / 20 * 1000}') ms a process"
