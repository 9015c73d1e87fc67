#!/bin/bash
# Usage: bench/aero/run_drag_study.sh <build dir> [openfoam|core|all] [sizes...]
# Drag accuracy against cost (issue 12): the M 2 diamond half wing of ../shared/bench/diamond-wing-m2
# on a mesh sequence of one geometry (wing.geo; cell size h_body and h_far scaled by 2^(1/3) per
# level, so each level has about twice the tetrahedra), solved by OpenFOAM's rhoCentralFoam (serial,
# the peer case as given, endTime 1.25: it stops with a floating-point exception near t = 1.7) and by
# this core (bench/aero/aero_diamond_wing, 1 thread). Each run is timed by /usr/bin/time -v: the
# machine is shared, so CPU time (user + sys) is the cost, and the load averages are written beside
# it. Results go to <build>/drag/drag_<solver>.csv (one row a run); bench/aero/drag_study.py
# extrapolates (Richardson) and plots.
# Sizes: 6k 12k 25k 50k 100k 200k 400k 772k (default openfoam: 12k 25k 50k 100k; core: all), named
# by the wing's tetrahedra. The core's mesh family is FAMILY=wing (default), wing-edges (the same
# geometry with edge_refine.geo), slab or slab-edges (the 2D section, diamond_slab.geo: exact
# shock-expansion drag); CORE_OPTS and GMSH_OPTS (e.g. "-setnumber he 0.004") pass options on,
# TAG names a variant's log, DRAG_OUT replaces <build>/drag. Fx is the drag with the reconstructed
# wall pressure (the driver's default), Fx_nodal with the nodal one (WallPressure, solver.hpp).
set -e
build=${1:?usage: run_drag_study.sh <build dir> [openfoam|core|all] [sizes...]}
which=${2:-all}
[ $# -ge 2 ] && shift 2 || shift $#
here=$(cd "$(dirname "$0")" && pwd)
case_dir=${DIAMOND_CASE:-$here/../../../shared/bench/diamond-wing-m2}
geo="$case_dir/wing.geo"
[ -f "$geo" ] || { echo "run_drag_study.sh: $geo not found; set DIAMOND_CASE=<folder with wing.geo>" >&2; exit 1; }
out=${DRAG_OUT:-$(cd "$build" && pwd)/drag}
mkdir -p "$out/meshes"

sizes_of() { # h_body h_far for a size name
  case $1 in
    6k) echo 0.05 0.2 ;; 12k) echo 0.0397 0.159 ;; 25k) echo 0.0315 0.126 ;; 50k) echo 0.025 0.1 ;;
    100k) echo 0.0198 0.079 ;; 200k) echo 0.015 0.065 ;; 400k) echo 0.0125 0.05 ;;
    772k) echo 0.0095 0.04 ;;
    *) echo "run_drag_study.sh: size '$1' unknown (6k 12k 25k 50k 100k 200k 400k 772k)" >&2; return 2 ;;
  esac
}
geo_of() { # mesh family -> .geo: wing (the peer's), slab (its 2D section), *-edges (edge-refined)
  case $1 in
    wing) echo "$geo" ;;
    slab) echo "$here/diamond_slab.geo" ;;
    wing-edges | slab-edges)
      local g="$out/meshes/$1.geo" base
      base=$(geo_of "${1%-edges}")
      printf 'Include "%s";\nInclude "%s";\n' "$base" "$here/edge_refine.geo" > "$g"
      echo "$g" ;;
    *) echo "run_drag_study.sh: mesh family '$1' unknown" >&2; return 2 ;;
  esac
}
mesh() { # $1 size, $2 format (msh22 for gmshToFoam, msh41 for the core) -> path; family $FAMILY
  local fam=${FAMILY:-wing} hb hf g
  read -r hb hf < <(sizes_of "$1")
  g=$(geo_of "$fam")
  local m="$out/meshes/${fam}_$1_$2.msh"
  [ -f "$m" ] || gmsh -3 "$g" -setnumber hb "$hb" -setnumber hf "$hf" $GMSH_OPTS -format "$2" -o "$m" > "$m.log" 2>&1
  echo "$m"
}
cpu_of() { # user+sys seconds and peak RSS kB from a /usr/bin/time -v log
  awk -F': ' '/User time/{u=$2} /System time/{s=$2} /Maximum resident/{r=$2} END{printf "%.2f,%d", u+s, r}' "$1"
}
load() { cut -d' ' -f1-3 /proc/loadavg | tr ' ' '/'; }

run_openfoam() { # $1 size
  export WM_PROJECT_DIR=/usr/share/openfoam
  local s=$1 fam=${FAMILY:-wing} c m sym=symmetryPlane
  c="$out/of_$1"
  [ "$fam" = wing ] || c="$out/of_${fam}_$1"
  m=$(mesh "$s" msh22)
  rm -rf "$c"; cp -r "$case_dir/openfoam-case" "$c"; chmod -R u+w "$c"
  # The slab's symmetry patch is two parallel planes: OpenFOAM's generic symmetry, not symmetryPlane.
  case $fam in slab*) sym=symmetry ;; esac
  (cd "$c" && gmshToFoam "$m" > log.gmshToFoam 2>&1 &&
     foamDictionary constant/polyMesh/boundary -entry entry0/body/type -set wall > /dev/null &&
     foamDictionary constant/polyMesh/boundary -entry entry0/symmetry/type -set $sym > /dev/null &&
     for f in p U T; do foamDictionary 0/$f -entry boundaryField/symmetry/type -set $sym > /dev/null; done)
  local cells l0 l1 v
  cells=$(awk '/note/{for(i=1;i<=NF;i++) if($i ~ /^nCells:/){sub("nCells:","",$i); print $i}}' "$c/constant/polyMesh/owner")
  l0=$(load)
  (cd "$c" && /usr/bin/time -v -o time.log nice -n 5 rhoCentralFoam > log.rhoCentralFoam 2>&1) || true
  l1=$(load)
  local f="$c/postProcessing/forces/0/force.dat" steps v
  v=$(awk '/^Build/{print $3; exit}' "$c/log.rhoCentralFoam")
  steps=$(grep -c '^Time = ' "$c/log.rhoCentralFoam" || true)
  # Fx at the end (t = 1.25) and its spread over t in [1.05, 1.25] (settled, README)
  read -r fx spread tend < <(awk '!/^#/{gsub(/[()]/," "); t=$1; x=$2; if (t>=1.05){ if(n==0||x<lo)lo=x; if(n==0||x>hi)hi=x; n++} last=x; tl=t}
                               END{printf "%.6e %.2e %g\n", last, hi-lo, tl}' "$f")
  echo "openfoam,$fam,$s,$cells,$((5 * cells)),$fx,$spread,$steps,$(cpu_of "$c/time.log"),$l0,$l1,$(date -u +%FT%TZ),rhoCentralFoam $v endTime 1.25 maxCo 0.5 t_end $tend" >> "$out/drag_openfoam.csv"
  tail -1 "$out/drag_openfoam.csv"
}

run_core() { # $1 size
  local s=$1 m exe="$build/bench/aero/aero_diamond_wing" l0 l1 fam=${FAMILY:-wing}
  local log="$out/core_${fam}_$1${TAG:+_$TAG}.log"
  [ -x "$exe" ] || { echo "run_drag_study.sh: $exe missing: cmake --build $build --target aero_diamond_wing" >&2; exit 1; }
  m=$(mesh "$s" msh41)
  l0=$(load)
  OMP_WAIT_POLICY=passive /usr/bin/time -v -o "$log.time" "$exe" "$m" --threads 1 --wall-csv "${log%.log}_wall.csv" \
    $CORE_OPTS > "$log" 2>&1
  l1=$(load)
  # the driver's summary line: nodes, tets, settled Fx
  local nodes tets fx its fx_nodal
  its=$(awk '/^threads 1:/{print $6; exit}' "$log")
  nodes=$(awk '/^mesh /{for(i=1;i<=NF;i++) if($i ~ /^nodes/){print $(i-1); exit}}' "$log")
  tets=$(awk '/^mesh /{for(i=1;i<=NF;i++) if($i ~ /^cells/){print $(i-1); exit}}' "$log")
  fx=$(awk '/drag Fx =/{print $4; exit}' "$log")
  fx_nodal=$(awk '/wall pressure: nodal Fx =/{sub(",", "", $6); print $6; exit}' "$log")
  echo "core,$fam,$s,$tets,$nodes,$((5 * nodes)),$fx,$fx_nodal,$its,$(cpu_of "$log.time"),$l0,$l1,$(date -u +%FT%TZ),aero_diamond_wing $(git -C "$here" rev-parse --short HEAD) $CORE_OPTS $GMSH_OPTS" >> "$out/drag_core.csv"
  tail -1 "$out/drag_core.csv"
}

[ -f "$out/drag_openfoam.csv" ] || echo "solver,family,size,cells,unknowns,Fx,Fx_spread_t1.05_1.25,steps,cpu_s,peak_rss_kB,load_before,load_after,date,command" > "$out/drag_openfoam.csv"
[ -f "$out/drag_core.csv" ] || echo "solver,family,size,cells,control_volumes,unknowns,Fx,Fx_nodal,iterations,cpu_s,peak_rss_kB,load_before,load_after,date,command" > "$out/drag_core.csv"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'); gmsh $(gmsh --version 2>&1)"
case $which in
  openfoam) for s in ${@:-12k 25k 50k 100k}; do run_openfoam "$s"; done ;;
  core) for s in ${@:-12k 25k 50k 100k 200k 400k 772k}; do run_core "$s"; done ;;
  all) for s in ${@:-12k 25k 50k 100k}; do run_openfoam "$s"; run_core "$s"; done ;;
  *) echo "run_drag_study.sh: '$which' unknown: openfoam, core or all" >&2; exit 2 ;;
esac
