#!/usr/bin/env bash
# Sanitizer job: a separate build of the module, its C++ tests and the C++ robustness drivers
# with AddressSanitizer + UndefinedBehaviorSanitizer (leak checking on), then the C++ tests
# (ctest -R '^(Core|Cxx)\.': the core numerics, the C++ pipeline test, the C++ bad-input driver
# Testing/Robustness/TestRobustnessBadInputCxx.cxx), the bad-input driver again on two threads,
# and a 30-step long run (its memory-growth check off: ASan's quarantine holds freed memory).
# Each must finish without a single sanitizer report (halt_on_error: the first one fails it).
# Python and the plugin are off: under ASan they need the runtime LD_PRELOADed into python or
# pvpython. ParaView's own libraries are not instrumented (they are Debian's), but their leaks
# would still be reported; none are seen, so no suppression file is used (docs/ROBUSTNESS.md).
#
# Usage: .ci/sanitize.sh            (build dir: ${SANITIZE_BUILD_DIR:-build-asan})
# Needs the packages of .ci/setup.sh. Duration: see docs/ROBUSTNESS.md, "Sanitizers".
set -euo pipefail
cd "$(dirname "$0")/.."
build="${SANITIZE_BUILD_DIR:-build-asan}"
start=$(date +%s)

sanitize="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
# -O1 -g, with NDEBUG as in the release build (Eigen's assertions have their own test,
# Core.TestRobustnessAssertions, which is built without NDEBUG).
cmake -S . -B "$build" -G Ninja \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g -DNDEBUG" \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g -DNDEBUG" \
  -DCMAKE_C_FLAGS="$sanitize" \
  -DCMAKE_CXX_FLAGS="$sanitize" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_MODULE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DSURFACETRACKING_WRAP_PYTHON=OFF \
  -DSURFACETRACKING_BUILD_PLUGIN=OFF \
  -DPython3_EXECUTABLE=/usr/bin/python3
cmake --build "$build" -j "$(nproc)"
built=$(date +%s)

export ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:abort_on_error=0:detect_stack_use_after_return=1:strict_string_checks=1:check_initialization_order=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=report_objects=1
# One thread and the sequential backend, as in the other tests; then two threads, to exercise
# the vtkSMPTools paths.
ctest --test-dir "$build" -R '^(Core|Cxx)\.' --output-on-failure -j 2 --timeout 900
VTK_SMP_BACKEND_IN_USE=STDThread VTK_SMP_MAX_THREADS=2 \
  "$build/bin/TestRobustnessBadInputCxx"
"$build/bin/TestRobustnessLongRun" --steps 30 --grid 24 --checkpoints 3 --rss-limit -1
end=$(date +%s)
echo "sanitize.sh: no sanitizer reports; build $((built - start)) s, tests $((end - built)) s"
