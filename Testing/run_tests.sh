#!/usr/bin/env bash
# Sets up (Debian packages, build) and runs every test; rendering tests need an X server, so
# ctest runs under xvfb-run.
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/setup.sh
build="${BUILD_DIR:-build}"
xvfb-run -a -s "-screen 0 1280x1024x24" ctest --test-dir "$build" --output-on-failure -j 2 "$@"
