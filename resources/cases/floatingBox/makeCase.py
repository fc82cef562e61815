#!/usr/bin/env python3
"""Writes floatingBox.json: a 2D box of half the density of water, 0.1 m square, released
20 mm above its floating position in a 1 m wide tank with 0.4 m of water, free to heave.
It oscillates and settles at the half-submerged draft (waterline at its mid-height).

The mesh is eight blocks around the box, square cells of `cell` metres. Edit this file,
not the JSON, and rerun it:  python3 makeCase.py [cell]"""
import json
import sys
from pathlib import Path

cell = float(sys.argv[1]) if len(sys.argv) > 1 else 0.01
width, height, depth, thickness = 1.0, 0.8, 0.4, 0.01
box, offset = 0.1, 0.02
cx, cy = 0.5 * width, depth + offset
xs = [0, cx - box / 2, cx + box / 2, width]
ys = [0, cy - box / 2, cy + box / 2, height]


def v(i, j, k):
    return i + 4 * j + 16 * k


vertices = [[x, y, k * thickness] for k in range(2) for y in ys for x in xs]
blocks, body, walls, top, empty = [], [], [], [], []
for j in range(3):
    for i in range(3):
        if i == 1 and j == 1:
            continue
        cells = [max(1, round((xs[i + 1] - xs[i]) / cell)), max(1, round((ys[j + 1] - ys[j]) / cell)), 1]
        blocks.append({"vertices": [v(i, j, 0), v(i + 1, j, 0), v(i + 1, j + 1, 0), v(i, j + 1, 0),
                                    v(i, j, 1), v(i + 1, j, 1), v(i + 1, j + 1, 1), v(i, j + 1, 1)],
                       "cells": cells, "grading": [1, 1, 1]})
        x_min = [v(i, j, 0), v(i, j + 1, 0), v(i, j + 1, 1), v(i, j, 1)]
        x_max = [v(i + 1, j, 0), v(i + 1, j + 1, 0), v(i + 1, j + 1, 1), v(i + 1, j, 1)]
        y_min = [v(i, j, 0), v(i + 1, j, 0), v(i + 1, j, 1), v(i, j, 1)]
        y_max = [v(i, j + 1, 0), v(i + 1, j + 1, 0), v(i + 1, j + 1, 1), v(i, j + 1, 1)]
        if i == 0: walls.append(x_min)
        if i == 2: walls.append(x_max)
        if j == 0: walls.append(y_min)
        if j == 2: top.append(y_max)
        if (i, j) == (0, 1): body.append(x_max)
        if (i, j) == (2, 1): body.append(x_min)
        if (i, j) == (1, 0): body.append(y_max)
        if (i, j) == (1, 2): body.append(y_min)
        empty += [[v(i, j, 0), v(i, j + 1, 0), v(i + 1, j + 1, 0), v(i + 1, j, 0)],
                  [v(i, j, 1), v(i + 1, j, 1), v(i + 1, j + 1, 1), v(i, j + 1, 1)]]

rho_water, rho_air = 1000.0, 1.0
# Half the density of water plus half that of air: the box floats with its mid-height at
# the waterline (it displaces half its volume of each).
mass = 0.5 * (rho_water + rho_air) * box * box * thickness
wall = {"U": {"type": "noSlip"}, "p_rgh": {"type": "fixedFluxPressure"}, "alpha": {"type": "zeroGradient"}}
case = {
    "keelson": 1,
    "name": "floatingBox",
    "description": "A 0.1 m square box of half the density of water released 20 mm above its floating position in a 2D tank (1 m wide, 0.4 m of water), free to heave: it oscillates, radiates waves and settles half submerged. Written by makeCase.py.",
    "mesh": {"type": "blocks", "vertices": vertices, "blocks": blocks,
             "patches": [{"name": "box", "type": "wall", "faces": body},
                         {"name": "walls", "type": "wall", "faces": walls},
                         {"name": "atmosphere", "type": "patch", "faces": top},
                         {"name": "frontAndBack", "type": "empty", "faces": empty}]},
    "fluids": {"water": {"density": rho_water, "kinematicViscosity": 1e-6},
               "air": {"density": rho_air, "kinematicViscosity": 1.48e-5},
               "surfaceTension": 0.07, "gravity": [0, -9.81, 0],
               "hydrostaticReference": [cx, depth, thickness / 2]},
    "initialConditions": {"U": [0, 0, 0], "p_rgh": 0, "hydrostaticPressure": True,
                          "alpha": {"value": 0, "regions": [{"box": {"min": [-1, -1, -1], "max": [2, depth, 1]}, "value": 1}]}},
    "boundaryConditions": {
        "box": {"U": {"type": "movingWallVelocity"}, "p_rgh": {"type": "fixedFluxPressure"}, "alpha": {"type": "zeroGradient"}},
        "walls": wall,
        "atmosphere": {"U": {"type": "pressureInletOutletVelocity"}, "p_rgh": {"type": "totalPressure", "p0": 0},
                       "alpha": {"type": "inletOutlet", "inletValue": 0}},
        "frontAndBack": {"U": {"type": "empty"}, "p_rgh": {"type": "empty"}, "alpha": {"type": "empty"}}},
    "motion": {"patches": ["box"], "mass": mass, "centreOfMass": [cx, cy, thickness / 2],
               "radiiOfGyration": [0.04, 0.04, 0.04], "freeDOFs": ["heave"],
               "integrator": "crankNicolson", "accelerationRelaxation": 0.5,
               "meshMotion": {"mode": "laplacian", "diffusivity": "inverseDistance", "slipPatches": ["walls"]}},
    "solver": {"endTime": 2.0, "deltaT": 0.001, "adjustTimeStep": True, "maxCo": 0.5, "maxAlphaCo": 0.5,
               "maxDeltaT": 0.005, "nOuterCorrectors": 3, "nCorrectors": 2, "momentumPredictor": True,
               "threads": 1},
    "output": {"writeInterval": 0.1, "directory": "results"},
    "monitors": {"waterVolume": True},
    "figures": [{"name": "heave", "kind": "motions"},
                {"name": "alpha", "kind": "slice", "every": 0.5, "field": "alpha", "camera": "side",
                 "size": [1600, 1000], "colourRange": [0, 1],
                 "slice": {"origin": [0, 0, thickness / 2], "normal": [0, 0, 1]}}],
}
out = Path(__file__).with_name("floatingBox.json")
out.write_text(json.dumps(case, indent=1) + "\n")
print(f"{out}: {sum(b['cells'][0] * b['cells'][1] for b in blocks)} cells")
