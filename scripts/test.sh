#!/usr/bin/env bash
# Set-up command 2: install the Debian packages, build everything, run the whole test
# suite; then rebuild the tests with AddressSanitizer + UndefinedBehaviorSanitizer and
# run the fast tests again under them.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
jobs="$(nproc)"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$jobs"
# PoCL and Mesa are installed above: the real-time (gpu) tests must run, not skip.
OCULAR_REQUIRE_GPU=1 ctest --test-dir build --output-on-failure -j"$jobs"
if [ "${OCULAR_SKIP_SANITIZER:-0}" != "1" ]; then
  # -O1 -g1 (line tables: stack traces keep file and line): the instrumented OpenVDB and
  # gemmi templates compile about a third faster than at -O2 -g (the build dominates CI).
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
    -DOCULAR_SANITIZE=ON -DOCULAR_BUILD_BENCH=OFF
  # Only what the fast tests need (the gpu tests run above, against PoCL and llvmpipe).
  # One executable per room and label (tests/CMakeLists.txt): <room>_fast_tests.
  fast_tests=$(for f in tests/*/*_test.cpp; do
                 case "$f" in *_gpu_test.cpp|*_slow_test.cpp) ;; *) r=${f#tests/}; echo "${r%%/*}_fast_tests" ;; esac
               done | sort -u)
  cmake --build build-asan -j"$jobs" --target ocular $fast_tests
  # Embree and TBB are not instrumented; leak checks would report their allocators.
  ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir build-asan --output-on-failure -j"$jobs" -L fast
fi
# libFuzzer targets (tests/fuzz/README.md): clang, only the common libraries, a few seconds
# of fuzzing per target over its seeds and regression inputs; any finding fails.
cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++-14 -DOCULAR_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build-fuzz -j"$jobs"
ctest --test-dir build-fuzz -L fuzz --output-on-failure -j"$jobs"
