#!/usr/bin/env bash
# A long libFuzzer campaign for one fuzz target (tests/fuzz/README.md):
#   bash scripts/fuzz.sh TARGET SECONDS        e.g. bash scripts/fuzz.sh fuzz_pdb 600
# Uses build-fuzz (configured with clang++-14 and OCULAR_FUZZ=ON when missing; the target
# is rebuilt first), a work corpus build-fuzz/corpus-work/TARGET seeded from the seeds in
# git (which are never written), the target's -max_len and other
# options from tests/fuzz/TARGET.options, its dictionary, and writes findings to
# build-fuzz/artifacts/TARGET/ and the log to build-fuzz/logs/. Runs at nice 19.
# Environment: FUZZ_ARGS   extra libFuzzer flags (e.g. "-fork=1 -ignore_ooms=1" to go on
#                          past a known out-of-memory finding; -jobs/-workers likewise)
#              FUZZ_NICE   niceness (default 19)
# Last line of output: {"target":..,"seconds":..,"execs":..,"crashes":N,...}, crashes
# counting the crash/leak/oom/timeout artifacts of this run. Exit status: 0 without
# findings, 1 with, 2 on a usage or build error.
set -uo pipefail
cd "$(dirname "$0")/.."
if [ $# -ne 2 ] || ! [[ "$2" =~ ^[0-9]+$ ]]; then
  echo "usage: $0 TARGET SECONDS   (targets: $(cd tests/fuzz && ls fuzz_*.cpp | sed 's/\.cpp$//' | tr '\n' ' '))" >&2
  exit 2
fi
target=$1 seconds=$2
src=tests/fuzz
if [ ! -f "$src/$target.cpp" ]; then
  echo "$0: no fuzz target $target ($src/$target.cpp)" >&2
  exit 2
fi
build=build-fuzz
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S . -B "$build" -DCMAKE_CXX_COMPILER=clang++-14 -DOCULAR_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null || exit 2
fi
nice -n "${FUZZ_NICE:-19}" cmake --build "$build" --target "$target" -j"$(nproc)" >/dev/null || {
  echo "$0: building $target failed (cmake --build $build --target $target)" >&2
  exit 2
}
exe="$build/tests/fuzz/$target"
work="$build/corpus-work/$target"
artifacts="$build/artifacts/$target"
mkdir -p "$work" "$artifacts" "$build/logs"
# Seeds only: the regression inputs of known, unfixed findings would stop every campaign
# at its start (the short CTest runs replay them).
cp -n "$src/corpus/$target"/* "$work"/ 2>/dev/null

args=(-max_total_time="$seconds" -print_final_stats=1 -rss_limit_mb=2048 -timeout=10 -detect_leaks=1
      -artifact_prefix="$artifacts/")
while IFS= read -r line; do
  if [[ "$line" =~ ^([a-z_]+)[[:space:]]*=[[:space:]]*([^[:space:]]+) ]]; then
    args+=("-${BASH_REMATCH[1]}=${BASH_REMATCH[2]}")
  fi
done < "$src/$target.options"
[ -f "$src/$target.dict" ] && args+=(-dict="$src/$target.dict")
# shellcheck disable=SC2206
extra=(${FUZZ_ARGS:-})

log="$build/logs/$target-$(date +%Y%m%d-%H%M%S).log"
stamp=$(mktemp)
start=$(date +%s)
LSAN_OPTIONS="suppressions=$PWD/$src/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}" \
UBSAN_OPTIONS="print_stacktrace=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}" \
  nice -n "${FUZZ_NICE:-19}" "$exe" "${args[@]}" "${extra[@]}" "$work" >"$log" 2>&1
rc=$?
elapsed=$(( $(date +%s) - start ))

# Executions: the final stats (plain mode), else the last status line of fork mode
# ("#N: cov: ..."), else the last "#N" progress line.
execs=$(grep -o '^stat::number_of_executed_units: *[0-9]*' "$log" | tail -1 | grep -o '[0-9]*$')
[ -z "$execs" ] && execs=$(grep -oE '^#[0-9]+:' "$log" | tail -1 | tr -dc '0-9')
[ -z "$execs" ] && execs=$(grep -oE '^#[0-9]+' "$log" | tail -1 | tr -dc '0-9')
execs=${execs:-0}
crashes=$(find "$artifacts" -type f -newer "$stamp" \( -name 'crash-*' -o -name 'leak-*' -o -name 'oom-*' -o -name 'timeout-*' \) | wc -l)
rm -f "$stamp"
corpus=$(find "$work" -type f | wc -l)
per_s=$(( elapsed > 0 ? execs / elapsed : execs ))
echo "log: $log; artifacts: $artifacts/; work corpus: $work ($corpus files); libFuzzer exit status $rc" >&2
printf '{"target":"%s","seconds":%d,"execs":%d,"crashes":%d,"exec_per_s":%d,"corpus_files":%d,"rc":%d}\n' \
  "$target" "$elapsed" "$execs" "$crashes" "$per_s" "$corpus" "$rc"
[ "$crashes" -eq 0 ] && [ "$rc" -eq 0 ]
