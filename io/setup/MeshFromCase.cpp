#include "io/setup/MeshFromCase.h"

#include <nlohmann/json.hpp>

#include "io/case/CaseFile.h"
#include "io/openfoam/PolyMeshReader.h"
#include "io/setup/CaseRun.h"
#include "solver/mesh/BlockMesher.h"

namespace keelson {

namespace {

BlockMeshDescription blockDescription(const nlohmann::json& mesh)
{
    BlockMeshDescription d;
    d.convertToMeters = mesh.value("convertToMeters", 1.0);
    for (const auto& v : mesh.at("vertices")) {
        d.vertices.emplace_back(v.at(0).get<double>(), v.at(1).get<double>(), v.at(2).get<double>());
    }
    for (const auto& b : mesh.at("blocks")) {
        BlockDescription block;
        for (int i = 0; i < 8; ++i) block.vertices[i] = b.at("vertices").at(i).get<Label>();
        for (int i = 0; i < 3; ++i) block.cells[i] = b.at("cells").at(i).get<Label>();
        if (b.contains("grading")) {
            for (int i = 0; i < 3; ++i) block.simpleGrading[i] = b["grading"].at(i).get<double>();
        }
        d.blocks.push_back(block);
    }
    if (mesh.contains("defaultPatch")) {
        const auto& dp = mesh["defaultPatch"];
        d.defaultPatchName = dp.value("name", d.defaultPatchName);
        d.defaultPatchType =
            patchTypeFromString(dp.value("type", "empty")).value_or(PatchType::Empty);
    }
    for (const auto& p : mesh.value("patches", nlohmann::json::array())) {
        BlockPatchDescription patch;
        patch.name = p.at("name").get<std::string>();
        patch.type = patchTypeFromString(p.value("type", "patch")).value_or(PatchType::Patch);
        for (const auto& f : p.at("faces")) {
            patch.faces.push_back({f.at(0).get<Label>(), f.at(1).get<Label>(),
                                   f.at(2).get<Label>(), f.at(3).get<Label>()});
        }
        d.patches.push_back(std::move(patch));
    }
    return d;
}

}  // namespace

PolyMesh meshFromCase(const nlohmann::json& mesh, const std::filesystem::path& caseFile)
{
    const std::string type = mesh.value("type", "blocks");
    try {
        if (type == "blocks") return generateBlockMesh(blockDescription(mesh));
        if (type == "openfoam") {
            const std::filesystem::path dir =
                resolveCasePath(caseFile, mesh.at("path").get<std::string>());
            if (!std::filesystem::is_directory(dir)) {
                throw CaseSetupError(caseFile.filename().string() + ": /mesh/path: '" +
                                     dir.string() + "' is not a folder");
            }
            return openfoam::readPolyMesh(dir);
        }
    } catch (const CaseSetupError&) {
        throw;
    } catch (const std::exception& e) {
        throw CaseSetupError(caseFile.filename().string() + ": /mesh: " + e.what());
    }
    throw CaseSetupError(caseFile.filename().string() + ": /mesh/type: mesh type '" + type +
                         "' cannot be read by this build");
}

}  // namespace keelson
