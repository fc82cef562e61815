#pragma once
// A set of boundary patches of a PolyMesh, chosen by name or by index, over which the
// forces and areas in this folder are summed (a hull split into "hull" and "transom",
// the blades of a propeller, the faces of a floating box).

#include <span>
#include <string>
#include <vector>

#include "solver/core/Types.h"
#include "solver/mesh/PolyMesh.h"

namespace keelson {

// Indices of the named patches, in the order given. Throws std::invalid_argument naming
// the unknown name and the patches the mesh has, or a name given twice (its faces would
// count twice).
LabelList findPatches(const PolyMesh& mesh, const std::vector<std::string>& names);

// Throws std::invalid_argument when an index is not a patch of the mesh or is listed
// twice; `what` names the caller in the message.
void checkPatchIndices(const PolyMesh& mesh, std::span<const Label> patches,
                       const std::string& what);

// Throws std::invalid_argument when a per-face or per-cell list has the wrong length,
// naming the list, its length and the expected length.
void checkListSize(std::size_t size, Label expected, const std::string& what,
                   const std::string& list, const std::string& perWhat);

}  // namespace keelson
