#!/usr/bin/env bash
# Water entry of a sphere (issue 6, the reference study's case): runs the cases of
# resources/cases/waterEntry/ one after the other on one thread — the adaptive-step
# reference run and the fixed steps of the time-step study — checks them (analyse.py: free
# fall until contact, the impact peak, floating half submerged at the end, the histories
# converging as the step shrinks) and draws the displacement and force histories (PNG).
#
#   run.sh [--keelson-batch PATH] [--output DIR] [--steps "1e-2 5e-3 1e-3 5e-4"] [--no-run]
#
# --no-run checks and draws the results already in DIR (e.g. runs made two at a time).
# Exit status: 0 when every check holds, 1 when one does not, 2 on bad input or a failed
# run or figure.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source_dir="$(cd "$here/../../.." && pwd)"
cases="$source_dir/resources/cases/waterEntry"
batch="$(command -v keelson-batch || true)"
output="$PWD/waterEntry-results"
steps="1e-2 5e-3 1e-3 5e-4"
run_cases=yes

usage() { sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
while [ $# -gt 0 ]; do
    case "$1" in
        --keelson-batch) batch="$2"; shift 2 ;;
        --output) output="$2"; shift 2 ;;
        --steps) steps="$2"; shift 2 ;;
        --no-run) run_cases=no; shift ;;
        -h|--help) usage ;;
        *) echo "run.sh: unknown argument '$1'" >&2; usage ;;
    esac
done
if [ -z "$batch" ] || [ ! -x "$batch" ]; then
    echo "run.sh: keelson-batch not found; pass --keelson-batch PATH" >&2; exit 2
fi
mkdir -p "$output"
export OMP_NUM_THREADS=1

runs="waterEntry"
for s in $steps; do runs="$runs waterEntry-dt$s"; done
for run in $runs; do
    [ "$run_cases" = yes ] || break
    case_file="$cases/$run.json"
    [ -r "$case_file" ] || { echo "run.sh: no case $case_file" >&2; exit 2; }
    rm -rf "${output:?}/$run"
    echo "run.sh: running $run, log in $output/$run.log" >&2
    start=$(date +%s.%N)
    if ! "$batch" run "$case_file" --threads 1 --results "$output/$run" > "$output/$run.log" 2>&1
    then
        echo "run.sh: the $run run failed; the end of its log:" >&2
        tail -n 20 "$output/$run.log" >&2
        exit 2
    fi
    awk -v m="$run" -v a="$start" -v b="$(date +%s.%N)" \
        'BEGIN { printf "run.sh: %s took %.1f s wall\n", m, b - a }' >&2
done

status=0
step_runs=""
for s in $steps; do step_runs="$step_runs waterEntry-dt$s"; done
python3 "$here/analyse.py" --results "$output" --reference waterEntry --steps $step_runs \
    | tee "$output/summary.txt" || status=${PIPESTATUS[0]}
[ "$status" -le 1 ] || exit 2

# Figures: each run's displacement and force against the reference run (the free fall
# z0 - g t^2/2 until contact for the reference run itself).
draw() {  # run, y column, reference CSV, reference label, file, title, y label
    local folder="$output/$1/figures-check"
    "$batch" render "$output/$1" --output "$folder" \
        --figure "kind=comparison,computed=history.csv,x=t,y=$2,label=$1,reference=$3,refx=t,refy=$2,reflabel=$4,xlabel=time t [s],ylabel=$7,title=$6,size=1400x800" \
        > /dev/null || { echo "run.sh: the figure $5 could not be drawn" >&2; exit 2; }
    mv "$folder/comparison.png" "$output/$5"
    rmdir "$folder"
    echo "figure: $output/$5"
}
draw waterEntry z "$output/freefall.csv" "free fall z0 - g t^2/2 until contact" \
    waterEntry-displacement.png "Water entry: height of the sphere's centre" \
    "centre height z [m]"
finest="${steps##* }"
if [ -n "$finest" ]; then
    draw waterEntry Fz "$output/waterEntry-dt$finest/history.csv" "fixed step $finest s" \
        waterEntry-force.png "Water entry: vertical force on the sphere" \
        "vertical force F_z [N]"
fi
for s in $steps; do
    [ "$s" != "$finest" ] || continue
    draw "waterEntry-dt$s" z "$output/waterEntry-dt$finest/history.csv" "fixed step $finest s" \
        "waterEntry-dt$s-displacement.png" "Water entry with a fixed step of $s s: centre height" \
        "centre height z [m]"
    draw "waterEntry-dt$s" Fz "$output/waterEntry-dt$finest/history.csv" "fixed step $finest s" \
        "waterEntry-dt$s-force.png" "Water entry with a fixed step of $s s: vertical force" \
        "vertical force F_z [N]"
done
exit "$status"
