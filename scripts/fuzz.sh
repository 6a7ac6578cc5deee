#!/usr/bin/env bash
# Builds the libFuzzer harnesses (the `fuzz` preset: clang, ASan, UBSan) and runs each for
# SECONDS (60 by default) on a working copy of its seed corpus, in build/fuzz/work/NAME.
#   scripts/fuzz.sh [SECONDS] [NAME...]      e.g. scripts/fuzz.sh 600 journal scenario
# A crash or hang leaves its input in build/fuzz/crashes/NAME/: copy it into
# tests/fuzz/regressions/NAME/ with the fix, and the ordinary build's test replays it for good.
source "$(dirname "$0")/common.sh"
LEME_PRESET=fuzz
LEME_BUILD_DIR="$LEME_ROOT/build/fuzz"
seconds=${1:-60}
shift || true
harnesses=("$@")
if ((${#harnesses[@]} == 0)); then
  harnesses=(literal journal scenario snapshot session frame_chunk obc_frames)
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
  if ! ASAN_OPTIONS=detect_leaks=1 "./tests/fuzz_$name" "$work" -max_total_time="$seconds" \
       -timeout=10 -rss_limit_mb=4096 -artifact_prefix="$crashes/" -print_final_stats=1 \
       2> "log-$name.txt"; then
    status=1
    echo "   FAILED: see $LEME_BUILD_DIR/log-$name.txt and $crashes/"
  fi
  grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb" "log-$name.txt" | sed 's/^/   /'
done
exit $status
