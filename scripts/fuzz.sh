#!/usr/bin/env bash
# scripts/fuzz.sh [seconds] [harness…]  builds the libFuzzer harnesses of tests/fuzz with clang
# (-fsanitize=fuzzer,address,undefined) into build-fuzz/ and runs each for `seconds` (30 by
# default) from its seeds, printing per harness the executions per second and the executions
# run. A crash's input is kept in build-fuzz/fuzz/crashes/<harness>/ and the script exits 1
# after the last harness; copy the input to tests/fuzz/regressions/<harness>/ with the fix.
# The corpus grows in build-fuzz/fuzz/corpus/<harness>/ and is reused by the next run.
set -euo pipefail
HEED_SCRIPTS="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(cd "$HEED_SCRIPTS/.." && pwd)"
EACH="${1:-30}"
shift || true
WANTED=("$@")

start=$SECONDS
HEED_EXTRA_PACKAGES=(clang libclang-rt-14-dev llvm-14)  # libFuzzer, sanitizers, symbolizer
HEED_BUILD_DIR="$ROOT/build-fuzz"
HEED_BUILD_TYPE=RelWithDebInfo
HEED_CMAKE_ARGS=(-DCMAKE_CXX_COMPILER=clang++ -DHEED_FUZZ=ON -DBUILD_TESTING=OFF
                 -DHEED_BUILD_CONSOLE=OFF "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g")
HEED_BUILD_TARGETS=(heed_fuzzers)
source "$HEED_SCRIPTS/setup.sh"
echo "heed: fuzz build took $((SECONDS - start)) s"

F="$BUILD_DIR/fuzz"
rm -rf "$F/seeds"
"$F/fuzz_make_seeds" "$F/seeds"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
crashed=()
printf '%-18s %10s %14s %8s  %s\n' harness "exec/s" executions corpus result
for exe in "$F"/fuzz_*; do
  h="$(basename "$exe")"
  h="${h#fuzz_}"
  [ "$h" = make_seeds ] && continue
  case "$h" in *.seeds) continue ;; esac
  if [ ${#WANTED[@]} -gt 0 ] && [[ ! " ${WANTED[*]} " =~ " $h " ]]; then continue; fi
  corpus="$F/corpus/$h"
  mkdir -p "$corpus" "$F/crashes/$h"
  # Seeds: the repository's files (listed by CMake) and those fuzz_make_seeds wrote.
  while IFS= read -r s; do
    [ -z "$s" ] && continue
    if [ -d "$s" ]; then find "$s" -type f -exec cp -f {} "$corpus/" \; ; elif [ -f "$s" ]; then cp -f "$s" "$corpus/"; fi
  done < "$F/$h.seeds"
  [ -d "$F/seeds/$h" ] && cp -f "$F/seeds/$h"/* "$corpus/"
  log="$F/$h.log"
  result=ok
  if ! "$exe" -max_total_time="$EACH" -max_len=65536 -timeout=10 -print_final_stats=1 \
      -artifact_prefix="$F/crashes/$h/" "$corpus" >"$log" 2>&1; then
    result="CRASH (see $log)"
    crashed+=("$h")
  fi
  execs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)"
  rate="$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)"
  printf '%-18s %10s %14s %8s  %s\n' "$h" "${rate:-?}" "${execs:-?}" \
    "$(find "$corpus" -type f | wc -l)" "$result"
done
echo "heed: fuzzing took $((SECONDS - start)) s in all"
if [ ${#crashed[@]} -gt 0 ]; then
  echo "heed: crashes in: ${crashed[*]} (inputs in $F/crashes/)"
  exit 1
fi
