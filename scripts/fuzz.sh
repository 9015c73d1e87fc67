#!/usr/bin/env bash
# Fuzzes the input readers with libFuzzer (clang, ASan + UBSan) for SECONDS each, one target
# at a time, at the lowest CPU priority. Builds only the readers and tests/fuzz into build-fuzz/.
# Usage: scripts/fuzz.sh [SECONDS=600] [TARGET...]   (targets: see tests/fuzz/CMakeLists.txt)
# FUZZ_NO_BUILD=1 runs the targets already built in build-fuzz/ (while another build runs there).
# Each target starts from its committed corpus (tests/fuzz/corpus/<target>, read only) and a
# working corpus build-fuzz/corpus/<target>; findings go to build-fuzz/findings/<target>/ and a
# line per target (executions, corpus size, findings) to build-fuzz/fuzz-report.txt. Copy a
# finding into tests/fuzz/corpus/<target>/ once it is fixed: CI replays it.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-600}"
shift || true
build="$root/build-fuzz"
san="-O1 -g -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=($(sed -n 's/^set(fuzz_targets \(.*\))$/\1/p' "$root/tests/fuzz/CMakeLists.txt"))
fi
if [ -z "${FUZZ_NO_BUILD:-}" ]; then
  bash "$root/scripts/install-deps.sh" --fuzz
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Sanitize -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    "${launcher[@]}" -DFLEXFLIGHT_BUILD_TESTS=OFF -DFLEXFLIGHT_BUILD_BENCH=OFF -DFLEXFLIGHT_FUZZ_TARGETS=ON \
    -DFLEXFLIGHT_FUZZ_ENGINE=libfuzzer "-DCMAKE_C_FLAGS=$san" "-DCMAKE_CXX_FLAGS=$san" \
    "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined" >/dev/null
  cmake --build "$build" -j 2 --target $(printf 'fuzz_%s ' "${targets[@]}")
fi
export ASAN_OPTIONS="abort_on_error=1:detect_leaks=1" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
report="$build/fuzz-report.txt"
for t in "${targets[@]}"; do
  work="$build/corpus/$t" findings="$build/findings/$t"
  mkdir -p "$work" "$findings"
  log="$build/fuzz-$t.log"
  # -timeout (wall clock, FUZZ_TIMEOUT s, default 60: at nice 19 on a busy machine an input can
  # wait seconds for the CPU; reproduce a timeout before calling it a finding) and
  # -rss_limit_mb: an input that takes that long or needs 2 GB is a finding.
  set +e
  nice -n 19 "$build/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout="${FUZZ_TIMEOUT:-60}" -rss_limit_mb=2048 \
    -max_len=16384 \
    -print_final_stats=1 -artifact_prefix="$findings/" "$work" "$root/tests/fuzz/corpus/$t" >"$log" 2>&1
  rc=$?
  set -e
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  # crash-, leak-, timeout-, oom- files are findings; slow-unit- files only notes.
  found=$(find "$findings" -type f ! -name 'slow-unit-*' | wc -l)
  slow=$(find "$findings" -type f -name 'slow-unit-*' | wc -l)
  line="$(date -u +%FT%TZ) $t: ${seconds} s, ${execs:-?} executions, corpus $(ls "$work" | wc -l) files, exit $rc, findings $found (slow units $slow)"
  echo "$line" | tee -a "$report"
done
