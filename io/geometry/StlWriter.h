#pragma once
// Writes a TriSurface as STL: binary (compact, one solid) or ASCII with one solid per
// region, named after it, which is how OpenFOAM's snappyHexMesh and surfaceFeatureExtract
// tell the regions of constant/triSurface/*.stl apart. Normals are the triangles'
// right-hand normals (zero for a degenerate triangle). Coordinates are written as the
// format stores them: 32-bit floats in binary, 9 significant digits (float round trip) in
// ASCII.

#include <filesystem>

#include "solver/geometry/TriSurface.h"

namespace keelson {

enum class StlEncoding { Binary, Ascii };

// Throws std::runtime_error naming the file when it cannot be written.
void writeStl(const std::filesystem::path& file, const TriSurface& surface,
              StlEncoding encoding = StlEncoding::Binary);

}  // namespace keelson
