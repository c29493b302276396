#!/bin/sh
# Runs read_mcap.mjs (the official @mcap/core reader) on a heed recording.
# Usage: run_check.sh SOURCE_DIR WORK_DIR FILE.mcap [EXPECTED.json]
# Exit 77 (CTest: skipped) when node/npm are missing or the packages cannot be installed.
src="$1"; work="$2"; file="$3"; expected="$4"
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  echo "SKIPPED: node and npm are not installed (Debian: apt install nodejs npm); the official @mcap/core check did not run"
  exit 77
fi
if [ ! -f "$file" ]; then
  echo "FAILED: $file does not exist (the recording test should have written it)"
  exit 1
fi
mkdir -p "$work" || exit 1
cp "$src/package.json" "$src/read_mcap.mjs" "$work/" || exit 1
# The stamp is written only after a complete install, so a run killed mid-install (or one
# whose install failed) installs again instead of reading half a node_modules. The two CTest
# entries that use this folder hold the same RESOURCE_LOCK, so they never install at once.
stamp="$work/node_modules/.heed-installed"
if [ ! -f "$stamp" ] || ! cmp -s "$src/package.json" "$stamp"; then
  echo "installing @mcap/core, protobufjs and fzstd into $work"
  rm -rf "$work/node_modules"
  if ! (cd "$work" && npm install --no-audit --no-fund --ignore-scripts --loglevel=error); then
    echo "SKIPPED: npm install failed (is the npm registry reachable?); the official @mcap/core check did not run"
    exit 77
  fi
  cp "$src/package.json" "$stamp" || exit 1
fi
cd "$work" && exec node read_mcap.mjs "$file" $expected
