#!/usr/bin/env python3
"""Martin & Moyce (1952) validation: surge front Z(T) of each mesh against the experiment.

    analyse.py --results DIR --data martin-moyce-1952.csv --meshes coarse medium fine
               [--series 2.25] [--tolerance 5]

DIR/<mesh>/ holds a results folder of keelson-batch (monitors.csv and the case copy
martinMoyce-<mesh>.json). For each mesh this writes DIR/<mesh>/frontZT.csv with the columns
T = t sqrt(2g/a) and Z = x/a (Martin & Moyce's scaling; x is the front's distance from the
back wall, a the column width) and prints a table of the maximum relative error

    e = max |Z(T) - Z_exp(T)| / Z_exp(T)  over the computed samples with 1 <= T <= 3,

with Z_exp the linear interpolation of the experiment's series. The exit status is 1 when
the finest mesh (the last one given) exceeds the tolerance (issue 3: 5 %), 2 on bad input.

As a separate diagnostic, never used for the pass/fail decision, it also reports the error
after the time shift dT that minimises e when the computed curve is compared at T + dT
(many studies attribute the experiment's lag behind computations released at T = 0 to the
finite opening time of its gate), and
writes DIR/<mesh>/frontZT-shifted.csv with the shifted curve. DIR/reference.csv holds the
experiment's points of the series up to just past T = 3, for the figures.
"""

import argparse
import csv
import json
import math
import pathlib
import sys

T_RANGE = (1.0, 3.0)
# Shifts searched for the diagnostic, in steps of 0.005 in T, up to 1.0 (half the compared
# range): the best fit must fall well inside, or the search says nothing.
SHIFTS = [0.005 * i for i in range(201)]


class InputError(Exception):
    pass


def read_rows(path):
    """Rows of a CSV file as dicts, skipping '#' comment lines."""
    try:
        with open(path, newline="") as f:
            lines = [line for line in f if line.strip() and not line.lstrip().startswith("#")]
    except OSError as e:
        raise InputError("%s: cannot be read: %s" % (path, e.strerror))
    if not lines:
        raise InputError("%s: no header line" % path)
    return list(csv.DictReader(lines))


def column(rows, name, path):
    """The column whose header is `name` or starts with `name [`, as floats."""
    if not rows:
        raise InputError("%s: no data rows" % path)
    for header in rows[0]:
        if header == name or header.startswith(name + " ["):
            return [float(r[header]) for r in rows]
    raise InputError("%s: no column '%s' (columns: %s)" % (path, name, ", ".join(rows[0])))


def experiment(path, series):
    rows = read_rows(path)
    sizes = column(rows, "a_inch", path)
    T = column(rows, "T", path)
    Z = column(rows, "Z", path)
    points = sorted((t, z) for s, t, z in zip(sizes, T, Z) if s == series)
    if len(points) < 2:
        raise InputError("%s: fewer than two rows with a_inch = %g" % (path, series))
    if points[0][0] > T_RANGE[0] or points[-1][0] < T_RANGE[1]:
        raise InputError("%s: the %g-inch series does not cover %g <= T <= %g"
                         % (path, series, T_RANGE[0], T_RANGE[1]))
    return points


def interpolate(points, t):
    """Piecewise-linear interpolation of sorted (x, y) points at t inside their range."""
    for (t0, z0), (t1, z1) in zip(points, points[1:]):
        if t0 <= t <= t1:
            return z0 + (z1 - z0) * (t - t0) / (t1 - t0)
    raise ValueError("T = %g outside the data (%g to %g)" % (t, points[0][0], points[-1][0]))


def case_of(results_dir):
    cases = sorted(results_dir.glob("*.json"))
    if len(cases) != 1:
        raise InputError("%s: expected one case copy (*.json), found %d"
                         % (results_dir, len(cases)))
    return json.loads(cases[0].read_text()), cases[0]


def front_curve(results_dir):
    """(T, Z) samples of the run, the column width a [m], the cell count and the case."""
    case, case_path = case_of(results_dir)
    try:
        column_box = case["initialConditions"]["alpha"]["regions"][0]["box"]
        # The column stands against the back wall at x = 0 (the box may reach beyond it).
        a = column_box["max"][0] - max(column_box["min"][0], 0.0)
        g = math.sqrt(sum(c * c for c in case["fluids"]["gravity"]))
        front = case["monitors"]["fronts"][0]
        tank_length = case["mesh"]["convertToMeters"] * max(v[0] for v in case["mesh"]["vertices"])
        blocks = case["mesh"]["blocks"]
        nx, ny, nz = blocks[0]["cells"]
    except (KeyError, IndexError, TypeError, ValueError) as e:
        raise InputError("%s: not a Martin & Moyce case (%s missing)" % (case_path, e))
    if len(blocks) != 1:
        raise InputError("%s: expected the single uniform block of makeCases.py, found %d blocks"
                         % (case_path, len(blocks)))
    monitors = results_dir / "monitors.csv"
    rows = read_rows(monitors)
    t = column(rows, "time", monitors)
    distance = column(rows, "front:" + front["name"], monitors)
    wall = column(rows, "wallTime", monitors)
    # The monitor measures along its line from its start; the front is measured from the
    # back wall at x = 0.
    x0 = front["start"][0]
    scale = math.sqrt(2.0 * g / a)
    T = [ti * scale for ti in t]
    Z = [(x0 + d) / a for d in distance]
    return {"T": T, "Z": Z, "cells": nx * ny * nz, "aOverDx": nx * a / tank_length,
            "steps": len(rows), "wall": wall[-1], "tankZ": tank_length / a}


def max_relative_error(T, Z, points, shift=0.0):
    worst, at = 0.0, None
    for t, z in zip(T, Z):
        if T_RANGE[0] <= t <= T_RANGE[1]:
            z_exp = interpolate(points, t + shift)
            e = abs(z - z_exp) / z_exp
            if e > worst:
                worst, at = e, t
    if at is None:
        raise InputError("no computed sample with %g <= T <= %g" % T_RANGE)
    return worst, at


def value_at(T, Z, t):
    for (t0, z0), (t1, z1) in zip(zip(T, Z), zip(T[1:], Z[1:])):
        if t0 <= t <= t1 and t1 > t0:
            return z0 + (z1 - z0) * (t - t0) / (t1 - t0)
    return float("nan")


def write_reference(path, points, data, series):
    """The experiment's points up to the first one past the compared range, so that a
    figure's axes span the comparison rather than the whole experiment (to T = 9)."""
    last = next(i for i, (t, _) in enumerate(points) if t >= T_RANGE[1])
    with open(path, "w", newline="") as f:
        f.write("# Martin & Moyce (1952), %g-inch series, from %s\n" % (series, data))
        out = csv.writer(f)
        out.writerow(["T", "Z"])
        for t, z in points[:last + 1]:
            out.writerow([t, z])


def write_curve(path, T, Z, shift=0.0):
    with open(path, "w", newline="") as f:
        out = csv.writer(f)
        out.writerow(["T", "Z"])
        for t, z in zip(T, Z):
            out.writerow(["%.6g" % (t + shift), "%.6g" % z])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--results", required=True, type=pathlib.Path)
    parser.add_argument("--data", required=True, type=pathlib.Path)
    parser.add_argument("--meshes", required=True, nargs="+")
    parser.add_argument("--series", type=float, default=2.25)
    parser.add_argument("--tolerance", type=float, default=5.0, help="[%%] on the finest mesh")
    args = parser.parse_args()

    points = experiment(args.data, args.series)
    write_reference(args.results / "reference.csv", points, args.data, args.series)
    print("Martin & Moyce (1952), %g-inch series, n^2 = 2; max |Z - Z_exp| / Z_exp over "
          "%g <= T <= %g" % (args.series, T_RANGE[0], T_RANGE[1]))
    z_exp3 = interpolate(points, T_RANGE[1])
    print("%-8s %6s %7s %6s %9s %9s %8s %8s %8s %7s %9s"
          % ("mesh", "a/dx", "cells", "steps", "run [s]", "error %", "at T", "Z(T=3)",
             "e(T=3) %", "dT fit", "error %"))
    print("%-8s %6s %7s %6s %9s %9s %8s %8s %8s %7s %9s"
          % ("", "", "", "", "", "", "", "", "", "", "shifted"))
    summary = []
    for mesh in args.meshes:
        run = front_curve(args.results / mesh)
        T, Z = run["T"], run["Z"]
        reached = [t for t, z in zip(T, Z) if z >= run["tankZ"] - 1e-9]
        if reached and reached[0] <= T_RANGE[1]:
            raise InputError("%s: the front reaches the far wall at T = %.3g, before T = %g"
                             % (mesh, reached[0], T_RANGE[1]))
        if T[-1] < T_RANGE[1]:
            raise InputError("%s: the run ends at T = %.3g, before T = %g"
                             % (mesh, T[-1], T_RANGE[1]))
        error, at = max_relative_error(T, Z, points)
        shift = min(SHIFTS, key=lambda s: max_relative_error(T, Z, points, s)[0])
        shifted_error, _ = max_relative_error(T, Z, points, shift)
        write_curve(args.results / mesh / "frontZT.csv", T, Z)
        write_curve(args.results / mesh / "frontZT-shifted.csv", T, Z, shift)
        z3 = value_at(T, Z, T_RANGE[1])
        summary.append((mesh, run["cells"], error, z3))
        print("%-8s %6d %7d %6d %9.1f %9.2f %8.3f %8.3f %8.2f %7.3f %9.2f"
              % (mesh, round(run["aOverDx"]), run["cells"], run["steps"], run["wall"],
                 100 * error, at, z3, 100 * (z3 - z_exp3) / z_exp3, shift, 100 * shifted_error))
    print("experiment: Z(T=3) = %.3f (linear interpolation of the data)" % z_exp3)
    if len(summary) >= 3:
        # Convergence of Z(T=3) over the three finest meshes (refinement ratio 2): the
        # ratio of successive changes is 2^p in the asymptotic range of an order-p scheme.
        z1, z2, z3 = summary[-3][3], summary[-2][3], summary[-1][3]
        if z2 == z3 or (z1 - z2) * (z2 - z3) <= 0:
            print("Z(T=3) oscillates over the last three meshes: %.3f, %.3f, %.3f" % (z1, z2, z3))
        elif abs(z1 - z2) > abs(z2 - z3):
            order = math.log(abs(z1 - z2) / abs(z2 - z3)) / math.log(2.0)
            extrapolated = z3 + (z3 - z2) / (2.0 ** order - 1.0)
            print("Z(T=3) converges monotonically: observed order %.2f, Richardson "
                  "extrapolation %.3f (%+.1f %% from the experiment)"
                  % (order, extrapolated, 100 * (extrapolated - z_exp3) / z_exp3))
        else:
            print("Z(T=3) changes monotonically but not yet asymptotically: the changes grow "
                  "from %+.3f to %+.3f on refinement" % (z2 - z1, z3 - z2))
    finest, _, finest_error, _ = summary[-1]
    verdict = finest_error * 100 <= args.tolerance
    print("%s: finest mesh '%s' max error %.2f %% %s %.1f %%"
          % ("PASS" if verdict else "FAIL", finest, 100 * finest_error,
             "<=" if verdict else ">", args.tolerance))
    return 0 if verdict else 1


if __name__ == "__main__":
    try:
        sys.exit(main())
    except InputError as e:
        print("analyse.py: %s" % e, file=sys.stderr)
        sys.exit(2)
