#!/usr/bin/env bash
# The full benchmark of Examples/BENCHMARK.md, started only when the machine is quiet: waits (up
# to MAX_WAIT seconds, default 3600) until the 1-minute load average is below LOAD_LIMIT (default
# 1.5), then runs surftrack_benchmark with the CSV and the console output in OUT_DIR, and records
# the load before and after. Extra arguments go to surftrack_benchmark (e.g. --quick).
#   BUILD_DIR   build directory holding bin/surftrack_benchmark (default: build)
#   OUT_DIR     output directory (default: out/benchmark)
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD_DIR=${BUILD_DIR:-build}
OUT_DIR=${OUT_DIR:-out/benchmark}
LOAD_LIMIT=${LOAD_LIMIT:-1.5}
MAX_WAIT=${MAX_WAIT:-3600}
bin="$BUILD_DIR/bin/surftrack_benchmark"
if [[ ! -x "$bin" ]]; then
  echo "run_benchmark.sh: $bin not found: build first (cmake --build $BUILD_DIR)" >&2
  exit 1
fi
mkdir -p "$OUT_DIR"

load1() { cut -d' ' -f1 /proc/loadavg; }
waited=0
while awk -v l="$(load1)" -v m="$LOAD_LIMIT" 'BEGIN { exit !(l >= m) }'; do
  if (( waited >= MAX_WAIT )); then
    echo "run_benchmark.sh: load average still $(load1) after ${MAX_WAIT}s; running anyway" >&2
    break
  fi
  echo "run_benchmark.sh: load average $(load1) >= $LOAD_LIMIT, waiting" >&2
  sleep 30
  waited=$((waited + 30))
done

{
  echo "before: $(uptime)"
  lscpu | grep -E '^(Model name|CPU\(s\)|Thread\(s\) per core|Core\(s\) per socket)'
} > "$OUT_DIR/machine.txt"
"$bin" --csv "$OUT_DIR/benchmark.csv" "$@" | tee "$OUT_DIR/benchmark.txt"
echo "after: $(uptime)" >> "$OUT_DIR/machine.txt"
cat "$OUT_DIR/machine.txt"
