#!/usr/bin/env bash
# A long fuzz campaign of the target in test/fuzz (not part of the test command).
#   test/fuzz/run_campaign.sh libfuzzer SECONDS   clang 14 + libFuzzer, ASan and UBSan (installs clang-14),
#                                                  in ./build-fuzz, corpus in ./build-fuzz/corpus (seeded
#                                                  from test/fuzz/corpus); findings in ./build-fuzz/findings
#   test/fuzz/run_campaign.sh random SECONDS      the random driver of the sanitized build (./build-asan,
#                                                  scripts/sanitize.sh makes it), one seed per core
# It prints the executions, the coverage (libFuzzer's cov/ft) and the findings; doc/reliability.md
# holds the campaigns run so far.
set -euo pipefail
cd "$(dirname "$0")/../.."
mode=${1:-random}
seconds=${2:-600}
case "$mode" in
  libfuzzer)
    command -v clang++-14 >/dev/null || { apt-get update -qq && apt-get install -y -qq --no-install-recommends clang-14; }
    flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
    cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 \
      -DPOLY4_BUILD_PYTHON=OFF -DPOLY4_BUILD_PERF=OFF -DPOLY4_BUILD_SAMPLES=OFF -DPOLY4_LIBFUZZER=ON \
      -DCMAKE_CXX_FLAGS="$flags -fsanitize=fuzzer-no-link" -DCMAKE_EXE_LINKER_FLAGS="$flags" \
      -DCMAKE_SHARED_LINKER_FLAGS="$flags" >/dev/null
    cmake --build build-fuzz -j "$(nproc)" --target poly4_fuzz_libfuzzer
    mkdir -p build-fuzz/corpus build-fuzz/findings
    cp -n test/fuzz/corpus/* test/fuzz/regressions/* build-fuzz/corpus/ 2>/dev/null || true
    ASAN_OPTIONS="detect_leaks=0" ./build-fuzz/bin/poly4_fuzz_libfuzzer build-fuzz/corpus \
      -max_total_time="$seconds" -max_len=4096 -timeout=60 -rss_limit_mb=4096 -jobs="$(nproc)" -workers="$(nproc)" \
      -artifact_prefix=build-fuzz/findings/ -print_final_stats=1 2>&1 | grep -E "DONE|stat::|cov:|ERROR|SUMMARY" | tail -20
    echo "findings: $(ls build-fuzz/findings | wc -l) (build-fuzz/findings)"
    ;;
  random)
    [ -x build-asan/bin/poly4_fuzz_driver ] || bash scripts/sanitize.sh
    export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
    export LSAN_OPTIONS="suppressions=$PWD/test/fuzz/lsan.supp:print_suppressions=0"
    mkdir -p build-asan/findings
    pids=()
    for seed in $(seq 1 "$(nproc)"); do
      (cd build-asan/findings && ../bin/poly4_fuzz_driver --quiet --seed "$((RANDOM * 1000 + seed))" --seconds "$seconds") &
      pids+=($!)
    done
    status=0
    for p in "${pids[@]}"; do wait "$p" || status=1; done
    echo "findings: $(ls build-asan/findings | wc -l) (build-asan/findings)"
    exit $status
    ;;
  *) echo "usage: $0 libfuzzer|random SECONDS" >&2; exit 2 ;;
esac
