#!/usr/bin/env bash
# Installs what is missing, builds Release and starts the demo: the operator console on a
# robot simulated inside it (the `interest` scenario). A first argument naming a recording
# (.mcap) or a scenario plays that instead; the others go to heed-console:
# `scripts/demo.sh crowd --layout Tuning`, `scripts/demo.sh run.mcap`.
set -euo pipefail
source "$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/setup.sh"
console="$BUILD_DIR/bin/heed-console"
source_arg="interest"
if [ $# -gt 0 ] && [[ "$1" != -* ]]; then source_arg="$1"; shift; fi
if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then
  exec "$console" --demo "$source_arg" "$@"
fi
shot="${HEED_DEMO_SCREENSHOT:-$BUILD_DIR/demo-screenshot.png}"
seconds="${HEED_DEMO_SECONDS:-15}"
echo "heed: this machine has no display: running the demo under Xvfb (1920x1080) for $seconds s"
xvfb-run -a -s "-screen 0 1920x1080x24" \
  "$console" --demo "$source_arg" --size 1920x1080 --screenshot "$shot" --quit-after "$seconds" "$@"
echo "heed: the demo's screenshot is $shot"
