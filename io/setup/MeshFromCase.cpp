#include "io/setup/MeshFromCase.h"

#include <nlohmann/json.hpp>

#include "io/case/CaseFile.h"
#include "io/openfoam/PolyMeshReader.h"
#include "io/setup/CaseRun.h"
#include "solver/mesh/AxisymmetricSphereInTank.h"
#include "solver/mesh/BlockMesher.h"
#include "solver/mesh/BodyInTankMesh.h"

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

Vec3 vec3(const nlohmann::json& j)
{
    return Vec3(j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>());
}

SphereInTankSettings sphereInTank(const nlohmann::json& mesh)
{
    SphereInTankSettings s;
    s.radius = mesh.at("radius").get<double>();
    s.centre = vec3(mesh.at("centre"));
    s.cubeHalfWidth = mesh.value("cubeHalfWidth", 1.6 * s.radius);
    s.tankMin = vec3(mesh.at("tankMin"));
    s.tankMax = vec3(mesh.at("tankMax"));
    s.nTangential = mesh.value("tangentialCells", s.nTangential);
    s.nRadial = mesh.value("radialCells", s.nRadial);
    s.radialExpansion = mesh.value("radialExpansion", s.radialExpansion);
    const std::string domain = mesh.value("domain", "full");
    s.domain = domain == "quarter" ? SphereInTankSettings::Domain::Quarter
               : domain == "half"  ? SphereInTankSettings::Domain::Half
                                   : SphereInTankSettings::Domain::Full;
    s.bodyPatchName = mesh.value("bodyPatch", s.bodyPatchName);
    const char* sides[] = {"xMin", "xMax", "yMin", "yMax", "zMin", "zMax"};
    const nlohmann::json walls = mesh.value("walls", nlohmann::json::object());
    for (int i = 0; i < 6; ++i) {
        if (!walls.contains(sides[i])) continue;
        const nlohmann::json& w = walls.at(sides[i]);
        TankWall& wall = s.walls[i];
        wall.patchName = w.value("patch", wall.patchName);
        if (w.contains("type")) {
            wall.patchType = w.at("type") == "patch" ? PatchType::Patch : PatchType::Wall;
        }
        wall.cells = w.value("cells", wall.cells);
        wall.expansion = w.value("expansion", wall.expansion);
    }
    return s;
}

TankWall tankWall(const nlohmann::json& w, TankWall wall)
{
    wall.patchName = w.value("patch", wall.patchName);
    if (w.contains("type")) wall.patchType = w.at("type") == "patch" ? PatchType::Patch : PatchType::Wall;
    wall.cells = w.value("cells", wall.cells);
    wall.expansion = w.value("expansion", wall.expansion);
    return wall;
}

AxisymmetricSphereInTankSettings axisymmetricSphereInTank(const nlohmann::json& mesh)
{
    AxisymmetricSphereInTankSettings s;
    s.radius = mesh.at("radius").get<double>();
    s.centreHeight = mesh.value("centreHeight", s.centreHeight);
    s.squareHalfWidth = mesh.value("squareHalfWidth", 1.6 * s.radius);
    s.tankRadius = mesh.at("tankRadius").get<double>();
    s.tankBottom = mesh.at("tankBottom").get<double>();
    s.tankTop = mesh.at("tankTop").get<double>();
    s.nTangential = mesh.value("tangentialCells", s.nTangential);
    s.nRadial = mesh.value("radialCells", s.nRadial);
    s.radialExpansion = mesh.value("radialExpansion", s.radialExpansion);
    s.bodyPatchName = mesh.value("bodyPatch", s.bodyPatchName);
    s.wedge.angleDegrees = mesh.value("wedgeAngle", s.wedge.angleDegrees);
    const char* sides[] = {"side", "bottom", "top"};
    const nlohmann::json walls = mesh.value("walls", nlohmann::json::object());
    for (int i = 0; i < 3; ++i) {
        if (walls.contains(sides[i])) s.walls[i] = tankWall(walls.at(sides[i]), s.walls[i]);
    }
    return s;
}

}  // namespace

PolyMesh meshFromCase(const nlohmann::json& mesh, const std::filesystem::path& caseFile)
{
    const std::string type = mesh.value("type", "blocks");
    try {
        if (type == "blocks") return generateBlockMesh(blockDescription(mesh));
        if (type == "sphereInTank") return generateSphereInTankMesh(sphereInTank(mesh));
        if (type == "axisymmetricSphereInTank") {
            return generateAxisymmetricSphereInTankMesh(axisymmetricSphereInTank(mesh));
        }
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
