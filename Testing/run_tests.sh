#!/usr/bin/env bash
# Sets up (Debian packages, build) and runs every test; rendering tests need an X server, so
# ctest runs under xvfb-run.
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/setup.sh
build="${BUILD_DIR:-build}"
# -noreset: Xvfb resets when its last client disconnects, and a test connecting during the reset
# gets no display ("bad X server connection"); with ctest -j 2 and many short rendering tests
# that race was seen once in a fresh-clone run.
xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" ctest --test-dir "$build" --output-on-failure -j 2 "$@"
