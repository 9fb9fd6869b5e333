#!/usr/bin/env bash
# The main job on the built-in default scene: sets up (Debian packages, build), then tracks the
# paper's three-ball rotation (3 revolutions, 120 frames per revolution, 64^3 grid) with every
# velocity method and writes the results to ${1:-out/demo}:
#   summary.csv                 one row per method: vertices, frames, ms per step, errors
#   <method>/tracked.pvd        the tracked meshes (open in ParaView), every 10th frame
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/setup.sh
out="${1:-out/demo}"
"${BUILD_DIR:-build}/bin/surftrack" --scene rotation --method normal,total,curvature,rigid,band \
  --every 10 -o "$out"
echo "results: $out/summary.csv and $out/<method>/tracked.pvd"
