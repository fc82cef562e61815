#include "io/case/PatchConsistency.h"

#include <algorithm>
#include <array>
#include <map>

#include "io/case/JsonText.h"
#include "io/case/KeySuggestion.h"

namespace keelson {

namespace {

using Json = nlohmann::json;
using FaceKey = std::array<long, 4>;  // the face's vertex indices, sorted

CaseProblem inconsistency(const std::string& pointer, std::string reason,
                          CaseErrorKind kind = CaseErrorKind::Inconsistent)
{
    CaseProblem problem;
    problem.jsonPointer = pointer;
    problem.reason = std::move(reason);
    problem.kind = kind;
    return problem;
}

FaceKey keyOf(const std::array<long, 4>& face)
{
    FaceKey key = face;
    std::sort(key.begin(), key.end());
    return key;
}

std::string faceText(const Json& face)
{
    std::string text = "face [";
    for (std::size_t i = 0; i < face.size(); ++i) {
        text += (i == 0 ? "" : ", ") + face[i].dump();
    }
    return text + "]";
}

// The six faces of a hex in blockMesh's local numbering (x-min, x-max, y-min, y-max,
// z-min, z-max).
constexpr std::array<std::array<std::size_t, 4>, 6> kHexFaces{
    {{0, 4, 7, 3}, {1, 2, 6, 5}, {0, 1, 5, 4}, {3, 7, 6, 2}, {0, 3, 2, 1}, {4, 5, 6, 7}}};

bool indicesInRange(const Json& indices, long vertexCount, const std::string& pointer,
                    std::vector<CaseProblem>& problems)
{
    bool ok = true;
    for (std::size_t k = 0; k < indices.size(); ++k) {
        const long index = indices[k].get<long>();
        if (index >= vertexCount) {
            problems.push_back(inconsistency(jsonPointerChild(pointer, k),
                                             "vertex " + std::to_string(index) +
                                                 " does not exist: the mesh has " +
                                                 std::to_string(vertexCount) + " vertices (0 to " +
                                                 std::to_string(vertexCount - 1) + ")"));
            ok = false;
        }
    }
    return ok;
}

}  // namespace

std::optional<std::vector<MeshPatch>> checkBlockMesh(const Json& mesh,
                                                     std::vector<CaseProblem>& problems)
{
    if (mesh.at("type") != "blocks") {
        return std::nullopt;
    }
    const long vertexCount = static_cast<long>(mesh.at("vertices").size());

    // How many blocks have each face: 1 on the boundary, 2 between blocks.
    std::map<FaceKey, int> blockFaces;
    bool indicesOk = true;
    const Json& blocks = mesh.at("blocks");
    for (std::size_t b = 0; b < blocks.size(); ++b) {
        const Json& vertices = blocks[b].at("vertices");
        if (!indicesInRange(vertices, vertexCount,
                            jsonPointerChild(jsonPointerChild("/mesh/blocks", b), "vertices"),
                            problems)) {
            indicesOk = false;
            continue;
        }
        for (const auto& local : kHexFaces) {
            std::array<long, 4> face{};
            for (std::size_t i = 0; i < 4; ++i) {
                face[i] = vertices[local[i]].get<long>();
            }
            ++blockFaces[keyOf(face)];
        }
    }

    std::vector<MeshPatch> patches;
    std::map<FaceKey, std::string> assigned;  // face -> patch that has it
    const Json& patchList = mesh.at("patches");
    for (std::size_t p = 0; p < patchList.size(); ++p) {
        const std::string patchPointer = jsonPointerChild("/mesh/patches", p);
        const std::string name = patchList[p].at("name").get<std::string>();
        const auto same = std::find_if(patches.begin(), patches.end(),
                                       [&](const MeshPatch& patch) { return patch.name == name; });
        if (same != patches.end()) {
            problems.push_back(
                inconsistency(jsonPointerChild(patchPointer, "name"),
                              "patch '" + name + "' is already defined at " + same->pointer));
        } else {
            patches.push_back({name, patchList[p].at("type").get<std::string>(), patchPointer});
        }
        const Json& faces = patchList[p].at("faces");
        for (std::size_t f = 0; f < faces.size(); ++f) {
            const std::string facePointer =
                jsonPointerChild(jsonPointerChild(patchPointer, "faces"), f);
            if (!indicesInRange(faces[f], vertexCount, facePointer, problems) || !indicesOk) {
                continue;
            }
            std::array<long, 4> face{};
            for (std::size_t i = 0; i < 4; ++i) {
                face[i] = faces[f][i].get<long>();
            }
            const FaceKey key = keyOf(face);
            const auto found = blockFaces.find(key);
            if (found == blockFaces.end()) {
                problems.push_back(
                    inconsistency(facePointer, faceText(faces[f]) + " is not a face of any block"));
            } else if (found->second > 1) {
                problems.push_back(inconsistency(
                    facePointer,
                    faceText(faces[f]) + " lies between two blocks, inside the domain"));
            } else if (const auto owner = assigned.find(key); owner != assigned.end()) {
                problems.push_back(inconsistency(
                    facePointer,
                    faceText(faces[f]) + " is already in patch '" + owner->second + "'"));
            } else {
                assigned.emplace(key, name);
            }
        }
    }

    if (indicesOk) {
        const long unnamed = std::count_if(
            blockFaces.begin(), blockFaces.end(),
            [&](const auto& face) { return face.second == 1 && assigned.count(face.first) == 0; });
        if (unnamed > 0) {
            const Json& fallback = mesh.at("defaultPatch");
            const std::string name = fallback.at("name").get<std::string>();
            const auto same =
                std::find_if(patches.begin(), patches.end(),
                             [&](const MeshPatch& patch) { return patch.name == name; });
            if (same != patches.end()) {
                problems.push_back(
                    inconsistency("/mesh/defaultPatch/name",
                                  std::to_string(unnamed) +
                                      " boundary block faces are in no patch and would go to '" +
                                      name + "', which is already defined at " + same->pointer));
            } else {
                patches.push_back(
                    {name, fallback.at("type").get<std::string>(), "/mesh/defaultPatch"});
            }
        }
    }
    return patches;
}

void checkPatchConditions(const Json& boundaryConditions, const std::vector<MeshPatch>& patches,
                          std::vector<CaseProblem>& problems)
{
    std::vector<std::string> names;
    for (const MeshPatch& patch : patches) {
        names.push_back(patch.name);
    }
    // Reported after the conditions for unknown patches, whose "did you mean" explains them.
    std::vector<CaseProblem> missing;
    for (const MeshPatch& patch : patches) {
        if (!boundaryConditions.contains(patch.name)) {
            missing.push_back(inconsistency("/boundaryConditions",
                                            "missing conditions for patch '" + patch.name +
                                                "' (type " + patch.type + ", defined at " +
                                                patch.pointer + ")",
                                            CaseErrorKind::MissingKey));
        }
    }
    for (auto it = boundaryConditions.begin(); it != boundaryConditions.end(); ++it) {
        const std::string pointer = jsonPointerChild("/boundaryConditions", it.key());
        const auto patch = std::find_if(patches.begin(), patches.end(),
                                        [&](const MeshPatch& p) { return p.name == it.key(); });
        if (patch == patches.end()) {
            problems.push_back(inconsistency(
                pointer, "the mesh has no patch '" + it.key() + "'" + didYouMean(it.key(), names),
                CaseErrorKind::UnknownKey));
            continue;
        }
        const bool constraint =
            patch->type == "empty" || patch->type == "symmetry" || patch->type == "wedge";
        for (auto field = it.value().begin(); field != it.value().end(); ++field) {
            const std::string type = field.value().at("type").get<std::string>();
            const std::string typePointer =
                jsonPointerChild(jsonPointerChild(pointer, field.key()), "type");
            const bool constraintType = type == "empty" || type == "symmetry" || type == "wedge";
            if (constraint && type != patch->type) {
                problems.push_back(inconsistency(
                    typePointer, "patch '" + patch->name + "' is of type " + patch->type +
                                     ", so its " + field.key() + " condition must be '" +
                                     patch->type + "', not '" + type + "'"));
            } else if (!constraint && constraintType) {
                problems.push_back(inconsistency(
                    typePointer, "'" + type + "' conditions belong on patches of type " + type +
                                     "; '" + patch->name + "' is of type " + patch->type));
            } else if (type == "wallFunction" && patch->type != "wall") {
                problems.push_back(inconsistency(
                    typePointer,
                    "wall functions need a wall; '" + patch->name + "' is of type " + patch->type));
            }
        }
    }
    problems.insert(problems.end(), missing.begin(), missing.end());
}

}  // namespace keelson
