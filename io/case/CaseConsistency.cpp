#include "io/case/CaseConsistency.h"

#include <algorithm>
#include <map>
#include <string>

#include "io/case/JsonText.h"
#include "io/case/KeySuggestion.h"
#include "io/case/PatchConsistency.h"

namespace keelson {

namespace {

using Json = nlohmann::json;

void addProblem(std::vector<CaseProblem>& problems, const std::string& pointer, std::string reason)
{
    CaseProblem problem;
    problem.jsonPointer = pointer;
    problem.reason = std::move(reason);
    problem.kind = CaseErrorKind::Inconsistent;
    problems.push_back(std::move(problem));
}

std::string child(const std::string& pointer, const std::string& key)
{
    return jsonPointerChild(pointer, key);
}

std::string child(const std::string& pointer, std::size_t index)
{
    return jsonPointerChild(pointer, index);
}

bool isZeroVector(const Json& vector)
{
    return std::all_of(vector.begin(), vector.end(),
                       [](const Json& component) { return component.get<double>() == 0.0; });
}

// Names that must be unique within one namespace (monitors, figures, ...).
class NameRegistry {
public:
    explicit NameRegistry(std::vector<CaseProblem>& problems) : problems_(problems) {}

    void add(const Json& owner, const std::string& ownerPointer)
    {
        const std::string name = owner.at("name").get<std::string>();
        const auto [it, inserted] = firstUse_.emplace(name, ownerPointer);
        if (!inserted) {
            addProblem(problems_, child(ownerPointer, "name"),
                       "the name '" + name + "' is already used at " + it->second);
        } else {
            names_.push_back(name);
        }
    }

    bool contains(const std::string& name) const { return firstUse_.count(name) > 0; }
    const std::vector<std::string>& names() const { return names_; }

private:
    std::vector<CaseProblem>& problems_;
    std::map<std::string, std::string> firstUse_;
    std::vector<std::string> names_;
};

void checkTimes(const Json& solver, std::vector<CaseProblem>& problems)
{
    const double start = solver.at("startTime").get<double>();
    const double end = solver.at("endTime").get<double>();
    if (end <= start) {
        addProblem(problems, "/solver/endTime",
                   solver.at("endTime").dump() + " is not after startTime " +
                       solver.at("startTime").dump());
    }
}

void checkRegions(const Json& initialConditions, std::vector<CaseProblem>& problems)
{
    const Json& regions = initialConditions.at("alpha").at("regions");
    for (std::size_t r = 0; r < regions.size(); ++r) {
        const std::string pointer = child("/initialConditions/alpha/regions", r);
        if (regions[r].contains("box")) {
            const Json& box = regions[r]["box"];
            for (std::size_t axis = 0; axis < 3; ++axis) {
                if (box["min"][axis].get<double>() >= box["max"][axis].get<double>()) {
                    addProblem(problems, child(pointer, "box"),
                               std::string("min is not below max in ") + "xyz"[axis] + " (" +
                                   box["min"][axis].dump() + " >= " + box["max"][axis].dump() +
                                   ")");
                    break;
                }
            }
        } else if (isZeroVector(regions[r]["halfSpace"]["normal"])) {
            addProblem(problems, child(child(pointer, "halfSpace"), "normal"),
                       "a plane needs a non-zero normal");
        }
    }
}

// Fields that exist only with a turbulence model.
void checkFieldAvailable(const Json& field, const std::string& pointer, bool turbulent,
                         std::vector<CaseProblem>& problems)
{
    const std::string name = field.get<std::string>();
    if (!turbulent && (name == "k" || name == "omega" || name == "nut")) {
        addProblem(problems, pointer,
                   "field '" + name + "' exists only with the kOmegaSST turbulence model");
    }
}

void checkMonitors(const Json& monitors, bool turbulent, NameRegistry& names,
                   std::vector<CaseProblem>& problems)
{
    const Json& probes = monitors.at("probes");
    for (std::size_t i = 0; i < probes.size(); ++i) {
        const std::string pointer = child("/monitors/probes", i);
        names.add(probes[i], pointer);
        const Json& fields = probes[i].at("fields");
        for (std::size_t f = 0; f < fields.size(); ++f) {
            checkFieldAvailable(fields[f], child(child(pointer, "fields"), f), turbulent, problems);
        }
    }
    for (const char* kind : {"gauges", "fronts"}) {
        const Json& lines = monitors.at(kind);
        for (std::size_t i = 0; i < lines.size(); ++i) {
            const std::string pointer = child(child("/monitors", kind), i);
            names.add(lines[i], pointer);
            if (lines[i].at("start") == lines[i].at("end")) {
                addProblem(problems, child(pointer, "end"), "the line ends where it starts");
            }
        }
    }
}

void checkFigures(const Json& figures, const NameRegistry& monitorNames, bool waterVolume,
                  bool turbulent, std::vector<CaseProblem>& problems)
{
    NameRegistry figureNames(problems);
    std::vector<std::string> series = monitorNames.names();
    if (waterVolume) {
        series.push_back("waterVolume");
    }
    for (std::size_t i = 0; i < figures.size(); ++i) {
        const Json& figure = figures[i];
        const std::string pointer = child("/figures", i);
        figureNames.add(figure, pointer);
        if (figure.contains("field")) {
            checkFieldAvailable(figure["field"], child(pointer, "field"), turbulent, problems);
        }
        if (figure.contains("series")) {
            const Json& names = figure["series"];
            for (std::size_t s = 0; s < names.size(); ++s) {
                const std::string name = names[s].get<std::string>();
                if (std::find(series.begin(), series.end(), name) == series.end()) {
                    addProblem(problems, child(child(pointer, "series"), s),
                               "no probe, gauge or front is named '" + name + "'" +
                                   didYouMean(name, series));
                }
            }
        }
        if (figure.value("kind", "") == "comparison" && figure.contains("series") &&
            figure["series"].size() > 1) {
            addProblem(problems, child(pointer, "series"),
                       "a comparison draws one series against its reference data; it names " +
                           std::to_string(figure["series"].size()) +
                           " (a timeSeries figure draws several)");
        }
        if (figure.contains("colourRange") &&
            figure["colourRange"][0].get<double>() >= figure["colourRange"][1].get<double>()) {
            addProblem(problems, child(pointer, "colourRange"),
                       "the lowest value " + figure["colourRange"][0].dump() +
                           " is not below the highest " + figure["colourRange"][1].dump());
        }
        if (figure.contains("slice") && isZeroVector(figure["slice"]["normal"])) {
            addProblem(problems, child(child(pointer, "slice"), "normal"),
                       "a plane needs a non-zero normal");
        }
    }
}

// A 3D view is drawn from the written fields, and every one of them draws the interface
// from alpha; a slice also needs the field it shows.
void checkFiguresHaveTheirFields(const Json& figures, const Json& writtenFields,
                                 std::vector<CaseProblem>& problems)
{
    const auto written = [&](const std::string& name) {
        return std::find(writtenFields.begin(), writtenFields.end(), name) != writtenFields.end();
    };
    for (std::size_t i = 0; i < figures.size(); ++i) {
        const std::string kind = figures[i].value("kind", "");
        if (kind != "slice" && kind != "freeSurface") continue;
        const std::string pointer = child("/figures", i);
        if (!written("alpha")) {
            addProblem(problems, pointer,
                       "a " + kind +
                           " figure draws the interface from the field 'alpha', which "
                           "/output/fields does not write");
        }
        const std::string field = figures[i].value("field", "alpha");
        if (kind == "slice" && field != "alpha" && !written(field)) {
            addProblem(problems, child(pointer, "field"),
                       "the slice shows '" + field + "', which /output/fields does not write");
        }
    }
}

void checkMotion(const Json& motion, const std::optional<std::vector<MeshPatch>>& patches,
                 std::vector<CaseProblem>& problems)
{
    if (patches) {
        std::vector<std::string> walls;
        for (const MeshPatch& patch : *patches) {
            if (patch.type == "wall") {
                walls.push_back(patch.name);
            }
        }
        const Json& bodyPatches = motion.at("patches");
        for (std::size_t i = 0; i < bodyPatches.size(); ++i) {
            const std::string name = bodyPatches[i].get<std::string>();
            const auto patch = std::find_if(patches->begin(), patches->end(),
                                            [&](const MeshPatch& p) { return p.name == name; });
            const std::string pointer = child("/motion/patches", i);
            if (patch == patches->end()) {
                addProblem(problems, pointer,
                           "the mesh has no patch '" + name + "'" + didYouMean(name, walls));
            } else if (patch->type != "wall") {
                addProblem(problems, pointer,
                           "the body is made of walls; '" + name + "' is of type " + patch->type);
            }
        }
    }
    NameRegistry restraintNames(problems);
    const Json& restraints = motion.at("restraints");
    for (std::size_t i = 0; i < restraints.size(); ++i) {
        restraintNames.add(restraints[i], child("/motion/restraints", i));
    }
}

void checkOpenWaterTable(const Json& table, const std::string& pointer,
                         std::vector<CaseProblem>& problems)
{
    const Json& advance = table.at("J");
    for (const char* column : {"KT", "KQ"}) {
        if (table.at(column).size() != advance.size()) {
            addProblem(problems, child(pointer, column),
                       "has " + std::to_string(table.at(column).size()) + " values but J has " +
                           std::to_string(advance.size()));
        }
    }
    for (std::size_t k = 1; k < advance.size(); ++k) {
        if (advance[k].get<double>() <= advance[k - 1].get<double>()) {
            addProblem(problems, child(child(pointer, "J"), k),
                       "advance ratios must increase: " + advance[k].dump() + " follows " +
                           advance[k - 1].dump());
            break;
        }
    }
}

void checkPropulsion(const Json& propulsion, std::vector<CaseProblem>& problems)
{
    NameRegistry diskNames(problems);
    const Json& disks = propulsion.at("actuatorDisks");
    for (std::size_t i = 0; i < disks.size(); ++i) {
        const Json& disk = disks[i];
        const std::string pointer = child("/propulsion/actuatorDisks", i);
        diskNames.add(disk, pointer);
        if (disk.at("tipRadius").get<double>() <= disk.at("hubRadius").get<double>()) {
            addProblem(
                problems, child(pointer, "tipRadius"),
                disk["tipRadius"].dump() + " is not beyond hubRadius " + disk["hubRadius"].dump());
        }
        if (isZeroVector(disk.at("axis"))) {
            addProblem(problems, child(pointer, "axis"), "the axis must not be the zero vector");
        }
        const Json& operatingPoint = disk.at("operatingPoint");
        if (operatingPoint.contains("openWaterTable")) {
            checkOpenWaterTable(operatingPoint["openWaterTable"],
                                child(child(pointer, "operatingPoint"), "openWaterTable"),
                                problems);
        }
    }
}

}  // namespace

std::vector<CaseProblem> findInconsistencies(const Json& document)
{
    std::vector<CaseProblem> problems;
    checkTimes(document.at("solver"), problems);

    const std::optional<std::vector<MeshPatch>> patches =
        checkBlockMesh(document.at("mesh"), problems);
    if (patches) {
        checkPatchConditions(document.at("boundaryConditions"), *patches, problems);
    }
    checkRegions(document.at("initialConditions"), problems);

    const bool turbulent = document.at("turbulence").at("model") == "kOmegaSST";
    const Json& fields = document.at("output").at("fields");
    for (std::size_t f = 0; f < fields.size(); ++f) {
        checkFieldAvailable(fields[f], child("/output/fields", f), turbulent, problems);
    }
    NameRegistry monitorNames(problems);
    checkMonitors(document.at("monitors"), turbulent, monitorNames, problems);
    checkFigures(document.at("figures"), monitorNames,
                 document.at("monitors").at("waterVolume").get<bool>(), turbulent, problems);
    checkFiguresHaveTheirFields(document.at("figures"), fields, problems);

    if (document.contains("geometry")) {
        NameRegistry surfaceNames(problems);
        const Json& surfaces = document["geometry"].at("surfaces");
        for (std::size_t i = 0; i < surfaces.size(); ++i) {
            surfaceNames.add(surfaces[i], child("/geometry/surfaces", i));
            const Json& scale = surfaces[i].at("transform").at("scale");
            if (scale.is_array() && std::any_of(scale.begin(), scale.end(), [](const Json& factor) {
                    return factor.get<double>() == 0.0;
                })) {
                addProblem(problems,
                           child(child(child("/geometry/surfaces", i), "transform"), "scale"),
                           "a scale factor of 0 flattens the surface");
            }
        }
    }
    if (document.contains("motion")) {
        checkMotion(document["motion"], patches, problems);
    }
    if (document.contains("propulsion")) {
        checkPropulsion(document["propulsion"], problems);
    }
    return problems;
}

}  // namespace keelson
