#pragma once
// A run's mesh with one snapshot's fields attached, as the VTK data the scene draws: a
// shallow copy of the mesh's cells (sharing points and connectivity) with the cell arrays
// named as in a results file (ResultsLayout.h: "alpha", "U", "p", "p_rgh").

#include <vtkSmartPointer.h>

#include "gui/run/RunSnapshot.h"

class vtkUnstructuredGrid;

namespace keelson::gui {

// Throws std::invalid_argument when the snapshot's fields do not have one value per cell.
vtkSmartPointer<vtkUnstructuredGrid> gridWithFields(const MeshSnapshot& mesh,
                                                    const FieldSnapshot& fields);

}  // namespace keelson::gui
