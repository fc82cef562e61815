#pragma once
// Reads what Keelson needs of OpenFOAM's field files: the cell values of a volScalarField
// or volVectorField (`internalField uniform V;` or `nonuniform List<...> N(...)`, ASCII or
// binary, NAME or NAME.gz), the face values its patches write (`value`, uniform or not;
// a condition without one, such as zeroGradient or empty, has none), and the value of a
// uniformDimensionedVectorField such as constant/g. Errors throw std::runtime_error as
// "FILE:LINE: reason", naming the entry.
//
// Example:
//   const auto alpha = openfoam::readScalarField(caseDir / "0.4" / "alpha.water", nCells);
//   alpha.cells; alpha.patches.at("lowerWall");

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "solver/core/Types.h"

namespace keelson::openfoam {

template <class T>
struct FieldValues {
    std::vector<T> cells;
    // Per patch that writes a `value`: one value per face, or a single value when uniform.
    std::map<std::string, std::vector<T>> patches;
};

// A volScalarField / volVectorField with `nCells` cells.
FieldValues<Scalar> readScalarField(const std::filesystem::path& file, Label nCells);
FieldValues<Vec3> readVectorField(const std::filesystem::path& file, Label nCells);
// Only the cell values.
ScalarList readCellScalars(const std::filesystem::path& file, Label nCells);
VectorList readCellVectors(const std::filesystem::path& file, Label nCells);
// The `value` of a uniformDimensionedVectorField (constant/g).
Vec3 readUniformVector(const std::filesystem::path& file);

}  // namespace keelson::openfoam
