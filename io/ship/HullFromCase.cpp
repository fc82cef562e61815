#include "io/ship/HullFromCase.h"

#include <nlohmann/json.hpp>

#include "io/case/CaseFile.h"

namespace keelson {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

std::string surfacePointer(std::size_t index, const std::string& key = "")
{
    return "/geometry/surfaces/" + std::to_string(index) + (key.empty() ? "" : "/" + key);
}

Vec3 vec3(const Json& a) { return {a[0].get<Scalar>(), a[1].get<Scalar>(), a[2].get<Scalar>()}; }

const Json& surfacesOf(const Json& doc, const fs::path& caseFile)
{
    const Json* surfaces = nullptr;
    if (doc.contains("geometry") && doc["geometry"].is_object() &&
        doc["geometry"].contains("surfaces")) {
        surfaces = &doc["geometry"]["surfaces"];
    }
    if (!surfaces || !surfaces->is_array() || surfaces->empty()) {
        throw HullSetupError(HullSetupError::Reason::NoGeometry,
                             caseFile.string() + ": /geometry/surfaces: the case has no "
                                                 "surfaces; import the hull first");
    }
    return *surfaces;
}

}  // namespace

GeometryImportOptions geometryImportOptionsFromCase(const Json& entry)
{
    GeometryImportOptions options;
    options.name = entry.value("name", std::string());
    // The schema admits only the spellings these accept, so value() cannot be empty for a
    // validated case; an unvalidated one falls back to the schema's defaults.
    options.unit = lengthUnitFromString(entry.value("lengthUnit", "m")).value_or(LengthUnit::Metre);
    options.axes.forward = axisFromString(entry.value("forwardAxis", "+x")).value_or(Axis::PlusX);
    options.axes.up = axisFromString(entry.value("upAxis", "+z")).value_or(Axis::PlusZ);
    const Json transform = entry.value("transform", Json::object());
    if (transform.contains("scale")) {
        const Json& s = transform["scale"];
        options.transform.scale = s.is_array() ? vec3(s) : Vec3::Constant(s.get<Scalar>());
    }
    if (transform.contains("rotation")) {
        options.transform.rotation = rotationFromDegrees(vec3(transform["rotation"]));
    }
    if (transform.contains("translation")) {
        options.transform.translation = vec3(transform["translation"]);
    }
    return options;
}

std::size_t hullSurfaceIndex(const Json& doc, const std::string& wanted, const fs::path& caseFile)
{
    const Json& surfaces = surfacesOf(doc, caseFile);
    std::string named = wanted;
    std::string source = "--hull";
    if (named.empty() && doc.contains("hydrostatics") && doc["hydrostatics"].contains("hull")) {
        named = doc["hydrostatics"]["hull"].get<std::string>();
        source = "/hydrostatics/hull";
    }
    std::string names;
    for (std::size_t i = 0; i < surfaces.size(); ++i) {
        const std::string name = surfaces[i].value("name", std::string());
        if (name == (named.empty() ? "hull" : named)) return i;
        names += (i ? ", " : "") + name;
    }
    if (named.empty() && surfaces.size() == 1) return 0;
    const std::string where = caseFile.string() + ": " +
                              (named.empty() ? std::string("/geometry/surfaces") : source);
    throw HullSetupError(HullSetupError::Reason::NoSuchSurface,
                         where + ": " +
                             (named.empty() ? std::string("several surfaces and none named 'hull'")
                                            : "no surface named '" + named + "'") +
                             " (surfaces: " + names + "); name the hull in /hydrostatics/hull");
}

ImportedSurface importCaseSurface(const Json& doc, std::size_t index, const fs::path& caseFile)
{
    const Json& surfaces = surfacesOf(doc, caseFile);
    if (index >= surfaces.size()) {
        throw HullSetupError(HullSetupError::Reason::NoSuchSurface,
                             caseFile.string() + ": " + surfacePointer(index) +
                                 ": there are only " + std::to_string(surfaces.size()) +
                                 " surfaces");
    }
    const Json& entry = surfaces[index];
    const fs::path file = resolveCasePath(caseFile, entry.value("file", std::string()));
    const std::string where = caseFile.string() + ": " + surfacePointer(index, "file");
    std::error_code error;
    if (!fs::is_regular_file(file, error)) {
        throw HullSetupError(HullSetupError::Reason::MissingFile,
                             where + ": surface file " + file.string() + " does not exist");
    }
    try {
        return importGeometry(file, geometryImportOptionsFromCase(entry));
    } catch (const std::exception& e) {
        throw HullSetupError(HullSetupError::Reason::ImportFailed,
                             where + ": cannot be imported: " + e.what());
    }
}

HydrostaticHull hydrostaticHullFromCase(const Json& doc, std::size_t index,
                                        const ImportedSurface& surface, const fs::path& caseFile)
{
    HydrostaticHullOptions options;
    options.name = surface.name;
    if (doc.contains("fluids") && doc["fluids"].contains("water")) {
        options.waterDensity = doc["fluids"]["water"].value("density", options.waterDensity);
    }
    try {
        return HydrostaticHull(surface.surface, options);
    } catch (const std::invalid_argument& e) {
        throw HullSetupError(HullSetupError::Reason::NotClosed,
                             caseFile.string() + ": " + surfacePointer(index) + " (" +
                                 surface.report.file.filename().string() + "): " + e.what());
    }
}

}  // namespace keelson
