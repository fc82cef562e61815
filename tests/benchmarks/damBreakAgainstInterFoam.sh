#!/usr/bin/env bash
# Validation (issue 3, "Against interFoam on the identical mesh"): the laminar damBreak
# tutorial of OpenFOAM v1912 as shipped (2,268 cells), meshed by OpenFOAM's blockMesh and
# initialised by setFields, run to t = 0.4 s by interFoam and by Keelson on that very
# polyMesh with the settings read from the tutorial's dictionaries. At every 0.01 s the
# surge front along y = 0.005 m and the water height at the gauge lines x = 0.1 m and
# x = 0.45 m, measured by one script from both codes' cell fields, must agree within
# 2 cell widths (the issue's tolerance; widths of the cell holding interFoam's value,
# along the measuring line). Exit 77 (CTest skip) when OpenFOAM is not installed.
#
#   damBreakAgainstInterFoam.sh KEELSON_BATCH WORKDIR
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/damBreakCommon.sh"

validation_start tutorial "$@"
end=0.4
tolerance_cells=2
mkdir -p "$work"
work=$(cd "$work" && pwd)

source_foam
make_foam_case "$work/interFoam" 1 "$end" 0.01
mkdir -p "$work/keelson"
python3 "$DAMBREAK_TOOL" keelson-case "$work/interFoam" "$work/keelson/damBreak.json" >&2
timed interFoam "$work/interFoam" interFoam
timed keelson "$work/keelson" env OMP_NUM_THREADS=1 "$batch" run damBreak.json --threads 1 \
    --results "$work/keelson/results"
python3 "$DAMBREAK_TOOL" compare "$work/interFoam" "$work/keelson/results" --until "$end" \
    --tolerance-cells "$tolerance_cells" --csv "$work/comparison.csv"
