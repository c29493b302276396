#!/usr/bin/env bash
# Installs what is missing, builds Release and starts the demo.
set -euo pipefail
source "$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/setup.sh"
if [ -x "$BUILD_DIR/bin/heed-console" ] && { [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; }; then
  exec "$BUILD_DIR/bin/heed-console" --demo "$@"
fi
exec "$BUILD_DIR/bin/heed-bench" perception --data "${HEED_SHARED_DATA:-$HEED_ROOT/../shared/data}" "$@"
