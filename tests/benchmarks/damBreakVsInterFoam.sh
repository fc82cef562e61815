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
# BENCH_FACTOR (default 4) and BENCH_END_TIME (default 0.2) change the size and length;
# BENCH_DEPTH_CELLS=N (default 1) makes the case 3D, N cells deep with walls for the front
# and back (the front and gauges are then measured as the 2D measures would, over the
# cells the measuring lines cross at any depth);
# BENCH_REPEATS (default 1) runs Keelson on 1 and 2 threads that many times, alternating,
# and prints the median of the 2-thread speed-ups over the 1-thread run just before each.
# BENCH_PEER_RANKS=2 also runs interFoam on two MPI ranks (decomposePar, simple 2 x 1)
# right after its serial run and prints its own speed-up: how much two cores of this
# machine give the peer on the same case.
# BENCH_ONE_THREAD_CPUS (default: none) pins the one-thread run of pair k to the k-th of
# these CPUs in turn (e.g. "0 1"), and the report adds each CPU's one-thread times and the
# speed-ups against the faster CPU's median: an unpinned one-thread run lands on whichever
# CPU the scheduler picks, and on this machine one is at times 1.1-1.4x slower than the
# other for the solver's memory-bound loops.
# Before each pair of Keelson runs, keelson-cpu-speeds (BENCH_CPU_SPEEDS, default: the one
# in the build that keelson-batch comes from, if built) times each CPU alone and prints how
# much slower the slowest is, on a chain of arithmetic and on sweeps of lists that live in
# the caches, and the most all CPUs together can do against the fastest alone on the
# sweeps: on a virtual machine one CPU is at times much slower than the other, which
# bounds what a run on two threads can gain over one on the faster CPU.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/damBreakCommon.sh"

work=${1:-$(mktemp -d "${TMPDIR:-/tmp}/keelson-dambreak-bench.XXXXXX")}
factor=${BENCH_FACTOR:-4}
depth=${BENCH_DEPTH_CELLS:-1}
end=${BENCH_END_TIME:-0.2}
repeats=${BENCH_REPEATS:-1}
read -r -a one_thread_cpus <<<"${BENCH_ONE_THREAD_CPUS:-}"
peer_ranks=${BENCH_PEER_RANKS:-1}
# The tutorial's write interval, written by both codes.
write=0.05
batch=$(find_keelson_batch)
[[ "$peer_ranks" == 1 || "$peer_ranks" == 2 ]] ||
    die "BENCH_PEER_RANKS must be 1 or 2, not $peer_ranks"
mkdir -p "$work"
work=$(cd "$work" && pwd)

install_peer
source_foam
make_foam_case "$work/interFoam" "$factor" "$end" "$write" "$depth"

mkdir -p "$work/keelson"
python3 "$DAMBREAK_TOOL" keelson-case "$work/interFoam" "$work/keelson/damBreak.json" >&2

LOAD_LOG="$work/load.txt"
: >"$LOAD_LOG"
timed interFoam "$work/interFoam" interFoam
if [[ "$peer_ranks" == 2 ]]; then
    decompose_foam_case "$work/interFoam" 2
    timed interFoam-2ranks "$work/interFoam" \
        mpirun --allow-run-as-root -np 2 interFoam -parallel
fi
cpu_speeds=${BENCH_CPU_SPEEDS:-$(dirname "$batch")/../tests/benchmarks/keelson-cpu-speeds}
keelson_runs=()
for ((k = 1; k <= repeats; k++)); do
    if [[ -x "$cpu_speeds" ]]; then
        echo "before pair $k: $("$cpu_speeds" 3 | tail -n 1)" >>"$LOAD_LOG"
    fi
    for threads in 1 2; do
        name=keelson$threads-$k
        label=Keelson
        pin=()
        if [[ "$threads" == 1 && ${#one_thread_cpus[@]} -gt 0 ]]; then
            cpu=${one_thread_cpus[$(((k - 1) % ${#one_thread_cpus[@]}))]}
            label=Keelson@$cpu
            pin=(taskset -c "$cpu")
        fi
        timed "$name" "$work/keelson" env OMP_NUM_THREADS=$threads "${pin[@]}" "$batch" \
            run damBreak.json --threads "$threads" --results "$work/keelson/results$threads-$k"
        keelson_runs+=(--keelson "$label,$threads,$work/keelson/results$threads-$k,$work/keelson/time.$name")
    done
done

python3 "$DAMBREAK_TOOL" report --case "$work/interFoam" --at "$end" \
    --interfoam-time "$work/interFoam/time.interFoam" \
    --interfoam-log "$work/interFoam/log.interFoam" \
    "${keelson_runs[@]}"
if [[ "$peer_ranks" == 2 ]]; then
    python3 "$DAMBREAK_TOOL" peer-scaling --serial "$work/interFoam/time.interFoam" \
        --parallel "$work/interFoam/time.interFoam-2ranks"
fi
echo
cat "$LOAD_LOG"
echo "cases, logs and results: $work"
