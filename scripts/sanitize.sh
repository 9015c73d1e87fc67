#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UBSan (opt-in, not CI: about 30 minutes of build
# and 45 of tests on 2 cores). Builds into build-san/ (-O1 -g, -fno-sanitize-recover=undefined)
# and runs ctest with the options below; extra arguments go to ctest (e.g. -R aero).
# LeakSanitizer needs the slow unwinder to see through dlopen (an FMU's libraries) and the
# suppressions of tests/sanitizer/lsan.supp (a libgomp initializer, not the project's code).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/install-deps.sh"
san="-O1 -g -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
gen=()
if [ ! -f "$root/build-san/CMakeCache.txt" ] && command -v ninja >/dev/null; then gen=(-G Ninja); fi
cmake -S "$root" -B "$root/build-san" "${gen[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO= -DCMAKE_C_FLAGS_RELWITHDEBINFO= \
  "-DCMAKE_CXX_FLAGS=$san" "-DCMAKE_C_FLAGS=$san" \
  -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined -DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=address,undefined
cmake --build "$root/build-san" -j "$(nproc)"
export ASAN_OPTIONS=detect_leaks=1:fast_unwind_on_malloc=0
export LSAN_OPTIONS="suppressions=$root/tests/sanitizer/lsan.supp"
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir "$root/build-san" --output-on-failure -j "$(nproc)" --timeout 1500 "$@"
