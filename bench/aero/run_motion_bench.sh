#!/bin/sh
# Usage: bench/aero/run_motion_bench.sh <build dir> [h values...] [-- benchmark flags]
# Meshes the plate-on-a-wall case (tests/unit/aero/geo/plate.geo) at the given sizes at the
# plate (default 0.05 0.025: ~20k and ~100k tets) and runs bench_motion on them.
set -e
build=${1:?build directory}
shift || true
hs=""
while [ $# -gt 0 ] && [ "$1" != "--" ]; do hs="$hs $1"; shift; done
[ "$1" = "--" ] && shift
[ -n "$hs" ] || hs="0.05 0.025"
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$build/bench/aero/meshes"
meshes=""
for h in $hs; do
  m="$build/bench/aero/meshes/plate_$h.msh"
  [ -f "$m" ] || gmsh -3 "$here/../../tests/unit/aero/geo/plate.geo" -setnumber h "$h" -bin -format msh41 -o "$m" > "$m.log"
  meshes="$meshes $m"
done
echo "machine: $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
OMP_NUM_THREADS=1 "$build/bench/aero/bench_motion" $meshes "$@"
