#!/usr/bin/env bash
# Martin & Moyce (1952) dam-break validation (issue 3): runs the mesh sequence of
# resources/cases/martinMoyce/ one after the other on one thread, compares the surge front
# Z(T) of each mesh with the 2.25-inch series over 1 <= T <= 3 (analyse.py), and draws one
# comparison figure per mesh plus one with the fitted time shift (a diagnostic only).
#
#   run.sh [--keelson-batch PATH] [--output DIR] [--data CSV] [--meshes "coarse medium fine"]
#
# Exit status: 0 when the finest mesh is within 5 % of the experiment, 1 when it is not,
# 2 on bad input or a failed run or figure.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source_dir="$(cd "$here/../../.." && pwd)"
cases="$source_dir/resources/cases/martinMoyce"
batch="$(command -v keelson-batch || true)"
output="$PWD/martinMoyce-results"
data="$source_dir/../shared/validation/martin-moyce-1952.csv"
meshes="coarse medium fine"

usage() { sed -n '2,11p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
while [ $# -gt 0 ]; do
    case "$1" in
        --keelson-batch) batch="$2"; shift 2 ;;
        --output) output="$2"; shift 2 ;;
        --data) data="$2"; shift 2 ;;
        --meshes) meshes="$2"; shift 2 ;;
        -h|--help) usage ;;
        *) echo "run.sh: unknown argument '$1'" >&2; usage ;;
    esac
done
if [ -z "$batch" ] || [ ! -x "$batch" ]; then
    echo "run.sh: keelson-batch not found; pass --keelson-batch PATH" >&2; exit 2
fi
if [ ! -r "$data" ]; then
    echo "run.sh: cannot read the experiment's data '$data'; pass --data CSV" >&2; exit 2
fi
mkdir -p "$output"

# The serial figure the issue asks for: one core, whatever the machine has.
export OMP_NUM_THREADS=1
for mesh in $meshes; do
    case_file="$cases/martinMoyce-$mesh.json"
    [ -r "$case_file" ] || { echo "run.sh: no case $case_file" >&2; exit 2; }
    rm -rf "${output:?}/$mesh"
    echo "run.sh: running $mesh ($case_file), log in $output/$mesh.log" >&2
    start=$(date +%s.%N)
    if ! "$batch" run "$case_file" --threads 1 --results "$output/$mesh" > "$output/$mesh.log" 2>&1
    then
        echo "run.sh: the $mesh run failed; the end of its log:" >&2
        tail -n 20 "$output/$mesh.log" >&2
        exit 2
    fi
    awk -v m="$mesh" -v a="$start" -v b="$(date +%s.%N)" \
        'BEGIN { printf "run.sh: %s took %.1f s wall\n", m, b - a }' >&2
done

status=0
python3 "$here/analyse.py" --results "$output" --data "$data" --meshes $meshes \
    | tee "$output/summary.txt" || status=${PIPESTATUS[0]}
[ "$status" -le 1 ] || exit 2

reference="reference=$output/reference.csv,refx=T,refy=Z"
axes="xlabel=T = t sqrt(2g/a) [-],ylabel=Z = x/a [-],size=1200x800"
reflabel="reflabel=Martin & Moyce (1952) 2.25 in"
draw() {  # mesh, computed CSV, figure file, label, title
    local folder="$output/$1/figures-$(basename "$2" .csv)"
    local curve="kind=comparison,computed=$2,x=T,y=Z,label=$4"
    "$batch" render "$output/$1" --output "$folder" \
        --figure "$curve,$reference,$reflabel,$axes,title=$5" \
        > /dev/null || { echo "run.sh: the figure $3 could not be drawn" >&2; exit 2; }
    mv "$folder/comparison.png" "$output/$3"
    rmdir "$folder"
    echo "figure: $output/$3"
}
for mesh in $meshes; do
    cells=$(awk -v m="$mesh" '$1 == m {print $3}' "$output/summary.txt")
    draw "$mesh" frontZT.csv "martinMoyce-$mesh.png" "Keelson $mesh ($cells cells)" \
        "Martin & Moyce dam break: surge front on the $mesh mesh"
done
finest="${meshes##* }"
shift_fit=$(awk -v m="$finest" '$1 == m {print $10}' "$output/summary.txt")
draw "$finest" frontZT-shifted.csv "martinMoyce-$finest-shifted.png" \
    "Keelson $finest shifted by dT = $shift_fit (fitted; diagnostic only)" \
    "Martin & Moyce - $finest mesh with a fitted time shift (not the pass/fail check)"
exit "$status"
