#include "io/setup/DampingFromCase.h"

#include <sstream>
#include <stdexcept>

#include "io/setup/CaseRun.h"

namespace keelson {

namespace {

Vec3 vec3(const nlohmann::json& j)
{
    return Vec3(j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>());
}

std::string format(const Vec3& v)
{
    std::ostringstream s;
    s << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
    return s.str();
}

}  // namespace

std::vector<DampingZone> dampingZonesFromCase(const nlohmann::json& zones,
                                              const std::filesystem::path& caseFile)
{
    std::vector<DampingZone> result;
    for (std::size_t i = 0; i < zones.size(); ++i) {
        const nlohmann::json& spec = zones.at(i);
        const std::string pointer = "/waveDamping/" + std::to_string(i);
        DampingZone zone;
        zone.distance = spec.at("type").get<std::string>() == "planar" ? DampingDistance::Planar
                                                                       : DampingDistance::Radial;
        zone.origin = vec3(spec.at("origin"));
        zone.direction = vec3(spec.at("direction"));
        zone.start = spec.at("start").get<double>();
        zone.end = spec.at("end").get<double>();
        zone.rate = spec.at("rate").get<double>();
        if (spec.contains("referenceVelocity")) zone.referenceVelocity = vec3(spec.at("referenceVelocity"));
        try {
            std::ostringstream name;  // (not "'" + std::string: GCC 12's -Wrestrict misfires)
            name << "'" << spec.value("name", std::to_string(i)) << "'";
            checkDampingZone(zone, name.str());
        } catch (const std::invalid_argument& e) {
            throw CaseSetupError(caseFile.filename().string() + ": " + pointer + ": " + e.what());
        }
        result.push_back(zone);
    }
    return result;
}

std::string describeDampingZone(const DampingZone& zone, const std::string& name)
{
    std::ostringstream s;
    s << "wave damping '" << name << "': "
      << (zone.distance == DampingDistance::Radial ? "distance from the axis through "
                                                   : "distance from the plane through ")
      << format(zone.origin) << " m along " << format(zone.direction.normalized()) << ", from "
      << zone.start << " m to " << zone.end << " m, rate up to " << zone.rate << " 1/s";
    if (zone.referenceVelocity.norm() > 0) s << ", towards " << format(zone.referenceVelocity) << " m/s";
    return s.str();
}

}  // namespace keelson
