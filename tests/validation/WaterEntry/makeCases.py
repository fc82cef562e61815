#!/usr/bin/env python3
"""Writes the water-entry cases of resources/cases/waterEntry/ (issue 6, the study's case).

A sphere of radius R = 0.1 m and density 500 kg/m^3 is released at rest with its lowest
point 1 m above still water (centre at z = 1.1 m): it falls freely, touches the water at
t = sqrt(2 x 1 m / g) = 0.4515 s, is slammed, plunges, and ends floating half submerged.
Axisymmetric: a 5-degree wedge of a cylindrical tank (mesh type axisymmetricSphereInTank)
of radius 8 m, 4.5 m of water and 5 m of air above the still surface, with a wave-damping
zone from r = 3 m (30 R) to the wall. The study used far boundaries instead of wave damping
in 3D; a closed axisymmetric tank of affordable size rings instead: in a 4 m tank without
damping the sphere, after popping out of the water at 1.4 s, kept bobbing at its heave
period with a beat at the tank's first axisymmetric sloshing period (2.05 s there), its
mean height over 4.5-5 s 12.9 % of R above the waterline, swinging 7.6 cm. The zone's rate
rises to 3 1/s, the angular frequency of the longest waves the impact sends out (the
sloshing periods of 2-3 s), over 5 m, about half their length and many lengths of the
sphere's own heave waves (0.55 m at 0.6 s); solver/sources/WaveDamping.h says why.

The sphere travels 1.1 m to its floating position and about 0.4 m more when it plunges.
The mesh follows it in layers (meshMotion innerRegion along innerRegionAxis z): the layer
of the whole tank within LAYER_RIGID of the sphere's heights moves with it, the layers
above and below stretch and shrink, and the top and bottom stay put, so every column of
the tank moves alike and no cell is sheared. The point-displacement Laplacian (1/r^2
diffusivity) used until December 2026 carried the far field along too (64 % of the
sphere's travel at r = 3 m, the tank's height setting the fall-off), shearing the cells a
level free surface crossed: the imbalance of pressure and buoyancy in them drove the air
over the surface to 8 m/s, and the water took up 94 J of kinetic energy in the wedge by
1.5 s (the falling sphere brings 0.29 J); with the layers 0.03 J
(tests/validation/WaterEntry/README.md, "Mesh motion").

The mesh is made with the sphere where it ends, floating half submerged (centre on the
waterline), and the sphere starts 1.1 m above it (/motion/initialDisplacement): the mesh
is moved up with it before the run and comes back to its undeformed state as the sphere
settles, so the floating phase happens on the mesh as made, its waterline band fine and
orthogonal. Meshed at the release height instead, the sphere came to the waterline on
cells sheared by the travel (non-orthogonality up to 39 deg, the far waterline in 5 cm
cells instead of 2 cm) and never settled; released there at its draft at rest it drifted
10-25 % of R up within 2 s (tests/validation/WaterEntry/README.md). The tank's top is 5 m
above the waterline so that the cells between the raised sphere and the top keep a volume
ratio of 0.57 at the start (0.014 with the top at 2.4 m).

The cases:
  waterEntry.json         adaptive time step (maxCo 0.5), 12 s: the sphere pops up out of
                          the water at 1.4 s and needs a few heave periods to settle; the
                          wake of its plunge keeps it swinging by a few mm for longer
                          (3 mm at 7-8 s, 0.3 mm from 9 s on in a 12 s run);
  waterEntry-dt<D>.json   fixed time steps D = 1e-2, 5e-3, 1e-3, 5e-4 s, the study's
                          time-step study, with the semi-implicit MULES corrector for
                          interface Courant numbers above 1 (sub-cycling alpha is not
                          available on a moving mesh); 2 s, through the impact, the
                          plunge and the first rebounds, where the histories differ.
The study used six outer and four pressure correctors for the water entry; these use
three and two, as the floating-sphere cases do, which halves the run time (not measured
against six and four).

    python3 makeCases.py [OUTPUT_DIR]    (default: resources/cases/waterEntry)
"""

import json
import math
import pathlib
import sys

RADIUS = 0.1                 # R [m]
SPHERE_DENSITY = 500.0       # [kg/m^3]
DROP = 1.0                   # lowest point above the still water [m]
WEDGE_ANGLE = 5.0            # [deg]
END_TIME = 12.0              # [s]
STUDY_END_TIME = 2.0         # [s], the fixed-step runs
# Fixed steps of the time-step study [s]: the speed at contact, sqrt(2 g DROP) = 4.43 m/s,
# over the sphere's first cells (about 4 mm) gives a Courant number of 1.1 per
# millisecond of step.
TANK_RADIUS = 8.0            # [m]
DAMPING_START = 3.0          # [m] from the axis
DAMPING_RATE = 3.0           # [1/s]
FIXED_STEPS = {"1e-2": 1e-2, "5e-3": 5e-3, "1e-3": 1e-3, "5e-4": 5e-4}
# Mesh motion layers [m, from the band of heights the sphere spans]: rigid within 2 R, so
# the sphere's own blocks and the waterline band around it move unchanged; fixed beyond
# 4.2 m, as far as the tank allows (its bottom lies 4.4 m below the sphere, its top 4.9 m
# above), so the 1.1 m travel is spread over 4 m of cells (the cosine blend's steepest part
# shrinks or stretches them by pi/2 x 1.1 / 4 = 43 %).
LAYER_RIGID = 2 * RADIUS
LAYER_FIXED = 4.2


def base_case():
    share = math.sin(math.radians(WEDGE_ANGLE)) / (2 * math.pi)  # the wedge's part
    volume = 4.0 / 3.0 * math.pi * RADIUS ** 3
    start = RADIUS + DROP  # the centre's height at the release [m]
    gyration = math.sqrt(0.4) * RADIUS  # solid sphere
    return {
        "keelson": 1,
        "name": "waterEntry",
        "description": ("Water entry of a sphere (R = 0.1 m, 500 kg/m^3) released with its "
                        "lowest point 1 m above still water; axisymmetric 5-degree wedge of an "
                        "8 m radius tank, waves damped beyond 3 m; written by tests/validation/WaterEntry/makeCases.py"),
        "mesh": {
            "type": "axisymmetricSphereInTank",
            "radius": RADIUS,
            "centreHeight": 0.0,  # meshed floating half submerged
            "squareHalfWidth": 0.16,
            "tankRadius": TANK_RADIUS,
            "tankBottom": -4.5,
            "tankTop": 5.0,
            "tangentialCells": 12,
            "radialCells": 8,
            "radialExpansion": 3,
            "wedgeAngle": WEDGE_ANGLE,
            "walls": {
                # 60 cells growing by 4.3 % a cell reach 4 m; 76 reach 8 m.
                "side": {"patch": "walls", "cells": 76, "expansion": 23.5},
                "bottom": {"patch": "walls", "cells": 130, "expansion": 3},
                "top": {"patch": "atmosphere", "type": "patch", "cells": 30, "expansion": 2},
            },
        },
        "fluids": {
            "water": {"density": 1000, "kinematicViscosity": 1e-6},
            "air": {"density": 1, "kinematicViscosity": 1.48e-5},
            "surfaceTension": 0.07,
            "gravity": [0, 0, -9.81],
            "hydrostaticReference": [0, 0, 0],
        },
        "initialConditions": {
            "U": [0, 0, 0],
            "p_rgh": 0,
            "hydrostaticPressure": True,
            "alpha": {"value": 0, "regions": [
                # The whole tank below the still waterline: a tank left partly dry would
                # empty its water sideways. By volume fraction: the start pose stretches the
                # rows the waterline crosses alike in every column, so taking whole cells by
                # their centres would set the level off by up to half a row everywhere
                # (measured: 14 mm, 0.039 m^3 too much water in the wedge).
                {"box": {"min": [-2 * TANK_RADIUS] * 3, "max": [2 * TANK_RADIUS] * 2 + [0]},
                 "value": 1, "fill": "volumeFraction"}]},
        },
        "boundaryConditions": {
            "body": {"U": {"type": "movingWallVelocity"}, "p_rgh": {"type": "fixedFluxPressure"},
                     "alpha": {"type": "zeroGradient"}},
            "walls": {"U": {"type": "noSlip"}, "p_rgh": {"type": "fixedFluxPressure"},
                      "alpha": {"type": "zeroGradient"}},
            "atmosphere": {"U": {"type": "pressureInletOutletVelocity"},
                           "p_rgh": {"type": "totalPressure", "p0": 0},
                           "alpha": {"type": "inletOutlet", "inletValue": 0}},
            "front": {"U": {"type": "wedge"}, "p_rgh": {"type": "wedge"}, "alpha": {"type": "wedge"}},
            "back": {"U": {"type": "wedge"}, "p_rgh": {"type": "wedge"}, "alpha": {"type": "wedge"}},
        },
        "waveDamping": [{"name": "tankWall", "type": "radial", "origin": [0, 0, 0],
                         "direction": [0, 0, 1], "start": DAMPING_START, "end": TANK_RADIUS,
                         "rate": DAMPING_RATE}],
        "motion": {
            "patches": ["body"],
            "mass": SPHERE_DENSITY * volume * share,
            "centreOfMass": [0, 0, 0],
            "initialDisplacement": [0, 0, start],
            "radiiOfGyration": [gyration] * 3,
            "freeDOFs": ["heave"],
            "integrator": "crankNicolson",
            "accelerationRelaxation": 0.55,
            "meshMotion": {"mode": "innerRegion", "innerRegionAxis": [0, 0, 1],
                           "innerDistance": LAYER_RIGID, "outerDistance": LAYER_FIXED,
                           "slipPatches": ["walls"]},
        },
        "solver": {
            "endTime": END_TIME,
            "deltaT": 0.001,
            "adjustTimeStep": True,
            "maxCo": 0.5,
            "maxAlphaCo": 0.5,
            "maxDeltaT": 0.002,
            "nOuterCorrectors": 3,
            "nCorrectors": 2,
            "momentumPredictor": True,
            "threads": 1,
        },
        "output": {"writeInterval": 0.1, "directory": "results"},
        "monitors": {"waterVolume": True},
        "figures": [{"name": "displacement", "kind": "motions"},
                    {"name": "force", "kind": "forces"},
                    {"name": "alpha", "kind": "slice", "every": 0.5, "field": "alpha",
                     "camera": "side", "slice": {"origin": [0, 0, 0], "normal": [0, 1, 0]}}],
    }


def main():
    out = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else (
        pathlib.Path(__file__).resolve().parents[3] / "resources" / "cases" / "waterEntry")
    out.mkdir(parents=True, exist_ok=True)
    cases = {"waterEntry": base_case()}
    for label, step in FIXED_STEPS.items():
        case = base_case()
        case["name"] = "waterEntry-dt" + label
        case["description"] += "; fixed time step %s s" % label
        case["solver"].update({"deltaT": step, "adjustTimeStep": False,
                               "endTime": STUDY_END_TIME,
                               "alpha": {"mulesCorrector": True},
                               "divergence": {"maxCourant": 100}})
        case["figures"] = []
        cases[case["name"]] = case
    for name, case in cases.items():
        path = out / (name + ".json")
        path.write_text(json.dumps(case, indent=1) + "\n")
        print(path)


if __name__ == "__main__":
    main()
