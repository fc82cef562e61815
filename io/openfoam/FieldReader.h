#pragma once
// Reads what Keelson needs of OpenFOAM's field files: the cell values of a volScalarField
// or volVectorField (`internalField uniform V;` or `nonuniform List<...> N(...)`, ASCII or
// binary, NAME or NAME.gz) and the value of a uniformDimensionedVectorField such as
// constant/g. The boundaryField is not read. Errors throw std::runtime_error as
// "FILE:LINE: reason", naming the entry.
//
// Example:
//   const ScalarList alpha = openfoam::readCellScalars(caseDir / "0.4" / "alpha.water", nCells);

#include <filesystem>

#include "solver/core/Types.h"

namespace keelson::openfoam {

// The internal field of a volScalarField with `nCells` cells.
ScalarList readCellScalars(const std::filesystem::path& file, Label nCells);
// The internal field of a volVectorField with `nCells` cells.
VectorList readCellVectors(const std::filesystem::path& file, Label nCells);
// The `value` of a uniformDimensionedVectorField (constant/g).
Vec3 readUniformVector(const std::filesystem::path& file);

}  // namespace keelson::openfoam
