#!/bin/sh
# Usage: bench/aero/run_diamond.sh <build dir> [50k|200k] [extra aero_diamond_wing options...]
# Peer benchmark of issue 4: steady M 2 inviscid diamond half wing, the case of
# ../shared/bench/diamond-wing-m2 (OpenFOAM rhoCentralFoam figures in its README.md), on the same
# gmsh mesh (same wing.geo and sizes, written as MSH 4.1). The geometry is shared project data and
# is read from there at run time (override the folder with DIAMOND_CASE=<dir>).
# Prints the machine and its load; runs 1 and 2 threads; REPS=<n> repeats (the machine is shared).
# OMP_WAIT_POLICY defaults to passive: on a loaded machine spinning threads at the LU-SGS level
# barriers made 2 threads 10-20x slower than 1 (docs/benchmarks.md).
set -e
build=${1:?usage: run_diamond.sh <build dir> [50k|200k] [options...]}
size=${2:-50k}
[ $# -ge 2 ] && shift 2 || shift $#
here=$(cd "$(dirname "$0")" && pwd)
case_dir=${DIAMOND_CASE:-$here/../../../shared/bench/diamond-wing-m2}
geo="$case_dir/wing.geo"
if [ ! -f "$geo" ]; then
  echo "run_diamond.sh: $geo not found: the peer case lives in /work/shared/bench/diamond-wing-m2;" \
       "set DIAMOND_CASE=<folder with wing.geo>" >&2
  exit 1
fi
case $size in
  50k) hb=0.025 hf=0.1 ;;    # README: 50,343 tetrahedra
  200k) hb=0.015 hf=0.065 ;; # README: 201,121 tetrahedra
  *) echo "run_diamond.sh: size '$size' unknown, use 50k or 200k" >&2; exit 2 ;;
esac
. "$here/bench_common.sh"
bench_exe run_diamond.sh "$build" aero_diamond_wing
bench_mesh "$build" "$geo" "wing_${size}" $hb $hf
bench_machine
echo "gmsh $(gmsh --version 2>&1), hb $hb hf $hf"
for r in $(seq 1 "${REPS:-1}"); do
  echo "load before run $r: $(uptime)"
  OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive} OMP_PROC_BIND=false "$exe" "$m" --threads 1,2 --csv "$build/bench/aero/diamond_${size}_history.csv" "$@"
done
echo "load after: $(uptime)"
