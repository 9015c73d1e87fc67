#!/bin/sh
# Usage: bench/aero/run_bench.sh <build dir> [h values...]
# Generates unit-box tetrahedral meshes (h 0.046 ~ 50k tets, 0.029 ~ 200k, 0.017 ~ 1M) and
# times the aero core's inner iterations on 1 and 2 threads.
set -e
build=${1:?build directory}
shift || true
[ $# -gt 0 ] || set -- 0.046 0.029
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$build/bench/aero/meshes"
. "$here/bench_common.sh"
bench_machine
for h in "$@"; do
  m="$build/bench/aero/meshes/box_$h.msh"
  [ -f "$m" ] || gmsh -3 "$here/box.geo" -setnumber h "$h" -bin -format msh41 -o "$m" > "$m.log"
  OMP_PROC_BIND=false "$build/bench/aero/aero_bench" "$m" 20 1 2
done
