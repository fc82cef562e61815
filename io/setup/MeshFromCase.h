#pragma once
// The mesh a case describes: blocks (the block mesher) or an OpenFOAM polyMesh folder.

#include <filesystem>

#include <nlohmann/json_fwd.hpp>

#include "solver/mesh/PolyMesh.h"

namespace keelson {

// `meshSection` is the case's "mesh" object; relative paths resolve against the case
// file's folder. Throws CaseSetupError (io/setup/CaseRun.h) naming the file and reason.
PolyMesh meshFromCase(const nlohmann::json& meshSection, const std::filesystem::path& caseFile);

}  // namespace keelson
