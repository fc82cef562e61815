#!/usr/bin/env python3
"""Writes the Martin & Moyce (1952) dam-break cases of resources/cases/martinMoyce/.

The experiment (Phil. Trans. R. Soc. A 244, 312-324, series n^2 = 2): a water column of
width a = 2.25 in = 0.05715 m and height 2a collapses onto a dry horizontal bed. The tank
here is 6a long, so the surge front (Z = x/a about 4 at T = t sqrt(2g/a) = 3) stays clear
of the far wall until the end of the run, and 2.5a high with an open top.

The cases differ only in the resolution a/dx (square cells, one cell thick); every other
setting is the damBreak tutorial's (resources/cases/damBreak/damBreak.json). The front
monitor samples the first cell row at its cell centres, from x = dx/2 on, so the front is
where the linear interpolation of the cell values of alpha crosses 0.5.

    python3 makeCases.py [OUTPUT_DIR]    (default: resources/cases/martinMoyce)
"""

import json
import math
import pathlib
import sys

COLUMN_WIDTH = 0.05715          # a [m], the 2.25-inch series
TANK_LENGTH = 6                 # [a]
TANK_HEIGHT = 2.5               # [a]
THICKNESS = 0.1                 # [a], the one-cell depth of the 2D mesh
GRAVITY = 9.81                  # [m/s^2]
END_T = 3.15                    # dimensionless end time T = t sqrt(2g/a): past T = 3
WRITE_INTERVAL = 0.04           # [s], coarse: a few snapshots for a look in ParaView

# Name -> cells per column width a/dx.
MESHES = {"coarse": 10, "medium": 20, "fine": 40}


def end_time():
    """t [s] at T = END_T."""
    return END_T / math.sqrt(2.0 * GRAVITY / COLUMN_WIDTH)


def wall(extra=None):
    conditions = {
        "U": {"type": "noSlip"},
        "p_rgh": {"type": "fixedFluxPressure", "value": 0},
        "alpha": {"type": "zeroGradient"},
    }
    conditions.update(extra or {})
    return conditions


def make_case(name, cells_per_width):
    a = COLUMN_WIDTH
    nx = round(TANK_LENGTH * cells_per_width)
    ny = round(TANK_HEIGHT * cells_per_width)
    dx = a / cells_per_width
    depth = THICKNESS * a
    L, H, D = TANK_LENGTH, TANK_HEIGHT, THICKNESS
    return {
        "keelson": 1,
        "name": "martinMoyce-" + name,
        "description": (
            "Martin & Moyce (1952) dam break, 2.25-inch series (n^2 = 2): a water column "
            "a = 0.05715 m wide and 2a high collapses onto a dry bed in a tank 6a long and "
            "2.5a high with an open top. 2D, one cell thick, a/dx = %d (%d x %d cells). "
            "Written by tests/validation/MartinMoyce/makeCases.py." % (cells_per_width, nx, ny)
        ),
        "mesh": {
            "type": "blocks",
            "convertToMeters": a,
            "vertices": [
                [0, 0, 0], [L, 0, 0], [L, H, 0], [0, H, 0],
                [0, 0, D], [L, 0, D], [L, H, D], [0, H, D],
            ],
            "blocks": [
                {"vertices": [0, 1, 2, 3, 4, 5, 6, 7], "cells": [nx, ny, 1],
                 "grading": [1, 1, 1]}
            ],
            "patches": [
                {"name": "leftWall", "type": "wall", "faces": [[0, 4, 7, 3]]},
                {"name": "rightWall", "type": "wall", "faces": [[2, 6, 5, 1]]},
                {"name": "lowerWall", "type": "wall", "faces": [[0, 1, 5, 4]]},
                {"name": "atmosphere", "type": "patch", "faces": [[3, 7, 6, 2]]},
                {"name": "frontAndBack", "type": "empty", "faces": [[0, 3, 2, 1], [4, 5, 6, 7]]},
            ],
        },
        "fluids": {
            "water": {"density": 1000, "kinematicViscosity": 1e-06},
            "air": {"density": 1, "kinematicViscosity": 1.48e-05},
            "surfaceTension": 0.07,
            "gravity": [0, -GRAVITY, 0],
        },
        "turbulence": {"model": "laminar"},
        "initialConditions": {
            "U": [0, 0, 0],
            "p_rgh": 0,
            "alpha": {
                "value": 0,
                "regions": [{"box": {"min": [0, 0, -1], "max": [a, 2 * a, 1]}, "value": 1}],
            },
        },
        "boundaryConditions": {
            "leftWall": wall(),
            "rightWall": wall(),
            "lowerWall": wall(),
            "atmosphere": {
                "U": {"type": "pressureInletOutletVelocity", "value": [0, 0, 0]},
                "p_rgh": {"type": "totalPressure", "p0": 0},
                "alpha": {"type": "inletOutlet", "inletValue": 0, "value": 0},
            },
            "frontAndBack": {
                "U": {"type": "empty"},
                "p_rgh": {"type": "empty"},
                "alpha": {"type": "empty"},
            },
        },
        "solver": {
            "startTime": 0,
            "endTime": round(end_time(), 6),
            "deltaT": 0.0001,
            "adjustTimeStep": True,
            "maxCo": 1,
            "maxAlphaCo": 1,
            "maxDeltaT": 1,
            "nOuterCorrectors": 1,
            "nCorrectors": 3,
            "nNonOrthogonalCorrectors": 0,
            "momentumPredictor": False,
            "alpha": {
                "nAlphaCorr": 2,
                "nAlphaSubCycles": 1,
                "cAlpha": 1,
                "nLimiterIter": 5,
                "mulesCorrector": True,
                "tolerance": 1e-08,
            },
            "schemes": {
                "ddt": "Euler",
                "gradient": "linear",
                "divU": "linearUpwind",
                "divAlpha": "vanLeer",
                "laplacian": "corrected",
            },
            "pressure": {
                "tolerance": 1e-07,
                "relTol": 0.05,
                "finalTolerance": 1e-07,
                "finalRelTol": 0,
                "maxIterations": 1000,
            },
            "velocity": {"tolerance": 1e-06, "relTol": 0},
            "threads": 1,
        },
        "output": {
            "writeInterval": WRITE_INTERVAL,
            "directory": "results-" + name,
            "fields": ["U", "p_rgh", "alpha"],
        },
        "monitors": {
            "waterVolume": True,
            "fronts": [
                {
                    "name": "surgeFront",
                    "start": [round(dx / 2, 9), round(dx / 2, 9), round(depth / 2, 9)],
                    "end": [round(L * a - dx / 2, 9), round(dx / 2, 9), round(depth / 2, 9)],
                    "points": nx,
                }
            ],
        },
        "figures": [
            {
                "name": "alpha",
                "kind": "slice",
                "every": WRITE_INTERVAL,
                "field": "alpha",
                "camera": "side",
                "size": [1600, 800],
                "colourRange": [0, 1],
                "slice": {"origin": [0, 0, round(depth / 2, 9)], "normal": [0, 0, 1]},
            },
        ],
    }


def to_json(value, indent=0):
    """JSON with lists of numbers (and lists of those) kept on one line, like damBreak.json."""
    pad = "  " * indent
    flat = json.dumps(value)
    if isinstance(value, dict):
        if len(flat) <= 90 and all(not isinstance(v, dict) for v in value.values()):
            return flat
        items = ['%s  %s: %s' % (pad, json.dumps(k), to_json(v, indent + 1))
                 for k, v in value.items()]
        return "{\n" + ",\n".join(items) + "\n" + pad + "}"
    if isinstance(value, list):
        if all(not isinstance(v, dict) for v in value) and len(flat) <= 90:
            return flat
        items = [pad + "  " + to_json(v, indent + 1) for v in value]
        return "[\n" + ",\n".join(items) + "\n" + pad + "]"
    return json.dumps(value)


def main():
    here = pathlib.Path(__file__).resolve().parent
    default = here.parents[2] / "resources" / "cases" / "martinMoyce"
    out = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else default
    out.mkdir(parents=True, exist_ok=True)
    for name, n in MESHES.items():
        path = out / ("martinMoyce-%s.json" % name)
        path.write_text(to_json(make_case(name, n)) + "\n")
        print(path)


if __name__ == "__main__":
    main()
