#include "io/openfoam/PolyMeshReader.h"

#include <stdexcept>
#include <string>

#include "io/openfoam/FoamFileData.h"
#include "io/openfoam/FoamInput.h"

namespace keelson::openfoam {

namespace {

FoamInput openFoamFile(const std::filesystem::path& name)
{
    FoamFileData data = readFoamFileData(name);
    return FoamInput(data.path.string(), std::move(data.bytes));
}

void expectEnd(FoamInput& in)
{
    if (!in.atEnd()) in.fail("unexpected content after the list");
}

std::vector<Patch> readBoundary(const std::filesystem::path& name)
{
    FoamInput in = openFoamFile(name);
    std::vector<Patch> patches;
    Label expected = -1;
    if (!in.nextIs('(')) expected = in.readLabel();
    in.expect('(');
    while (!in.nextIs(')')) {
        Patch patch;
        patch.name = in.readWord();
        std::string type;
        bool haveSize = false;
        bool haveStart = false;
        in.expect('{');
        while (!in.nextIs('}')) {
            const std::string key = in.readWord();
            if (key == "type") {
                type = in.readWord();
                in.expect(';');
            } else if (key == "nFaces") {
                patch.size = in.readLabel();
                haveSize = true;
                in.expect(';');
            } else if (key == "startFace") {
                patch.start = in.readLabel();
                haveStart = true;
                in.expect(';');
            } else {
                in.skipToSemicolon();
            }
        }
        const std::string where = "patch '" + patch.name + "'";
        if (type.empty()) in.fail(where + " has no type");
        if (!haveSize || !haveStart) in.fail(where + " needs both nFaces and startFace");
        if (patch.size < 0 || patch.start < 0) in.fail(where + " has a negative nFaces or startFace");
        const std::optional<PatchType> patchType = patchTypeFromString(type);
        if (!patchType) {
            in.fail(where + " has type '" + type +
                    "', which Keelson does not support (wall, patch, symmetryPlane, symmetry, "
                    "empty, wedge)");
        }
        patch.type = *patchType;
        in.expect('}');
        patches.push_back(std::move(patch));
    }
    in.expect(')');
    if (expected >= 0 && expected != static_cast<Label>(patches.size())) {
        in.fail("the boundary announces " + std::to_string(expected) + " patches but lists " +
                std::to_string(patches.size()));
    }
    expectEnd(in);
    return patches;
}

}  // namespace

PolyMesh readPolyMesh(const std::filesystem::path& dir)
{
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) {
        throw std::runtime_error(dir.string() + ": no such polyMesh folder");
    }

    FoamInput pointsIn = openFoamFile(dir / "points");
    VectorList points = pointsIn.readVectorList();
    expectEnd(pointsIn);

    FoamInput facesIn = openFoamFile(dir / "faces");
    LabelRows faces = facesIn.readFaces();
    expectEnd(facesIn);

    FoamInput ownerIn = openFoamFile(dir / "owner");
    LabelList owner = ownerIn.readLabelList();
    expectEnd(ownerIn);

    FoamInput neighbourIn = openFoamFile(dir / "neighbour");
    LabelList neighbour = neighbourIn.readLabelList();
    expectEnd(neighbourIn);

    std::vector<Patch> patches = readBoundary(dir / "boundary");

    if (static_cast<Label>(owner.size()) != faces.size()) {
        throw std::runtime_error(ownerIn.fileName() + ": " + std::to_string(owner.size()) +
                                 " owners for the " + std::to_string(faces.size()) +
                                 " faces of " + facesIn.fileName());
    }
    // Some writers pad the neighbour list to all faces with -1 for boundary faces.
    std::size_t nInternal = 0;
    while (nInternal < neighbour.size() && neighbour[nInternal] >= 0) ++nInternal;
    for (std::size_t f = nInternal; f < neighbour.size(); ++f) {
        if (neighbour[f] != -1) {
            throw std::runtime_error(neighbourIn.fileName() + ": entry " + std::to_string(f) +
                                     " is " + std::to_string(neighbour[f]) +
                                     " after a -1 (boundary) entry");
        }
    }
    neighbour.resize(nInternal);

    try {
        return PolyMesh(std::move(points), std::move(faces), std::move(owner),
                        std::move(neighbour), std::move(patches));
    } catch (const std::invalid_argument& e) {
        throw std::runtime_error(dir.string() + ": inconsistent polyMesh: " + e.what());
    }
}

}  // namespace keelson::openfoam
