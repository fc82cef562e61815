"""Water height at a vertical gauge line and surge front along a horizontal line, from a
cell field of alpha on a mesh of boxes (cell_boxes.py). The same functions measure
Keelson's and interFoam's fields, so a difference between the two is the solvers' and
not the post-processing's.

Each measure also returns the width, along its line, of the cell where the measured
value lies: the comparison tolerance is counted in those cell widths."""

X, Y, Z = 0, 1, 2


def _mid_depth(boxes):
    """The depth of the measuring lines: the centre of the cell layer nearest to halfway
    through the mesh (the lower of two as near), so that it lies inside one layer and not
    on the faces between two. The one-cell-deep 2D case has one layer; a 3D case
    (BENCH_DEPTH_CELLS) as many as it is cells deep."""
    lowest = min(boxes.lower[c][Z] for c in range(len(boxes)))
    highest = max(boxes.upper[c][Z] for c in range(len(boxes)))
    middle = 0.5 * (lowest + highest)
    tolerance = 1e-6 * (highest - lowest)
    centres = sorted({boxes.centre(c)[Z] for c in range(len(boxes))})
    nearest = min(abs(z - middle) for z in centres)
    return next(z for z in centres if abs(z - middle) <= nearest + tolerance)


def _cells_crossing(boxes, axis, coordinate):
    """Cells whose [lower, upper) range along `axis` holds `coordinate` and whose depth
    range holds the mid-depth plane, ordered along the other in-plane axis."""
    along = Y if axis == X else X
    z = _mid_depth(boxes)
    cells = [c for c in range(len(boxes))
             if boxes.lower[c][axis] <= coordinate < boxes.upper[c][axis]
             and boxes.lower[c][Z] <= z < boxes.upper[c][Z]]
    if not cells:
        raise ValueError('no cell at %s = %g m' % ('xy'[axis], coordinate))
    return sorted(cells, key=lambda c: boxes.lower[c][along])


def gauge_height(boxes, alpha, x):
    """Water height at the vertical line through x: the exact integral of the cell-wise
    constant alpha along the line, h = sum(alpha_c * dy_c) [m]. Returns (h, dy of the cell
    holding the height h above the lowest cell's bottom)."""
    column = _cells_crossing(boxes, X, x)
    height = sum(alpha[c] * boxes.width(c, Y) for c in column)
    level = boxes.lower[column[0]][Y] + height
    at = next((c for c in column if boxes.lower[c][Y] <= level < boxes.upper[c][Y]),
              column[-1])
    return height, boxes.width(at, Y)


def front_position(boxes, alpha, y):
    """Surge front along the horizontal line through y: the largest x where water
    (alpha >= 0.5) gives way to air (linear interpolation of alpha between the two cell
    centres) or meets a wall (the face of the last wet cell before a gap in the row, i.e.
    an obstacle, or the end wall). 0 when no cell of the row is wet. Returns (x, dx of the
    cell holding x)."""
    row = _cells_crossing(boxes, Y, y)
    front, at = 0.0, row[0]
    for i, c in enumerate(row):
        if alpha[c] < 0.5:
            continue
        following = row[i + 1] if i + 1 < len(row) else None
        touches = following is not None and \
            abs(boxes.lower[following][X] - boxes.upper[c][X]) <= 1e-9 * boxes.width(c, X)
        if not touches:
            x, cell = boxes.upper[c][X], c
        elif alpha[following] < 0.5:
            xc, xn = boxes.centre(c)[X], boxes.centre(following)[X]
            x = xc + (alpha[c] - 0.5) / (alpha[c] - alpha[following]) * (xn - xc)
            cell = c if x < boxes.upper[c][X] else following
        else:
            continue
        if x > front:
            front, at = x, cell
    return front, boxes.width(at, X)
