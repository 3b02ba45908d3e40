#!/usr/bin/env bash
# Builds and runs the benchmarks (perf/), prints one table with ratios, and draws build/perf/perf.png.
# Extra arguments go to the benchmark binary, e.g. --benchmark_filter=P4PBatch.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
bash scripts/build.sh
mkdir -p build/perf
./build/bin/opencv_poly4_perf --benchmark_out=build/perf/results.json --benchmark_out_format=json "$@" >/dev/null
/usr/bin/python3 perf/perf_table.py build/perf/results.json --png build/perf/perf.png
