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
. "$here/bench_common.sh"
bench_exe run_implicit.sh "$build" aero_implicit_bench
bench_mesh "$build" "$here/../../tests/unit/aero/geo/agard445.geo" "agard445_${size}" $hb $hf
bench_machine
echo "load before: $(uptime)"
OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive} OMP_PROC_BIND=false "$exe" "$m" "$@"
echo "load after: $(uptime)"
