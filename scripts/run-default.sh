#!/usr/bin/env bash
# The main job: install, build, package the FMUs, and run the default scenario through the
# bundled master. Prints a summary; writes build/default-run/results.csv and results.png.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/build.sh"
"$root/build/bin/flexflight" run "$root/examples/flight/default.ssd" --out "$root/build/default-run"
echo "FMUs: $root/build/fmus/*.fmu    results: $root/build/default-run/"
