#!/usr/bin/env bash
# Benchmark (issue 3, "Performance"): Keelson against interFoam (OpenFOAM v1912) on the
# identical 36,288-cell mesh, the laminar damBreak tutorial with every in-plane block count
# x4, meshed by OpenFOAM's blockMesh and read unchanged by Keelson. Tutorial settings
# (1 outer corrector, 3 pressure correctors, maxCo 1, its tolerances), 0.2 s of flow,
# one run after the other: interFoam on one core, Keelson with 1 and with 2 threads.
# Prints time steps, wall and CPU time, cell-steps per second, peak memory, the front
# position at 0.2 s, and the ratios to interFoam.
#
#   KEELSON_BATCH=/path/to/keelson-batch tests/benchmarks/damBreakVsInterFoam.sh [WORKDIR]
#
# WORKDIR keeps the cases, logs and results (default: a new temporary folder).
# BENCH_FACTOR (default 4) and BENCH_END_TIME (default 0.2) change the size and length.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/damBreakCommon.sh"

work=${1:-$(mktemp -d "${TMPDIR:-/tmp}/keelson-dambreak-bench.XXXXXX")}
factor=${BENCH_FACTOR:-4}
end=${BENCH_END_TIME:-0.2}
# The tutorial's write interval, written by both codes.
write=0.05
batch=$(find_keelson_batch)
mkdir -p "$work"
work=$(cd "$work" && pwd)

install_peer
source_foam
make_foam_case "$work/interFoam" "$factor" "$end" "$write"

mkdir -p "$work/keelson"
python3 "$DAMBREAK_TOOL" keelson-case "$work/interFoam" "$work/keelson/damBreak.json" >&2

LOAD_LOG="$work/load.txt"
: >"$LOAD_LOG"
timed interFoam "$work/interFoam" interFoam
timed keelson1 "$work/keelson" env OMP_NUM_THREADS=1 "$batch" run damBreak.json \
    --threads 1 --results "$work/keelson/results1"
timed keelson2 "$work/keelson" env OMP_NUM_THREADS=2 "$batch" run damBreak.json \
    --threads 2 --results "$work/keelson/results2"

python3 "$DAMBREAK_TOOL" report --case "$work/interFoam" --at "$end" \
    --interfoam-time "$work/interFoam/time.interFoam" \
    --interfoam-log "$work/interFoam/log.interFoam" \
    --keelson "Keelson,1,$work/keelson/results1,$work/keelson/time.keelson1" \
    --keelson "Keelson,2,$work/keelson/results2,$work/keelson/time.keelson2"
echo
cat "$LOAD_LOG"
echo "cases, logs and results: $work"
