#!/usr/bin/env python3
"""The state of the water in snapshots of a water-entry run: its kinetic energy, where it
sits, and the still level by distance from the axis (tests/validation/WaterEntry/README.md
quotes these). Reads the .vtu files Keelson writes with the Python standard library.

    waterState.py RESULTS/fields/NAME_000080.vtu [more .vtu ...] [--wedge-angle 5]

Per snapshot:
  - the kinetic energy of the water, sum of 1/2 rho_w alpha |U|^2 V, and of the air, in the
    wedge as meshed [J], the water's also in three rings (r < 1 m, 1-3 m, > 3 m) of the
    cells that are all water (alpha > 0.99), so that energy in the interface cells, which
    move with the air above them, is told apart from energy in the water below;
  - the water level [mm] by rings of distance from the axis: per column of cells (the
    cells sharing a radial extent) the height of its bottom plus the sum of alpha dz, the
    rings' area-weighted means. Columns are found only where the mesh is made of them
    (away from the sphere's own blocks, r >= 0.15 m).
A cell's volume is taken as that of the wedge cell spanning its radial and vertical
extent, exact for the tank's cells and approximate for the sphere's blocks.
"""

import argparse
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..',
                                'benchmarks', 'dambreak'))
from vtu_reader import VtuFile  # noqa: E402

WATER_DENSITY = 1000.0  # [kg/m^3], the case's
AIR_DENSITY = 1.0
LEVEL_BOTTOM = -0.15    # [m]: columns are summed from here up
RINGS = [(0.15, 0.2), (0.2, 0.3), (0.3, 0.5), (0.5, 1.0), (1.0, 2.0), (2.0, 4.0), (4.0, 8.0)]


def state(path, wedge_angle):
    vtu = VtuFile(path)
    alpha = vtu.cell_array('alpha')
    velocity = vtu.cell_vectors('U')
    water = air = 0.0
    rings = {'r < 1 m': 0.0, 'r 1-3 m': 0.0, 'r > 3 m': 0.0}
    columns = {}
    for cell, points in enumerate(vtu.cell_points()):
        radii = [math.hypot(p[0], p[1]) for p in points]
        heights = [p[2] for p in points]
        r0, r1, z0, z1 = min(radii), max(radii), min(heights), max(heights)
        volume = 0.5 * wedge_angle * (r1 * r1 - r0 * r0) * (z1 - z0)
        u2 = sum(u * u for u in velocity[cell])
        a = alpha[cell]
        water += 0.5 * WATER_DENSITY * a * u2 * volume
        air += 0.5 * AIR_DENSITY * (1 - a) * u2 * volume
        if a > 0.99:
            r = 0.5 * (r0 + r1)
            ring = 'r < 1 m' if r < 1 else 'r 1-3 m' if r < 3 else 'r > 3 m'
            rings[ring] += 0.5 * WATER_DENSITY * a * u2 * volume
        if z0 >= LEVEL_BOTTOM - 1e-9 and z1 <= 0.6:
            column = columns.setdefault((round(r0, 4), round(r1, 4)), [0.0, 9.0])
            column[0] += a * (z1 - z0)
            column[1] = min(column[1], z0)
    levels = []
    for r0, r1 in RINGS:
        inside = [(key, c) for key, c in columns.items()
                  if r0 <= 0.5 * (key[0] + key[1]) < r1 and c[1] < LEVEL_BOTTOM + 0.05]
        area = sum(k[1] ** 2 - k[0] ** 2 for k, _ in inside)
        levels.append(1000 * sum((k[1] ** 2 - k[0] ** 2) * (c[1] + c[0]) for k, c in inside)
                      / area if area > 0 else float('nan'))
    return vtu.time_value(), water, rings, air, levels


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('snapshots', nargs='+')
    parser.add_argument('--wedge-angle', type=float, default=5.0, help='[deg]')
    args = parser.parse_args()
    print('water level [mm] in the rings ' + ', '.join('%g-%g' % r for r in RINGS) + ' m')
    for path in args.snapshots:
        t, water, rings, air, levels = state(path, math.radians(args.wedge_angle))
        print('t = %.2f s: water %.4f J (all-water cells: %s), air %.5f J; level %s'
              % (t, water, ', '.join('%s %.4f' % kv for kv in rings.items()), air,
                 ' '.join('%+.2f' % v for v in levels)))


if __name__ == '__main__':
    main()
