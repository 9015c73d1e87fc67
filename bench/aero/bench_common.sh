# Sourced by the aero benchmark scripts (POSIX sh): the driver, the mesh, the machine.

# bench_exe <script name> <build dir> <target>: path of the built driver, or a message naming the
# build command and exit 1.
bench_exe() {
  exe="$2/bench/aero/$3"
  [ -x "$exe" ] || { echo "$1: $exe missing: cmake --build $2 --target $3" >&2; exit 1; }
}

# bench_mesh <build dir> <geo> <name> <hb> <hf>: $m = <build>/bench/aero/meshes/<name>.msh, made
# by gmsh (MSH 4.1, binary) with the given surface and far-field sizes unless it exists.
bench_mesh() {
  mkdir -p "$1/bench/aero/meshes"
  m="$1/bench/aero/meshes/$3.msh"
  [ -f "$m" ] || gmsh -3 "$2" -setnumber hb "$4" -setnumber hf "$5" -format msh41 -bin -o "$m" > "$m.log"
}

bench_machine() {
  echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
}
