#pragma once
// Writes a PolyMesh with cell fields to a VTK XML unstructured grid (.vtu), and its boundary
// patches but the empty ones (MeshToVtk.h) with face fields to a VTK XML polydata file
// (.vtp). Both are binary, appended and zlib-compressed (vtkXMLUnstructuredGridWriter /
// vtkXMLPolyDataWriter), readable by ParaView and by ResultsReader.
//
// Besides the fields, each file carries field data "TimeValue" (the time, which ParaView
// shows) and "gravity" (3 components, m/s^2), which the figures use for elevation.
//
// Example:
//   writeVtu(mesh, {{{"alpha", &alpha}, {"p_rgh", &pRgh}}, {{"U", &U}}},
//            {0.35, Vec3(0, 0, -9.81)}, "results/fields/damBreak_000007.vtu");

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "solver/mesh/PolyMesh.h"

namespace keelson::results {

// Named fields; the lists must outlive the call. Cell fields have nCells() values, face
// fields nFaces() - nInternalFaces() values (boundary faces in mesh order; the values on
// empty patches are not written).
struct FieldSet {
    std::vector<std::pair<std::string, const ScalarList*>> scalars;
    std::vector<std::pair<std::string, const VectorList*>> vectors;
};

struct SnapshotInfo {
    double time = 0.0;
    Vec3 gravity = Vec3(0.0, 0.0, -9.81);
};

// Throws std::invalid_argument when a field has the wrong size or no name, and
// std::runtime_error when the file cannot be written.
void writeVtu(const PolyMesh& mesh, const FieldSet& cellFields, const SnapshotInfo& info,
              const std::filesystem::path& file);
void writeBoundaryVtp(const PolyMesh& mesh, const FieldSet& boundaryFaceFields,
                      const SnapshotInfo& info, const std::filesystem::path& file);

}  // namespace keelson::results
