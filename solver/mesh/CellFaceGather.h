#pragma once
// Face-to-cell sums as gathers, so that cells can be processed by several threads at once.
//
// A face loop that scatters (sum[owner] += F_f, sum[neighbour] -= F_f) cannot run in
// parallel: two faces of one cell would write to it at the same time. A gather lets each
// cell add up the terms of its own faces instead; visiting them in ascending order
// (PolyMesh::cellFaceAddressing) adds every cell's terms in the order of the face loop,
// so the sums are the same to the last bit as the serial scatter's, for any number of
// threads. Faces of empty patches are not visited (they take no part in the
// discretisation).

#include "solver/core/ParallelLoops.h"
#include "solver/mesh/PolyMesh.h"

namespace keelson {

// Calls onOwner(f) for every face f cell c owns and onNeighbour(f) for every internal face
// it neighbours, in ascending face order.
template <class OnOwner, class OnNeighbour>
inline void forEachCellFace(const CellFaceAddressing& cellFaces, Label c, OnOwner&& onOwner,
                            OnNeighbour&& onNeighbour)
{
    for (Label k = cellFaces.start[c]; k < cellFaces.start[c + 1]; ++k) {
        const Label entry = cellFaces.entries[k];
        if (entry >= 0) {
            onOwner(entry);
        } else {
            onNeighbour(~entry);
        }
    }
}

// Σ_f ±term(f) over the faces of cell c (+ where it owns the face, − where it is the
// neighbour), starting from `sum`.
template <class T, class Term>
inline T gatherSigned(const CellFaceAddressing& cellFaces, Label c, T sum, Term&& term)
{
    forEachCellFace(
        cellFaces, c, [&](Label f) { sum += term(f); }, [&](Label f) { sum -= term(f); });
    return sum;
}

// body(f) for every face, the internal faces and the boundary faces each shared out among
// the threads, for loops where the two kinds cost differently (an internal face reads two
// cells, a boundary face one): halving all faces at once gave one thread the internal
// faces and left the other, with the boundary ones, waiting. Halving the internal faces
// keeps each thread on the faces of the cells it has in the cell loops (the faces are
// ordered by owner).
template <class Body>
void parallelForFaces(Label nInternal, Label nFaces, Body&& body)
{
    parallelParts(nFaces, [&](auto&& part) {
        part(nInternal, [&](Label first, Label last) {
            for (Label f = first; f < last; ++f) body(f);
        });
        part(nFaces - nInternal, [&](Label first, Label last) {
            for (Label f = nInternal + first; f < nInternal + last; ++f) body(f);
        });
    });
}

// One value per cell from cellValue(c), the cells shared out among the threads.
template <class T, class CellValue>
std::vector<T> forEachCell(const PolyMesh& mesh, CellValue&& cellValue)
{
    std::vector<T> result(mesh.nCells());
    parallelFor(mesh.nCells(), [&](Label c) { result[c] = cellValue(c); });
    return result;
}

}  // namespace keelson
