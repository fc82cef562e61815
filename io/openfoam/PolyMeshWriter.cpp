#include "io/openfoam/PolyMeshWriter.h"

#include <stdexcept>
#include <string>
#include <system_error>

#include "io/openfoam/FoamFileData.h"
#include "io/openfoam/FoamOutput.h"

namespace keelson::openfoam {

namespace {

constexpr const char* location = "constant/polyMesh";

void pad(std::string& out, const std::string& key)
{
    out += "        " + key;
    out.append(key.size() < 16 ? 16 - key.size() : 1, ' ');
}

std::string boundaryContent(const PolyMesh& mesh)
{
    // OpenFOAM writes the boundary as text in either format.
    std::string out = foamHeader(FoamFormat::Ascii, "polyBoundaryMesh", location, "boundary");
    out += std::to_string(mesh.patches().size()) + "\n(\n";
    for (const Patch& patch : mesh.patches()) {
        out += "    " + patch.name + "\n    {\n";
        pad(out, "type");
        out += std::string(toString(patch.type)) + ";\n";
        pad(out, "nFaces");
        out += std::to_string(patch.size) + ";\n";
        pad(out, "startFace");
        out += std::to_string(patch.start) + ";\n";
        out += "    }\n";
    }
    out += ")\n";
    appendFoamFooter(out);
    return out;
}

}  // namespace

void writePolyMesh(const PolyMesh& mesh, const std::filesystem::path& dir,
                   const PolyMeshWriteOptions& options)
{
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw std::runtime_error(dir.string() + ": cannot create the folder: " + ec.message());

    const FoamFormat format = options.format;
    const std::string note = "nPoints:" + std::to_string(mesh.nPoints()) +
                             "  nCells:" + std::to_string(mesh.nCells()) +
                             "  nFaces:" + std::to_string(mesh.nFaces()) +
                             "  nInternalFaces:" + std::to_string(mesh.nInternalFaces());

    std::string out = foamHeader(format, "vectorField", location, "points");
    appendVectorList(out, mesh.points(), format);
    appendFoamFooter(out);
    writeFoamFileData(dir / "points", out, options.compress);

    if (format == FoamFormat::Binary) {
        out = foamHeader(format, "faceCompactList", location, "faces");
        appendFaceCompactList(out, mesh.faces(), format);
    } else {
        out = foamHeader(format, "faceList", location, "faces");
        appendFaceList(out, mesh.faces());
    }
    appendFoamFooter(out);
    writeFoamFileData(dir / "faces", out, options.compress);

    out = foamHeader(format, "labelList", location, "owner", note);
    appendLabelList(out, mesh.owner(), format);
    appendFoamFooter(out);
    writeFoamFileData(dir / "owner", out, options.compress);

    out = foamHeader(format, "labelList", location, "neighbour", note);
    appendLabelList(out, mesh.neighbour(), format);
    appendFoamFooter(out);
    writeFoamFileData(dir / "neighbour", out, options.compress);

    writeFoamFileData(dir / "boundary", boundaryContent(mesh), false);
}

}  // namespace keelson::openfoam
