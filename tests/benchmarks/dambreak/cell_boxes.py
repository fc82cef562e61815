"""The cells of an OpenFOAM polyMesh made only of axis-aligned boxes (what blockMesh
makes of the damBreak tutorial): per cell its bounds, from points, faces and owner /
neighbour. The line measures of measures.py need nothing more, and a mesh that is not of
this kind is refused rather than measured wrongly."""

import os

from foam_files import read_list


class CellBoxes:
    def __init__(self, lower, upper):
        self.lower = lower  # per cell (xmin, ymin, zmin) [m]
        self.upper = upper  # per cell (xmax, ymax, zmax) [m]

    def __len__(self):
        return len(self.lower)

    def centre(self, cell):
        return tuple(0.5 * (a + b) for a, b in zip(self.lower[cell], self.upper[cell]))

    def width(self, cell, axis):
        return self.upper[cell][axis] - self.lower[cell][axis]


def read_cell_boxes(poly_mesh_dir):
    points = read_list(os.path.join(poly_mesh_dir, 'points'))
    faces = read_list(os.path.join(poly_mesh_dir, 'faces'))
    owner = read_list(os.path.join(poly_mesh_dir, 'owner'))
    neighbour = read_list(os.path.join(poly_mesh_dir, 'neighbour'))
    n_cells = max(owner) + 1
    cell_points = [set() for _ in range(n_cells)]
    for f, face in enumerate(faces):
        cell_points[owner[f]].update(face)
        if f < len(neighbour):
            cell_points[neighbour[f]].update(face)
    lower, upper = [], []
    for c, ids in enumerate(cell_points):
        xyz = [points[i] for i in ids]
        lo = tuple(min(p[k] for p in xyz) for k in range(3))
        hi = tuple(max(p[k] for p in xyz) for k in range(3))
        # A box has 8 points, each at a corner of its bounds, to a millionth of the cell's
        # size: blockMesh writes points to 10 digits, and on the tutorial refined x8 one
        # edge of a cell 7.5e-4 m wide ended at x = 0.3077496587 and 0.3077496588 m (a
        # billionth of the size refused it). A cell that is not a box is off by far more.
        tol = 1e-6 * max(h - l for l, h in zip(lo, hi))
        corner = all(all(abs(p[k] - lo[k]) <= tol or abs(p[k] - hi[k]) <= tol
                         for k in range(3)) for p in xyz)
        if len(ids) != 8 or not corner:
            raise ValueError('%s: cell %d is not an axis-aligned box (%d points); the '
                             'damBreak measures need a blockMesh of boxes'
                             % (poly_mesh_dir, c, len(ids)))
        lower.append(lo)
        upper.append(hi)
    return CellBoxes(lower, upper)
