#!/usr/bin/env bash
# Builds hydrofrac with AddressSanitizer and UndefinedBehaviorSanitizer in build-sanitize/ and runs the
# unit and input tests, and checkpoint/restart, under them: any invalid memory access or undefined
# behaviour fails the run.
# Leak checking is off: gmsh's and OpenMPI's start-up allocations (some in components OpenMPI has
# already unloaded at exit, so no suppression can name them) would drown the report.
#   tests/sanitize.sh            (after ./quickstart.sh has installed the packages)
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHYDROFRAC_SANITIZE=ON > /dev/null
cmake --build build-sanitize -j "$(nproc)"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1:detect_odr_violation=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
cd build-sanitize
ctest -L "unit|input" --output-on-failure "$@"
ctest -R "stability.checkpoint_restart" --output-on-failure "$@"
