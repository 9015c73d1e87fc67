#!/usr/bin/env bash
# The main job: install, build, package the FMUs, and run the default scenario through the
# bundled master: the flexible wing of examples/flexible_wing (structure, flight and aero FMUs in
# a closed loop, piston theory, 2 s). Prints the run's summary (tip deflection, modal
# coordinates, loads: final value and min .. max); writes build/default-run/results.csv,
# results.png and summary.json.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/build.sh"
"$root/build/bin/flexflight" run "$root/examples/flexible_wing/wing.ssd" --out "$root/build/default-run"
cat <<TXT
structure.monitor[1].dz is the wing-tip deflection (m, body z down: negative is up), eta[k] the
modal coordinates, F_aero/M_aero the aerodynamic loads on the model (body axes, about the pivot
O_b), Q[k] the generalized forces; examples/flexible_wing/wing.ssd describes the case.
FMUs: $root/build/fmus/*.fmu    results: $root/build/default-run/
TXT
