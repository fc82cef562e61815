#!/usr/bin/env python3
"""Writes actuatorDiskChannel.json: a Hough-Ordway actuator disk (tip radius R_P = 0.1 m,
hub 0.02 m) in uniform inflow of 1 m/s through a square channel 0.6 m wide with slip walls,
single-phase (water everywhere, no gravity). The disk pushes the water downstream (its
thrust on the ship is along -x) with C_T = T / (1/2 rho pi R_P^2 U^2) = 0.5, the first case
of ../shared/validation/analytic-checks.md, and a torque Q = 0.2 T R_P (the ratio of the
channel checks in tests/support/ActuatorDiskChannel.h). Far enough downstream the
slipstream approaches the far-wake speed of momentum theory, about U (1 + 2a), a = 0.1124
(less the blockage of the channel walls).

The mesh is 3 x 3 x 3 blocks: a uniform core of `cell` metres around the disk and its near
wake, graded (at most `growth` per cell) to the walls, the inlet and the outlet. Coarse on
purpose (about 3 cells across R_P - R_H): a demonstration and a smoke test, not a study.
Edit this file, not the JSON, and rerun it:  python3 makeCase.py [cell]"""
import json
import math
import sys
from pathlib import Path

cell = float(sys.argv[1]) if len(sys.argv) > 1 else 0.025
growth = 1.4
tip, hub = 0.1, 0.02
U, rho, nu = 1.0, 1000.0, 1e-6
thrust_coefficient, torque_per_thrust_radius = 0.5, 0.2
thrust = thrust_coefficient * 0.5 * rho * math.pi * tip**2 * U**2
torque = torque_per_thrust_radius * thrust * tip
half_width, core_half_width = 0.3, 0.125
x_inlet, x_core_start, x_core_end, x_outlet = -0.4, -0.1, 0.2, 0.8


def graded(length):
    """Cells and last/first width ratio of a block of `length` whose first cell is `cell`
    wide, the widths growing by at most `growth` per cell."""
    def total(r, n):
        return n * cell if abs(r - 1) < 1e-12 else cell * (r**n - 1) / (r - 1)
    n = 1
    while total(growth, n) < length:
        n += 1
    lo, hi = 1.0, growth
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if total(mid, n) < length else (lo, mid)
    return n, (0.5 * (lo + hi)) ** (n - 1)


def cells_between(a, b):
    return max(1, round((b - a) / cell))


xs = [x_inlet, x_core_start, x_core_end, x_outlet]
ys = [-half_width, -core_half_width, core_half_width, half_width]
n_up, g_up = graded(xs[1] - xs[0])
n_down, g_down = graded(xs[3] - xs[2])
n_wall, g_wall = graded(ys[1] - ys[0])
# Per block index along each direction: cells and simpleGrading (last/first from low to high
# coordinate, so the blocks below the core shrink towards it).
nx = [n_up, cells_between(xs[1], xs[2]), n_down]
gx = [1 / g_up, 1, g_down]
ny = [n_wall, cells_between(ys[1], ys[2]), n_wall]
gy = [1 / g_wall, 1, g_wall]


def v(i, j, k):
    return i + 4 * j + 16 * k


vertices = [[xs[i], ys[j], ys[k]] for k in range(4) for j in range(4) for i in range(4)]


def outward(face, normal):
    """The face's vertices ordered so that their right-hand normal is `normal`."""
    p = [vertices[i] for i in face]
    e1 = [p[1][c] - p[0][c] for c in range(3)]
    e2 = [p[2][c] - p[1][c] for c in range(3)]
    n = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]]
    return face if sum(n[c] * normal[c] for c in range(3)) > 0 else face[::-1]


blocks, inlet, outlet, walls = [], [], [], []
for k in range(3):
    for j in range(3):
        for i in range(3):
            blocks.append({"vertices": [v(i, j, k), v(i + 1, j, k), v(i + 1, j + 1, k), v(i, j + 1, k),
                                        v(i, j, k + 1), v(i + 1, j, k + 1), v(i + 1, j + 1, k + 1),
                                        v(i, j + 1, k + 1)],
                           "cells": [nx[i], ny[j], ny[k]], "grading": [gx[i], gy[j], gy[k]]})
for a in range(3):
    for b in range(3):
        inlet.append(outward([v(0, a, b), v(0, a + 1, b), v(0, a + 1, b + 1), v(0, a, b + 1)], [-1, 0, 0]))
        outlet.append(outward([v(3, a, b), v(3, a + 1, b), v(3, a + 1, b + 1), v(3, a, b + 1)], [1, 0, 0]))
        for wall, sign in ((0, -1), (3, 1)):
            walls.append(outward([v(a, wall, b), v(a + 1, wall, b), v(a + 1, wall, b + 1), v(a, wall, b + 1)],
                                 [0, sign, 0]))
            walls.append(outward([v(a, b, wall), v(a + 1, b, wall), v(a + 1, b + 1, wall), v(a, b + 1, wall)],
                                 [0, 0, sign]))

n_cells = sum(b["cells"][0] * b["cells"][1] * b["cells"][2] for b in blocks)
case = {
    "keelson": 1,
    "name": "actuatorDiskChannel",
    "description": f"A Hough-Ordway actuator disk (R_P 0.1 m, R_H 0.02 m) in 1 m/s uniform inflow through a 0.6 m square channel with slip walls, water only: C_T 0.5 (T {thrust:.4f} N), Q 0.2 T R_P. Written by makeCase.py.",
    "mesh": {"type": "blocks", "vertices": vertices, "blocks": blocks,
             "patches": [{"name": "inlet", "type": "patch", "faces": inlet},
                         {"name": "outlet", "type": "patch", "faces": outlet},
                         {"name": "walls", "type": "wall", "faces": walls}]},
    "fluids": {"water": {"density": rho, "kinematicViscosity": nu},
               "air": {"density": 1.0, "kinematicViscosity": 1.48e-5},
               "surfaceTension": 0, "gravity": [0, 0, 0]},
    "turbulence": {"model": "laminar"},
    "initialConditions": {"U": [U, 0, 0], "p_rgh": 0, "alpha": {"value": 1}},
    "boundaryConditions": {
        "inlet": {"U": {"type": "fixedValue", "value": [U, 0, 0]}, "p_rgh": {"type": "fixedFluxPressure"},
                  "alpha": {"type": "fixedValue", "value": 1}},
        "outlet": {"U": {"type": "zeroGradient"}, "p_rgh": {"type": "fixedValue", "value": 0},
                   "alpha": {"type": "zeroGradient"}},
        "walls": {"U": {"type": "slip"}, "p_rgh": {"type": "fixedFluxPressure"},
                  "alpha": {"type": "zeroGradient"}}},
    "propulsion": {"actuatorDisks": [
        {"name": "propeller", "centre": [0, 0, 0], "axis": [-1, 0, 0], "rotation": "right",
         "hubRadius": hub, "tipRadius": tip, "thickness": 2 * cell, "frame": "earth",
         "operatingPoint": {"thrust": round(thrust, 6), "torque": round(torque, 6)}}]},
    # Pseudo-time marching to the steady state, Courant number 2 on the core cells.
    "solver": {"endTime": 3.0, "deltaT": 2 * cell / U, "adjustTimeStep": False,
               "nOuterCorrectors": 2, "nCorrectors": 2, "momentumPredictor": True,
               "pressure": {"tolerance": 1e-8, "relTol": 0.01, "finalTolerance": 1e-9},
               "threads": 1},
    "output": {"writeInterval": 0.5, "directory": "results"},
    "monitors": {"probes": [{"name": "wake", "location": [0.6, 0.06, 0], "fields": ["U", "p"]},
                            {"name": "disk", "location": [0, 0.06, 0], "fields": ["U", "p"]}],
                 "waterVolume": False},
}
out = Path(__file__).with_name("actuatorDiskChannel.json")
out.write_text(json.dumps(case, indent=1) + "\n")
print(f"{out}: {n_cells} cells, T = {thrust:.6f} N, Q = {torque:.6f} N m")
