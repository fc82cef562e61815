#pragma once
// Writes a PolyMesh as an OpenFOAM polyMesh folder (points, faces, owner, neighbour,
// boundary), readable by OpenFOAM (checked with v1912's checkMesh) and by readPolyMesh.
//
// ASCII writes faces as a faceList and numbers that read back exactly; binary writes
// faces as a faceCompactList with 32-bit labels and 64-bit scalars, as OpenFOAM does.
// With `compress`, every file but boundary is gzip-compressed to NAME.gz (OpenFOAM's
// `writeCompression on` leaves boundary uncompressed too); the other variant of each file
// is removed. Patch types are written as toString(PatchType) names, so a symmetryPlane
// read in is written back as symmetry.
//
// Example:
//   openfoam::writePolyMesh(mesh, caseDir / "constant" / "polyMesh",
//                           {openfoam::FoamFormat::Binary, false});

#include <filesystem>

#include "io/openfoam/FoamInput.h"
#include "solver/mesh/PolyMesh.h"

namespace keelson::openfoam {

struct PolyMeshWriteOptions {
    FoamFormat format = FoamFormat::Ascii;
    bool compress = false;
};

// Creates the folder if needed. Throws std::runtime_error naming the file on failure.
void writePolyMesh(const PolyMesh& mesh, const std::filesystem::path& polyMeshDir,
                   const PolyMeshWriteOptions& options = {});

}  // namespace keelson::openfoam
