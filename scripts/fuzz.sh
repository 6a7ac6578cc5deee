#!/usr/bin/env bash
# Builds the libFuzzer harnesses (the `fuzz` preset: clang, ASan, UBSan) and runs each for
# SECONDS (60 by default) on a working copy of its seed corpus, in build/fuzz/work/NAME.
#   scripts/fuzz.sh [SECONDS] [NAME...]      e.g. scripts/fuzz.sh 600 journal scenario
# LEME_FUZZ_RUNS=N stops each harness after N executions if that comes first (issue 21's goal is
# 10^6 each: LEME_FUZZ_RUNS=1000000 scripts/fuzz.sh 1200).
# An input that runs over 60 s counts as a hang: the 10 s of before reported inputs that run in
# 40 ms, stalled on a machine shared with builds (check a timeout by running it alone).
# A crash or hang leaves its input in build/fuzz/crashes/NAME/: copy it into
# tests/fuzz/regressions/NAME/ with the fix, and the ordinary build's test replays it for good.
source "$(dirname "$0")/common.sh"
LEME_PRESET=fuzz
LEME_BUILD_DIR="$LEME_ROOT/build/fuzz"
seconds=${1:-60}
runs=()
if [[ -n "${LEME_FUZZ_RUNS:-}" ]]; then runs=(-runs="$LEME_FUZZ_RUNS"); fi
shift || true
harnesses=("$@")
if ((${#harnesses[@]} == 0)); then
  harnesses=(literal journal scenario snapshot session frame_chunk obc_frames mesh remote)
fi
targets=()
for name in "${harnesses[@]}"; do targets+=("fuzz_$name"); done
leme_build --target "${targets[@]}"

cd "$LEME_BUILD_DIR"
status=0
for name in "${harnesses[@]}"; do
  work="work/$name" crashes="crashes/$name"
  mkdir -p "$work" "$crashes"
  cp -n "$LEME_ROOT/tests/fuzz/corpus/$name/"* "$work/" 2>/dev/null || true
  echo "== fuzz_$name for ${seconds} s"
  if ! ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS="suppressions=$LEME_ROOT/tests/fuzz/lsan.supp" \
       "./tests/fuzz_$name" "$work" -max_total_time="$seconds" \
       -timeout=60 -rss_limit_mb=4096 -artifact_prefix="$crashes/" -print_final_stats=1 \
       "${runs[@]}" 2> "log-$name.txt"; then
    status=1
    echo "   FAILED: see $LEME_BUILD_DIR/log-$name.txt and $crashes/"
  fi
  grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb" "log-$name.txt" | sed 's/^/   /'
done
exit $status
