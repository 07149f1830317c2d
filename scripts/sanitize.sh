#!/usr/bin/env bash
# Builds everything with AddressSanitizer and UndefinedBehaviorSanitizer in its own build folder
# and runs the test suite under them (at the lowest CPU priority):
#
#   bash scripts/sanitize.sh [--configure-only] [--programs "PROGRAM ..."] [CTEST_REGEX]
#
# With clang (Debian's clang-14) the folder is build-fuzz and also builds the libFuzzer harnesses
# (HYDROBEM_FUZZ, scripts/fuzz.sh), one build serving both; without clang it is build-sanitize
# with gcc. UB aborts the test that triggers it (-fno-sanitize-recover=undefined); leaks fail it
# too (LeakSanitizer). CTEST_REGEX limits the tests run (ctest -R), e.g. "Gdf|Wamit|RunFile".
# --programs builds only the test programs named (and what they link) and runs only their tests
# (ctest -L, each program's label): CI's subset is --programs "core_tests meshes_tests rao_tests",
# the readers; their tests of the hydrobem program skip when it is not built.
set -euo pipefail
cd "$(dirname "$0")/.."
configure_only=0
programs=()
while [[ $# -gt 0 ]]; do
  case $1 in
    --configure-only) configure_only=1; shift ;;
    --programs) read -r -a programs <<< "$2"; shift 2 ;;
    *) break ;;
  esac
done
regex=${1:-}
bash scripts/setup.sh

# HYDROBEM_SANITIZE_CXX=g++ (or clang++-14) overrides the choice of compiler.
cxx=${HYDROBEM_SANITIZE_CXX:-}
if [[ -z $cxx ]]; then
  if command -v clang++-14 > /dev/null; then cxx=clang++-14; else cxx=g++; fi
fi
if [[ $cxx == clang* ]]; then
  dir=build-fuzz
  compiler=(-DCMAKE_CXX_COMPILER="$cxx" -DHYDROBEM_FUZZ=ON)
else
  dir=build-sanitize
  compiler=(-DCMAKE_CXX_COMPILER="$cxx")
fi
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# Without the Python module: loaded into an unsanitized python it would need the sanitizer
# runtime preloaded; its tests check the binding, the C++ under it is tested here directly.
# -O1 -g1 (line tables only), as the sanitizers' and libFuzzer's documentation suggest: the
# stack traces keep file and line, and the build takes half the time of -O2 -g (measured on
# panel/gmres.cpp with gcc 12: 8.4 s against 17.3 s of CPU).
if [[ ! -f $dir/build.ninja ]]; then
  nice -n 19 cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "${compiler[@]}" \
    "${launcher[@]}" -DHYDROBEM_SANITIZE=address,undefined -DHYDROBEM_BUILD_BENCH=OFF \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DHYDROBEM_BUILD_PYTHON=OFF > /dev/null
fi
[[ $configure_only -eq 0 ]] || exit 0

labels=()
if ((${#programs[@]})); then
  nice -n 19 cmake --build "$dir" -j "$(nproc)" --target "${programs[@]}"
  labels=(-L "^($(IFS='|'; echo "${programs[*]}"))\$")
else
  nice -n 19 cmake --build "$dir" -j "$(nproc)"
fi
export ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=suppressions=$PWD/tests/fuzz/lsan.supp  # leaks in assimp, not ours
nice -n 19 ctest --test-dir "$dir" --output-on-failure -j "$(nproc)" --timeout 3600 "${labels[@]}" \
  ${regex:+-R "$regex"}
