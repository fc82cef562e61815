#include "gui/editors/BoundaryConditionTypes.h"

#include <algorithm>
#include <map>

#include "gui/document/SchemaProperty.h"
#include "io/case/JsonText.h"

namespace keelson::gui {

using nlohmann::json;

namespace {

using Preferences = std::map<std::string, std::vector<std::string>>;

// Table 2 of the reference study, with the other types a careful user may choose.
const Preferences& wallTypes()
{
    static const Preferences table = {
        {"U", {"noSlip", "movingWallVelocity", "slip", "fixedValue"}},
        {"p_rgh", {"fixedFluxPressure", "zeroGradient"}},
        {"alpha", {"zeroGradient"}},
        {"k", {"wallFunction", "fixedValue"}},
        {"omega", {"wallFunction", "fixedValue"}},
        {"nut", {"wallFunction", "calculated"}},
    };
    return table;
}

const Preferences& openTypes()
{
    static const Preferences table = {
        {"U", {"fixedValue", "inletOutlet", "pressureInletOutletVelocity", "zeroGradient"}},
        {"p_rgh", {"fixedFluxPressure", "totalPressure", "zeroGradient", "fixedValue"}},
        {"alpha", {"fixedValue", "inletOutlet", "zeroGradient"}},
        {"k", {"fixedValue", "inletOutlet", "zeroGradient"}},
        {"omega", {"fixedValue", "inletOutlet", "zeroGradient"}},
        {"nut", {"calculated", "zeroGradient"}},
    };
    return table;
}

std::string conditionPointer(const std::string& patch, const std::string& field)
{
    return jsonPointerChild(jsonPointerChild("/boundaryConditions", patch), field);
}

}  // namespace

std::vector<CasePatch> casePatches(const json& document, const std::vector<Patch>& meshPatches)
{
    std::vector<CasePatch> patches;
    auto known = [&](const std::string& name) {
        return std::any_of(patches.begin(), patches.end(), [&](const CasePatch& p) { return p.name == name; });
    };
    const json empty = json::object();
    const json& mesh = document.contains("mesh") ? document["mesh"] : empty;
    const json& conditions = document.contains("boundaryConditions") && document["boundaryConditions"].is_object()
                                 ? document["boundaryConditions"] : empty;
    if (mesh.value("type", "") == "blocks" && mesh.contains("patches") && mesh["patches"].is_array()) {
        for (const json& p : mesh["patches"]) {
            if (!p.is_object() || !p.contains("name") || !p["name"].is_string()) continue;
            patches.push_back({p["name"].get<std::string>(),
                               patchTypeFromString(p.value("type", std::string()))});
        }
        const json defaults = mesh.value("defaultPatch", json::object());
        const std::string name = defaults.value("name", "defaultFaces");
        if (conditions.contains(name) && !known(name)) {
            patches.push_back({name, patchTypeFromString(defaults.value("type", "empty"))});
        }
    }
    for (const Patch& p : meshPatches) {
        if (!known(p.name)) patches.push_back({p.name, p.type});
    }
    for (auto it = conditions.begin(); it != conditions.end(); ++it) {
        if (!known(it.key())) patches.push_back({it.key(), std::nullopt});
    }
    for (CasePatch& p : patches) {
        if (p.type) continue;
        for (const Patch& m : meshPatches) {
            if (m.name == p.name) p.type = m.type;
        }
    }
    return patches;
}

std::vector<std::string> conditionFields(const json& document)
{
    std::vector<std::string> fields = {"U", "p_rgh", "alpha"};
    const json* turbulence = document.contains("turbulence") ? &document["turbulence"] : nullptr;
    if (turbulence != nullptr && turbulence->is_object() && turbulence->value("model", "") == "kOmegaSST") {
        fields.insert(fields.end(), {"k", "omega", "nut"});
    }
    return fields;
}

std::vector<std::string> sensibleConditionTypes(const json& document, const std::string& field,
                                                std::optional<PatchType> patchType)
{
    // The schema's words for the field, on any patch (the definitions do not vary by patch).
    std::string anyPatch = "patch";
    if (document.contains("boundaryConditions") && document["boundaryConditions"].is_object() &&
        !document["boundaryConditions"].empty()) {
        anyPatch = document["boundaryConditions"].begin().key();
    }
    std::vector<std::string> schemaTypes;
    for (const json& choice : describeProperty(document, conditionPointer(anyPatch, field) + "/type").choices) {
        schemaTypes.push_back(choice.get<std::string>());
    }
    if (!patchType) return schemaTypes;

    std::vector<std::string> preferred;
    switch (*patchType) {
    case PatchType::Symmetry: preferred = {"symmetry"}; break;
    case PatchType::Empty: preferred = {"empty"}; break;
    case PatchType::Wedge: preferred = {"wedge"}; break;
    case PatchType::Wall: preferred = wallTypes().count(field) ? wallTypes().at(field) : schemaTypes; break;
    case PatchType::Patch: preferred = openTypes().count(field) ? openTypes().at(field) : schemaTypes; break;
    }
    std::vector<std::string> offered;
    for (const std::string& t : preferred) {
        if (std::find(schemaTypes.begin(), schemaTypes.end(), t) != schemaTypes.end()) offered.push_back(t);
    }
    return offered;
}

json conditionOfType(const json& document, const std::string& patch, const std::string& field,
                     const std::string& type, const json& previous)
{
    static const std::vector<std::string> bare = {"empty", "symmetry", "wedge", "noSlip", "slip",
                                                  "zeroGradient", "calculated", "wallFunction"};
    json condition = {{"type", type}};
    const bool keepParameters = std::find(bare.begin(), bare.end(), type) == bare.end();
    if (keepParameters && previous.is_object()) {
        for (auto it = previous.begin(); it != previous.end(); ++it) {
            if (it.key() != "type") condition[it.key()] = it.value();
        }
    }
    // What the new type requires (the schema's if/then), with the skeleton for what is missing.
    json candidate = document;
    const std::string pointer = conditionPointer(patch, field);
    candidate[json::json_pointer(pointer)] = condition;
    const PropertySchema schema = describeProperty(candidate, pointer);
    for (const std::string& key : schema.required) {
        if (!condition.contains(key)) condition[key] = skeletonValue(candidate, pointer + "/" + key);
    }
    // Drop parameters the schema does not know for this field (inletValue moved from U to p_rgh).
    for (auto it = condition.begin(); it != condition.end();) {
        const bool listed = std::find(schema.properties.begin(), schema.properties.end(), it.key()) != schema.properties.end();
        it = listed ? std::next(it) : condition.erase(it);
    }
    return condition;
}

}  // namespace keelson::gui
