#!/usr/bin/env bash
# The GoogleTest suite and the fuzz target under AddressSanitizer and UndefinedBehaviorSanitizer (GCC),
# in ./build-asan: the whole suite, then its path-dependent part once per batch path this CPU can run;
# then the fuzz regressions, the corpus and a short random run. scripts/test.sh runs this after the
# main suite. Any sanitizer report fails it.
set -euo pipefail
cd "$(dirname "$0")/.."
# (float-cast-overflow is not part of GCC's -fsanitize=undefined: a NaN or out-of-range double converted
# to an integer)
sanitize="-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=undefined,float-cast-overflow -fno-omit-frame-pointer"
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPython3_EXECUTABLE=/usr/bin/python3 \
  -DPOLY4_BUILD_PYTHON=OFF -DPOLY4_BUILD_PERF=OFF -DPOLY4_BUILD_SAMPLES=OFF \
  -DCMAKE_CXX_FLAGS="$sanitize" -DCMAKE_EXE_LINKER_FLAGS="$sanitize" -DCMAKE_SHARED_LINKER_FLAGS="$sanitize" >/dev/null
cmake --build build-asan -j "$(nproc)" --target opencv_poly4_test poly4_fuzz_driver
# leaks are reported too; the third-party libraries' one-time allocations at exit are not ours
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
export LSAN_OPTIONS="suppressions=$PWD/test/fuzz/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# The whole suite under AUTO (the widest path, and the 4-lane one for small batches); on each path forced
# in turn the suite without the parts that do not depend on the path (the scalar E3Q3 solver, the
# refinements, the square tags) or only repeat, on many scenes, calls the other tests make (the
# accuracy and RANSAC studies): each path's kernels stay under the sanitizers through the batch, pose
# and solver tests, at a tenth of the suite's time.
path_independent='cases/Poly4_E3Q3_Case.*:Poly4_E3Q3.*:Poly4_RefineCeres.*:Poly4_SquareTag*'
studies='Poly4/Poly4_SolvePnP_Accuracy.*:Poly4/Poly4_NoiseComparison.*:Poly4/Poly4_PeerAccuracy.*:Poly4/Poly4_SolvePnPRansac_*'
echo "== sanitized GoogleTest suite, POLY4_BATCH_PATH=auto"
./build-asan/bin/opencv_poly4_test --gtest_brief=1
paths=(scalar simd128)
grep -qw avx2 /proc/cpuinfo && paths+=(avx2)
grep -qw avx512f /proc/cpuinfo && paths+=(avx512 avx512_256)
for path in "${paths[@]}"; do
  echo "== sanitized GoogleTest suite without the path-independent tests and the studies, POLY4_BATCH_PATH=$path"
  POLY4_BATCH_PATH=$path ./build-asan/bin/opencv_poly4_test --gtest_brief=1 --gtest_filter="-$path_independent:$studies"
done
echo "== sanitized fuzz target: regressions, corpus, 20000 random inputs"
# the sanitizers slow a call 10-30x: the time bound and the watchdog grow with them
export POLY4_FUZZ_SECONDS_PER_CALL=300 POLY4_FUZZ_WATCHDOG=600
# (and nothing on stderr: the library does not log)
: >build-asan/fuzz-stderr.txt
if ! ./build-asan/bin/poly4_fuzz_driver --quiet test/fuzz/regressions test/fuzz/corpus 2>>build-asan/fuzz-stderr.txt ||
   ! ./build-asan/bin/poly4_fuzz_driver --quiet --seed 20261218 --runs 20000 2>>build-asan/fuzz-stderr.txt ||
   [ -s build-asan/fuzz-stderr.txt ]; then
  echo "the sanitized fuzz target failed or wrote to stderr:"; head -60 build-asan/fuzz-stderr.txt; exit 1
fi
