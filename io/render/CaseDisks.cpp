#include "io/render/CaseDisks.h"

#include <nlohmann/json.hpp>

namespace keelson::render {

std::vector<DiskOutline> caseDiskOutlines(const nlohmann::json& caseDocument)
{
    std::vector<DiskOutline> disks;
    if (!caseDocument.is_object() || !caseDocument.contains("propulsion")) return disks;
    const auto vec3 = [](const nlohmann::json& j) {
        return Vec3(j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>());
    };
    const nlohmann::json& propulsion = caseDocument["propulsion"];
    if (!propulsion.is_object()) return disks;
    for (const nlohmann::json& d : propulsion.value("actuatorDisks", nlohmann::json::array())) {
        try {
            if (!d.contains("centre") || !d.contains("tipRadius")) continue;
            disks.push_back({vec3(d.at("centre")),
                             d.contains("axis") ? vec3(d.at("axis")) : Vec3::UnitX(),
                             d.value("hubRadius", 0.0), d.at("tipRadius").get<double>()});
        } catch (const nlohmann::json::exception&) {
            // A disk being edited into shape: drawn once its entries are numbers.
        }
    }
    return disks;
}

}  // namespace keelson::render
