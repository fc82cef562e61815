#include "solver/forces/PatchSelection.h"

#include <algorithm>
#include <stdexcept>

namespace keelson {

namespace {

std::string patchNames(const PolyMesh& mesh)
{
    std::string names;
    for (const Patch& patch : mesh.patches()) {
        if (!names.empty()) names += ", ";
        names += "'" + patch.name + "'";
    }
    return names.empty() ? "none" : names;
}

}  // namespace

LabelList findPatches(const PolyMesh& mesh, const std::vector<std::string>& names)
{
    LabelList indices;
    indices.reserve(names.size());
    for (const std::string& name : names) {
        const Label index = mesh.findPatch(name);
        if (index < 0) {
            throw std::invalid_argument("forces: unknown patch '" + name +
                                        "'; the mesh has the patches " + patchNames(mesh));
        }
        if (std::find(indices.begin(), indices.end(), index) != indices.end()) {
            throw std::invalid_argument("forces: patch '" + name +
                                        "' is listed twice (its faces would count twice)");
        }
        indices.push_back(index);
    }
    return indices;
}

void checkPatchIndices(const PolyMesh& mesh, std::span<const Label> patches,
                       const std::string& what)
{
    const auto nPatches = static_cast<Label>(mesh.patches().size());
    for (std::size_t i = 0; i < patches.size(); ++i) {
        const Label p = patches[i];
        if (p < 0 || p >= nPatches) {
            throw std::invalid_argument(what + ": patch index " + std::to_string(p) +
                                        " is out of range (the mesh has " +
                                        std::to_string(nPatches) + " patches)");
        }
        if (std::find(patches.begin(), patches.begin() + static_cast<std::ptrdiff_t>(i), p) !=
            patches.begin() + static_cast<std::ptrdiff_t>(i)) {
            throw std::invalid_argument(what + ": patch '" + mesh.patches()[p].name +
                                        "' is listed twice (its faces would count twice)");
        }
    }
}

void checkListSize(std::size_t size, Label expected, const std::string& what,
                   const std::string& list, const std::string& perWhat)
{
    if (size != static_cast<std::size_t>(expected)) {
        throw std::invalid_argument(what + ": " + list + " has " + std::to_string(size) +
                                    " values, expected " + std::to_string(expected) + " (one per " +
                                    perWhat + ")");
    }
}

}  // namespace keelson
