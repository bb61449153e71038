#!/usr/bin/env bash
# valgrind memcheck on two small coupled runs (release build in build/): the quasi-static coupled crack
# (4 coupling steps, about 25 s under valgrind) and the first 4 ms of the kgd scene with breakage,
# stopped after 10 coupling steps and continued from its checkpoint (about 2 minutes). Any invalid read or write, or use of an uninitialised value, fails the run.
#   tests/memcheck.sh          (needs valgrind: apt-get install valgrind)
set -euo pipefail
cd "$(dirname "$0")/.."
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
out=$(mktemp -d)
run() {
  valgrind --tool=memcheck --error-exitcode=9 --leak-check=no --quiet ./build/hydrofrac "$@" -output_plots 0 \
    -output_progress_interval 0 > "$out/log" 2>&1 || { tail -40 "$out/log"; echo "memcheck: errors in $*"; exit 1; }
  echo "memcheck: clean: $*"
}
run -scene input/pressurised_crack.yaml -time_end 4 -output_dir "$out/crack"
run -scene input/kgd.yaml -time_end 0.004 -output_dir "$out/kgd" -time_max_steps 10
run -scene input/kgd.yaml -time_end 0.004 -output_dir "$out/kgd" -restart "$out/kgd/checkpoint.h5"
