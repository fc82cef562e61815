#include "io/setup/OpenFoamFieldFiles.h"

#include <nlohmann/json.hpp>

#include "io/openfoam/FoamOutput.h"
#include "io/setup/CaseRun.h"

namespace keelson {

namespace {

namespace fs = std::filesystem;

using nlohmann::json;
using openfoam::foamEntry;
using openfoam::FoamFormat;
using openfoam::foamNumber;
using openfoam::foamVector;

// A case file's [x, y, z] as OpenFOAM writes a vector.
std::string foamVectorOf(const json& v)
{
    return foamVector(Vec3(v.at(0).get<double>(), v.at(1).get<double>(), v.at(2).get<double>()));
}

// The condition of one field on one patch as an OpenFOAM boundaryField entry. A patch of a
// constraint type (empty, wedge, symmetry) takes that type's condition in OpenFOAM, which
// refuses any other there.
std::string boundaryEntry(const Patch& patch, const std::string& field, const json& spec,
                          const fs::path& caseFile, const std::string& pointer)
{
    const std::string type = spec.at("type").get<std::string>();
    std::string body;
    const auto value = [&](const std::string& key, const std::string& v) {
        body += foamEntry(key, v, 8);
    };
    const bool isVector = field == "U";
    const auto uniform = [&](const char* key, const json& fallback) {
        const json& v = spec.contains(key) ? spec.at(key) : fallback;
        return "uniform " + (isVector ? foamVectorOf(v) : foamNumber(v.get<double>()));
    };
    const json zero = isVector ? json::array({0, 0, 0}) : json(0.0);

    std::string foamType = type;
    if (patch.type == PatchType::Empty || patch.type == PatchType::Wedge ||
        patch.type == PatchType::Symmetry) {
        const std::string constraint = toString(patch.type);
        const bool sameMeaning =
            type == constraint || (patch.type == PatchType::Symmetry &&
                                   (isVector ? type == "slip" : type == "zeroGradient"));
        if (!sameMeaning) {
            throwCaseSetupError(caseFile, pointer,
                                "OpenFOAM takes only the '" + constraint + "' condition on the " +
                                    constraint + " patch '" + patch.name + "', not '" + type + "'");
        }
        foamType = constraint;
    } else if (type == "symmetry") {
        // Keelson's symmetry condition on a wall or patch: slip for U, zero gradient for the
        // scalars (CaseRun); OpenFOAM's symmetry needs a symmetry patch.
        foamType = isVector ? "slip" : "zeroGradient";
    } else if (type == "empty" || type == "wedge") {
        throwCaseSetupError(caseFile, pointer,
                            "the '" + type + "' condition needs a patch of type " + type + " ('" +
                                patch.name + "' is " + toString(patch.type) + ")");
    } else if (type == "fixedValue") {
        value("value", uniform("value", zero));
    } else if (type == "inletOutlet") {
        value("inletValue", uniform("inletValue", zero));
        value("value", uniform(spec.contains("value") ? "value" : "inletValue", zero));
    } else if (type == "pressureInletOutletVelocity" || type == "movingWallVelocity" ||
               type == "fixedFluxPressure") {
        value("value", uniform("value", zero));
    } else if (type == "totalPressure") {
        value("p0", uniform("p0", zero));
        value("value", uniform("p0", zero));
    } else if (type != "noSlip" && type != "slip" && type != "zeroGradient") {
        throwCaseSetupError(caseFile, pointer,
                            "the condition '" + type + "' has no interFoam equivalent here");
    }
    return "    " + patch.name + "\n    {\n" + foamEntry("type", foamType, 8) + body + "    }\n";
}

template <class T>
bool allEqual(const std::vector<T>& values)
{
    for (const T& v : values) {
        if (!(v == values.front())) return false;
    }
    return true;
}

std::string valueText(Scalar v)
{
    return foamNumber(v);
}
std::string valueText(const Vec3& v)
{
    return foamVector(v);
}
const char* listType(const ScalarList&)
{
    return "List<scalar>";
}
const char* listType(const VectorList&)
{
    return "List<vector>";
}
void appendList(std::string& out, const ScalarList& values, FoamFormat format)
{
    openfoam::appendScalarList(out, values, format);
}
void appendList(std::string& out, const VectorList& values, FoamFormat format)
{
    openfoam::appendVectorList(out, values, format);
}

// uniform when every cell holds the same value, else the list in the file's format.
template <class T>
void appendInternalField(std::string& out, const std::vector<T>& values, FoamFormat format)
{
    if (!values.empty() && allEqual(values)) {
        out += "internalField   uniform " + valueText(values.front()) + ";\n\n";
        return;
    }
    out += std::string("internalField   nonuniform ") + listType(values) + " ";
    appendList(out, values, format);
    out += ";\n\n";
}

template <class T>
std::string fieldFileOf(const std::string& object, const char* className, const char* dimensions,
                        const std::vector<T>& internal, const PolyMesh& mesh, const json& bcs,
                        const std::string& keelsonName, const fs::path& caseFile, FoamFormat format)
{
    std::string out = openfoam::foamHeader(format, className, "0", object);
    out += foamEntry("dimensions", dimensions, 0) + "\n";
    appendInternalField(out, internal, format);
    out += "boundaryField\n{\n";
    for (const Patch& patch : mesh.patches()) {
        const std::string pointer = "/boundaryConditions/" + patch.name + "/" + keelsonName;
        out += boundaryEntry(patch, keelsonName, bcs.at(patch.name).at(keelsonName), caseFile,
                             pointer);
    }
    out += "}\n";
    openfoam::appendFoamFooter(out);
    return out;
}

}  // namespace

std::string openFoamFieldFile(const std::string& object, const char* className,
                              const char* dimensions, const ScalarList& cells, const PolyMesh& mesh,
                              const json& boundaryConditions, const std::string& keelsonName,
                              const fs::path& caseFile, FoamFormat format)
{
    return fieldFileOf(object, className, dimensions, cells, mesh, boundaryConditions, keelsonName,
                       caseFile, format);
}

std::string openFoamFieldFile(const std::string& object, const char* className,
                              const char* dimensions, const VectorList& cells, const PolyMesh& mesh,
                              const json& boundaryConditions, const std::string& keelsonName,
                              const fs::path& caseFile, FoamFormat format)
{
    return fieldFileOf(object, className, dimensions, cells, mesh, boundaryConditions, keelsonName,
                       caseFile, format);
}

}  // namespace keelson
