#!/usr/bin/env bash
# Builds everything with AddressSanitizer and UndefinedBehaviorSanitizer in its own build folder
# and runs the test suite under them (at the lowest CPU priority):
#
#   bash scripts/sanitize.sh [--configure-only] [CTEST_REGEX]
#
# With clang (Debian's clang-14) the folder is build-fuzz and also builds the libFuzzer harnesses
# (HYDROBEM_FUZZ, scripts/fuzz.sh), one build serving both; without clang it is build-sanitize
# with gcc. UB aborts the test that triggers it (-fno-sanitize-recover=undefined); leaks fail it
# too (LeakSanitizer). CTEST_REGEX limits the tests run (ctest -R), e.g. "Gdf|Wamit|RunFile".
set -euo pipefail
cd "$(dirname "$0")/.."
configure_only=0
if [[ ${1:-} == --configure-only ]]; then configure_only=1; shift; fi
regex=${1:-}
bash scripts/setup.sh

if command -v clang++-14 > /dev/null; then
  dir=build-fuzz
  compiler=(-DCMAKE_CXX_COMPILER=clang++-14 -DHYDROBEM_FUZZ=ON)
else
  dir=build-sanitize
  compiler=(-DCMAKE_CXX_COMPILER=g++)
fi
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
if [[ ! -f $dir/build.ninja ]]; then
  nice -n 19 cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "${compiler[@]}" \
    "${launcher[@]}" -DHYDROBEM_SANITIZE=address,undefined -DHYDROBEM_BUILD_BENCH=OFF > /dev/null
fi
[[ $configure_only -eq 0 ]] || exit 0

nice -n 19 cmake --build "$dir" -j "$(nproc)"
export ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=suppressions=$PWD/tests/fuzz/lsan.supp  # leaks in assimp, not ours
nice -n 19 ctest --test-dir "$dir" --output-on-failure -j "$(nproc)" --timeout 3600 ${regex:+-R "$regex"}
