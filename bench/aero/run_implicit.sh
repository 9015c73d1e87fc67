#!/bin/sh
# Usage: bench/aero/run_implicit.sh <build dir> [coarse|medium] [implicit_bench options...]
# Block-implicit solver vs LU-SGS on the AGARD 445.6 wing at M 0.96 (steady to 8 decades, then
# physical steps of a pitching wing at T/200), 1 and 2 threads, CPU time and memory per cell.
# coarse = the CI test mesh (5k nodes), medium = hb 0.01 (about 4x the nodes).
set -e
build=${1:?usage: run_implicit.sh <build dir> [coarse|medium] [options...]}
size=${2:-coarse}
[ $# -ge 2 ] && shift 2 || shift $#
here=$(cd "$(dirname "$0")" && pwd)
case $size in
  coarse) hb=0.02 hf=0.4 ;;
  medium) hb=0.01 hf=0.3 ;;
  *) echo "run_implicit.sh: size '$size' unknown, use coarse or medium" >&2; exit 2 ;;
esac
exe="$build/bench/aero/aero_implicit_bench"
[ -x "$exe" ] || { echo "run_implicit.sh: $exe missing: cmake --build $build --target aero_implicit_bench" >&2; exit 1; }
mkdir -p "$build/bench/aero/meshes"
m="$build/bench/aero/meshes/agard445_${size}.msh"
[ -f "$m" ] || gmsh -3 "$here/../../tests/unit/aero/geo/agard445.geo" -setnumber hb $hb -setnumber hf $hf -format msh41 -bin -o "$m" > "$m.log"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
echo "load before: $(uptime)"
OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive} OMP_PROC_BIND=false "$exe" "$m" "$@"
echo "load after: $(uptime)"
