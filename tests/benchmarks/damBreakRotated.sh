#!/usr/bin/env bash
# Validation (issue 3, the polyMesh reader and "a Keelson mesh runs in OpenFOAM"): the
# laminar damBreak tutorial of OpenFOAM v1912, meshed by blockMesh and set by setFields,
# and the same case turned 30 degrees in its plane (transformPoints rotates the points,
# gravity turns with them): one physical problem in two frames. Keelson runs both from the
# polyMesh reader, with the tutorial's gauges and front line turned too, and its front and
# gauge heights at 30 degrees must follow those at 0 degrees within 0.01 cell widths at
# every step to 0.2 s: a frame-invariant discretisation differs only by rounding (measured
# 2026-12-25: 1.6e-7 cell widths at the front, 2.0e-6 and 1.9e-13 at the gauges, the same
# 84 steps), where a scheme that limits vectors component by component would not. interFoam
# runs both as well, and what it does is printed, not judged: Debian's build
# (1912.200626) runs away on the turned case within its first steps (Courant 1e18 at
# 2.6 ms, then a floating-point exception), as on the other meshes tried whose faces are
# not aligned with the axes (the exported sphere meshes, the dam break made 3D and turned),
# while it runs the case upright and turned 90 degrees. Exit 77 (CTest skip) when OpenFOAM
# is not installed.
#
#   damBreakRotated.sh KEELSON_BATCH WORKDIR
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/damBreakCommon.sh"

validation_start tutorial "$@"
end=0.2
degrees=30
tolerance_cells=0.01
source_foam
rm -rf "$work"
mkdir -p "$work"
work=$(cd "$work" && pwd)

make_foam_case "$work/turned0" 1 "$end" 0.05
cp -r "$work/turned0" "$work/turned$degrees"
turned="$work/turned$degrees"
# The rotation about z by +30 degrees: x -> (cos, sin, 0).
read -r c s < <(python3 -c "import math; a = math.radians($degrees); print(repr(math.cos(a)), repr(math.sin(a)))")
(cd "$turned" && transformPoints -rotate "((1 0 0) ($c $s 0))" >log.transformPoints 2>&1) ||
    die "transformPoints failed: $turned/log.transformPoints"
gravity=$(python3 -c "print('(%r %r 0)' % (9.81 * $s, -9.81 * $c))")
foamDictionary -entry value -set "$gravity" "$turned/constant/g" >/dev/null

# The Keelson case of the upright tutorial (every setting read from it), then both frames'
# cases from it: the mesh of each, gravity, the gauges and the front turned about the
# origin with the points, and the water column as the cells whose centres lie below
# y' = 0.292 m and behind x' = 0.1461 m in the tank's own axes (the tutorial's setFields
# box), given as two half-spaces in both frames so that both select their cells alike.
python3 "$DAMBREAK_TOOL" keelson-case "$work/turned0" "$work/upright.json" >&2
python3 - "$work" "$degrees" "$c" "$s" <<'PY'
import json, sys
work, degrees, c, s = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
for angle, (cos, sin) in (("0", (1.0, 0.0)), (degrees, (c, s))):
    case = json.load(open(work + "/upright.json"))
    turn = lambda p: [cos * p[0] - sin * p[1], sin * p[0] + cos * p[1], p[2]]
    case["name"] = "turned" + angle
    case["mesh"]["path"] = "%s/turned%s/constant/polyMesh" % (work, angle)
    case["fluids"]["gravity"] = turn(case["fluids"]["gravity"])
    for kind in ("gauges", "fronts"):
        for line in case["monitors"].get(kind, []):
            line["start"], line["end"] = turn(line["start"]), turn(line["end"])
    [column] = case["initialConditions"]["alpha"]["regions"]
    top, back = column["box"]["max"][1], column["box"]["max"][0]
    case["initialConditions"]["alpha"] = {"value": 1.0, "regions": [
        {"halfSpace": {"point": turn([0, top, 0]), "normal": turn([0, -1, 0])}, "value": 0.0},
        {"halfSpace": {"point": turn([back, 0, 0]), "normal": turn([-1, 0, 0])}, "value": 0.0}]}
    json.dump(case, open("%s/turned%s.json" % (work, angle), "w"), indent=2)
PY

peer_outcome() {
    local dir=$1
    (cd "$dir" && interFoam >log.interFoam 2>&1) && status=0 || status=$?
    local last courant
    last=$(grep '^Time = ' "$dir/log.interFoam" | tail -n 1 | cut -d' ' -f3)
    courant=$(grep '^Courant Number' "$dir/log.interFoam" | tail -n 1 | awk '{print $NF}')
    printf 'interFoam %3s deg: exit %d, last time %s s, last Courant max %s\n' \
        "$2" "$status" "${last:-none}" "${courant:-none}"
}
for angle in 0 "$degrees"; do
    peer_outcome "$work/turned$angle" "$angle"
    (cd "$work" && OMP_NUM_THREADS=1 "$batch" run "turned$angle.json" --threads 1 \
        --results "keelson$angle" >"log.keelson$angle" 2>&1) ||
        die "Keelson failed on the case turned $angle degrees, see $work/log.keelson$angle"
done

python3 - "$work/keelson0/monitors.csv" "$work/keelson$degrees/monitors.csv" "$tolerance_cells" \
    "$work/turned0/constant/polyMesh/points" <<'PY'
import bisect, csv, sys
upright, turned, tolerance = sys.argv[1], sys.argv[2], float(sys.argv[3])
# The tutorial's cells are 0.584 m / 46 wide along the bed and 0.584 m / 50 high at most.
cell = 0.584 / 46
rows = lambda f: list(csv.DictReader(open(f)))
a, b = rows(upright), rows(turned)
columns = [k for k in a[0] if k.startswith(("front:", "gauge:"))]
tb = [float(r["time [s]"]) for r in b]
worst = 0.0
for column in columns:
    largest, at = 0.0, 0.0
    for r in a:
        t = float(r["time [s]"])
        i = bisect.bisect_left(tb, t)
        if i == 0 or i >= len(tb):
            continue
        w = (t - tb[i - 1]) / (tb[i] - tb[i - 1])
        value = (1 - w) * float(b[i - 1][column]) + w * float(b[i][column])
        d = abs(value - float(r[column])) / cell
        if d > largest:
            largest, at = d, t
    worst = max(worst, largest)
    print("Keelson, turned against upright: %-32s largest difference %.2e cell widths (t = %.4f s)"
          % (column, largest, at))
print("Keelson steps: upright %d, turned %d; water volume at the end: %s / %s m^3"
      % (len(a), len(b), a[-1]["waterVolume [m^3]"], b[-1]["waterVolume [m^3]"]))
if worst > tolerance:
    sys.exit("FAIL: Keelson's front or gauges differ by %.3f cell widths between the frames "
             "(tolerance %g)" % (worst, tolerance))
print("PASS: within %g cell widths in both frames" % tolerance)
PY
