#pragma once
// Checks that tie the mesh's patches to the rest of a case: a block mesh whose faces are
// faces of its blocks, and boundary conditions for exactly the patches the mesh has, of
// kinds the patch types allow. Run on a schema-valid case with defaults filled in.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/case/CaseProblem.h"

namespace keelson {

struct MeshPatch {
    std::string name;
    std::string type;     // wall, patch, symmetry, empty, wedge
    std::string pointer;  // where the case defines it
};

// The patches a block mesh will have, in order, the default patch last when some
// boundary block face is named in no patch; nullopt for a mesh read from OpenFOAM, whose
// patches are known only once it is read. Appends what is wrong with the description:
// vertex indices beyond the vertex list, patch faces that are no block face or lie
// between two blocks or are named twice, patch names given twice.
std::optional<std::vector<MeshPatch>> checkBlockMesh(const nlohmann::json& mesh,
                                                     std::vector<CaseProblem>& problems);

// Every patch has conditions, every condition names a patch, and constraint patches
// (empty, symmetry, wedge) carry the matching condition on every field and only they do;
// wall functions sit on walls only.
void checkPatchConditions(const nlohmann::json& boundaryConditions,
                          const std::vector<MeshPatch>& patches,
                          std::vector<CaseProblem>& problems);

}  // namespace keelson
