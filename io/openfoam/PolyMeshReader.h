#pragma once
// Reads an OpenFOAM polyMesh folder (points, faces, owner, neighbour, boundary) into a
// PolyMesh. Each file may be ASCII or binary (its own FoamFile header says which, with
// label and scalar sizes from `arch`) and may be gzip-compressed (NAME.gz). Faces are
// read as faceList or faceCompactList, whichever the header's class names.
//
// Boundary: each patch's name, type, nFaces and startFace are used; other entries
// (inGroups, physicalType, ...) are ignored. Types: wall, patch, symmetryPlane and
// symmetry (both become PatchType::Symmetry), empty, wedge; any other type (cyclic,
// processor, ...) is rejected, since Keelson has no such boundary.
//
// Errors throw std::runtime_error as "FILE:LINE: reason" for malformed content, or
// naming the folder and the inconsistency (sizes of owner and faces, patch ranges).
//
// Example:
//   const PolyMesh mesh = openfoam::readPolyMesh(caseDir / "constant" / "polyMesh");

#include <filesystem>

#include "solver/mesh/PolyMesh.h"

namespace keelson::openfoam {

PolyMesh readPolyMesh(const std::filesystem::path& polyMeshDir);

}  // namespace keelson::openfoam
