#!/usr/bin/env bash
# scripts/test.sh [ctest args]  installs what is missing, builds Release into build/ and runs
#                               the whole test suite through CTest.
# scripts/test.sh --sanitize    the whole suite in build-asan/ under AddressSanitizer and
#                               UndefinedBehaviorSanitizer (any report fails its test), then the
#                               threaded tests (CTest label "threaded") in build-tsan/ under
#                               ThreadSanitizer, building only the targets they need.
set -euo pipefail
HEED_SCRIPTS="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
export QT_QPA_PLATFORM=offscreen

if [ "${1:-}" != "--sanitize" ]; then
  source "$HEED_SCRIPTS/setup.sh"
  cd "$BUILD_DIR"
  ctest --output-on-failure -j"$(nproc)" "$@"
  exit 0
fi
shift
ROOT="$(cd "$HEED_SCRIPTS/.." && pwd)"
SUPPRESSIONS="$ROOT/tests/sanitizers"
phase_start=$SECONDS
phase() { echo "heed: $1 took $((SECONDS - phase_start)) s"; phase_start=$SECONDS; }

# -O1 -g and assertions on: readable reports at a bearable speed.
HEED_BUILD_TYPE=RelWithDebInfo
HEED_BUILD_DIR="$ROOT/build-asan"
# HEED_ASAN_CONSOLE=OFF leaves the Qt console and widgets out of this tree (when their suites
# are not among HEED_ASAN_LABELS there is no need to build them).
HEED_CMAKE_ARGS=(-DHEED_SANITIZE=address,undefined "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g"
                 "-DHEED_BUILD_CONSOLE=${HEED_ASAN_CONSOLE:-ON}")
HEED_BUILD_TARGETS=()
source "$HEED_SCRIPTS/setup.sh"
phase "ASan+UBSan build"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:halt_on_error=1:detect_stack_use_after_return=0"
export LSAN_OPTIONS="suppressions=$SUPPRESSIONS/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# HEED_ASAN_LABELS / HEED_TSAN_LABELS (CTest label regexes) narrow a phase to the suites
# already known clean under it; unset = everything (ASan) / every threaded test (TSan).
(cd "$BUILD_DIR" && ctest --output-on-failure -j"$(nproc)" --timeout 1500 \
   ${HEED_ASAN_LABELS:+-L "$HEED_ASAN_LABELS"} "$@")
phase "ASan+UBSan suite"

HEED_BUILD_DIR="$ROOT/build-tsan"
HEED_CMAKE_ARGS=(-DHEED_SANITIZE=thread "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g"
                 -DHEED_BUILD_CONSOLE=OFF)
HEED_BUILD_TARGETS=(heed_threaded_tests)
source "$HEED_SCRIPTS/setup.sh"
phase "TSan build"
# die_after_fork=0: tests fork a recording child (kill -9 test) from a process with threads.
export TSAN_OPTIONS="suppressions=$SUPPRESSIONS/tsan.supp:halt_on_error=1:second_deadlock_stack=1:die_after_fork=0"
(cd "$BUILD_DIR" && ctest --output-on-failure -j"$(nproc)" --timeout 1500 -L threaded \
   ${HEED_TSAN_LABELS:+-L "$HEED_TSAN_LABELS"} "$@")
phase "TSan threaded tests"
