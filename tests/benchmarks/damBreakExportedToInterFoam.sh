#!/usr/bin/env bash
# Validation (issue 3, "a Keelson mesh runs in OpenFOAM"; DESIGN.md, cases exported to
# OpenFOAM): the README's default case, resources/cases/damBreak/damBreak.json (meshed by
# Keelson's block mesher), run to t = 0.4 s by Keelson and, exported with
# `keelson-batch export-openfoam --ranks 2`, by interFoam of OpenFOAM v1912 on two MPI
# ranks through the Allrun script the export writes (decomposePar, mpirun, reconstructPar). Nothing of the interFoam case comes from OpenFOAM's tutorial: mesh,
# initial fields, conditions and settings are the export's. At every 0.01 s the surge front
# along y = 0.005 m and the water height at x = 0.1 m and x = 0.45 m, measured by one script
# from both codes' cell fields (dambreak/dambreak_tool.py compare, which first checks that
# the initial alpha is identical cell for cell), must agree within 2 cell widths (the
# issue's tolerance for the two codes on one mesh). Exit 77 (CTest skip) when OpenFOAM is
# not installed. interFoam's run is then read back (import-openfoam) and drawn (render):
# figures/slice_alpha_t0.3.png and figures/waterVolume.png.
#
#   damBreakExportedToInterFoam.sh KEELSON_BATCH WORKDIR
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/damBreakCommon.sh"

validation_start solver "$@"
end=0.4
tolerance_cells=2
source_root="$(cd "$BENCH_DIR/../.." && pwd)"
rm -rf "$work"
mkdir -p "$work/keelson"
work=$(cd "$work" && pwd)

# The default case to t = 0.4 s, written every 0.01 s, without its figures.
python3 - "$source_root/resources/cases/damBreak/damBreak.json" "$work/keelson/damBreak.json" \
    "$end" <<'PY'
import json, sys
case = json.load(open(sys.argv[1]))
case["solver"]["endTime"] = float(sys.argv[3])
case["output"]["writeInterval"] = 0.01
case.pop("figures", None)
json.dump(case, open(sys.argv[2], "w"), indent=2)
PY
"$batch" export-openfoam "$work/keelson/damBreak.json" "$work/interFoam" --ranks 2 >&2
timed interFoam "$work/interFoam" ./Allrun
timed keelson "$work/keelson" env OMP_NUM_THREADS=1 "$batch" run damBreak.json --threads 1 \
    --results "$work/keelson/results"
# interFoam's run read back into Keelson (import-openfoam) and drawn by keelson-batch render,
# as a user looks at a run made elsewhere.
"$batch" import-openfoam "$work/interFoam" "$work/interFoamResults" --name damBreakInterFoam >&2
"$batch" render "$work/interFoamResults" --output "$work/figures" \
    --figure kind=slice,field=alpha,time=0.3,size=1200x800 --figure kind=waterVolume >&2
python3 "$DAMBREAK_TOOL" compare "$work/interFoam" "$work/keelson/results" --name damBreak \
    --until "$end" --tolerance-cells "$tolerance_cells" --csv "$work/comparison.csv"
