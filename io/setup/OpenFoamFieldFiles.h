#pragma once
// The initial fields of an export to OpenFOAM (io/setup/OpenFoamExport.h) as interFoam's
// field files: the cell values (uniform when all are equal) and each patch's condition
// translated from the case's /boundaryConditions. A patch of a constraint type (empty,
// wedge, symmetry) takes that type's condition, as OpenFOAM requires; Keelson's symmetry
// condition on a wall or patch becomes slip (U) or zero gradient (scalars), as Keelson
// applies it. A condition without an interFoam equivalent throws CaseSetupError naming
// the case file and /boundaryConditions/PATCH/FIELD.

#include <filesystem>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "io/openfoam/FoamInput.h"
#include "solver/mesh/PolyMesh.h"

namespace keelson {

// `keelsonName` is U, p_rgh or alpha (its conditions in `boundaryConditions`); `object`
// is interFoam's file name (U, p_rgh, alpha.water).
std::string openFoamFieldFile(const std::string& object, const char* className,
                              const char* dimensions, const ScalarList& cells, const PolyMesh& mesh,
                              const nlohmann::json& boundaryConditions,
                              const std::string& keelsonName, const std::filesystem::path& caseFile,
                              openfoam::FoamFormat format);
std::string openFoamFieldFile(const std::string& object, const char* className,
                              const char* dimensions, const VectorList& cells, const PolyMesh& mesh,
                              const nlohmann::json& boundaryConditions,
                              const std::string& keelsonName, const std::filesystem::path& caseFile,
                              openfoam::FoamFormat format);

}  // namespace keelson
