#!/usr/bin/env bash
# Installs, builds and runs the whole test suite (unit, FMI conformance, integration).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# The fuzz corpora are replayed under ASan + UBSan (tests/fuzz, ctest fuzz.replay.*).
bash "$root/scripts/build.sh" -DFLEXFLIGHT_SANITIZER_REPLAY=ON
ctest --test-dir "$root/build" --output-on-failure -j "$(nproc)" --timeout 600
