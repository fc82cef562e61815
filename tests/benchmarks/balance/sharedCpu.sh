#!/usr/bin/env bash
# How the loops' parts (solver/core/ThreadBalance.h) cope with one CPU shared with another
# program: runs a case on two threads, the OpenMP threads bound to CPUs 0 and 1, while a
# busy loop runs on CPU 1, for each keelson-batch given, alternating, ROUNDS times; prints
# each run's wall time and the parts its log reports. Build a second keelson-batch with
# kStep = 0 in solver/core/ThreadBalance.cpp to compare against equal parts.
#
#   tests/benchmarks/balance/sharedCpu.sh ROUNDS CASE.json KEELSON_BATCH [KEELSON_BATCH ...]
set -euo pipefail
if [ $# -lt 3 ]; then
    sed -n '2,8p' "$0" >&2
    exit 2
fi
rounds=$1
case_file=$2
shift 2
if [ "$(nproc)" -lt 2 ]; then
    echo "sharedCpu.sh: needs two CPUs, this machine has $(nproc)" >&2
    exit 2
fi
results=$(mktemp -d)
taskset -c 1 sh -c 'while :; do :; done' &
hog=$!
trap 'kill $hog 2>/dev/null; rm -rf "$results"' EXIT
sleep 1
for ((r = 1; r <= rounds; r++)); do
    for batch in "$@"; do
        line=$(OMP_PROC_BIND=true OMP_PLACES='{0},{1}' OMP_NUM_THREADS=2 \
            "$batch" run "$case_file" --threads 2 --results "$results/run" 2>&1 | grep -E '^finished|^stopped' || true)
        echo "round $r $batch: ${line:-no result (see its log)}"
    done
done
