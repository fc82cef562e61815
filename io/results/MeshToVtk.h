#pragma once
// Converts a PolyMesh to VTK data sets: the cells to a vtkUnstructuredGrid (a cell that is
// topologically a hexahedron becomes VTK_HEXAHEDRON, any other cell VTK_POLYHEDRON with
// outward-oriented faces) and the boundary faces to a vtkPolyData of polygons tagged with
// their patch.

#include <array>
#include <optional>

#include <vtkSmartPointer.h>

#include "solver/mesh/PolyMesh.h"

class vtkPolyData;
class vtkUnstructuredGrid;

namespace keelson::results {

// The eight points of `cell` in VTK_HEXAHEDRON order (0-1-2-3 a face whose right-hand
// normal points into the cell, 4-7 the points joined to 0-3 by an edge each), or nullopt
// when the cell is not bounded by six quadrilaterals meeting like a hexahedron's.
std::optional<std::array<Label, 8>> hexahedronPoints(const PolyMesh& mesh, Label cell);

vtkSmartPointer<vtkUnstructuredGrid> cellsToVtk(const PolyMesh& mesh);

// The faces of every patch but the empty ones, in mesh order. Cell data "patch" (int, index
// into mesh.patches()); field data "patchNames" and "patchTypes" (strings, one per patch,
// the empty ones too, types as toString(PatchType)). Empty patches are the front and back
// planes of a one-cell-thick 2D mesh: they take no part in the discretisation, are never
// drawn (render/PatchColours), and held all but 832 of the 73,408 boundary faces of the
// 36,288-cell dam break, whose boundary file took longer to write than its cells'. A mesh
// with an empty patch also gets field data "thicknessDirection" (3 components), the unit
// normal of its first face: the direction a 2D mesh is one cell thick.
vtkSmartPointer<vtkPolyData> boundaryToVtk(const PolyMesh& mesh);

// The boundary faces boundaryToVtk keeps, in its order, as indices among the boundary
// faces (face − nInternalFaces()).
LabelList boundaryFacesToVtk(const PolyMesh& mesh);

}  // namespace keelson::results
