#include "io/ship/DomainFromCase.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "io/setup/CaseRun.h"

namespace keelson {

namespace {

using Json = nlohmann::json;
constexpr Scalar kDegree = std::numbers::pi / 180.0;

std::string number(Scalar value)
{
    std::ostringstream s;
    s << value;
    return s.str();
}

}  // namespace

bool caseHasDomain(const Json& doc) { return doc.contains("domain") && doc["domain"].is_object(); }

CaseDomain towingTankDomainFromCase(const Json& doc, const HydrostaticHull& hull,
                                    const std::filesystem::path& caseFile)
{
    const std::string where = caseFile.string() + ": ";
    if (!caseHasDomain(doc)) {
        throw CaseSetupError(where + "/domain: the case has no towing-tank domain");
    }
    const Json& d = doc["domain"];
    const Json hydro = doc.value("hydrostatics", Json::object());

    // The still waterline: given, or the keel plus the hull's draft (level: the domain is
    // laid out in ship axes, so trim and heel of /hydrostatics do not turn it).
    Scalar draft = 0;
    if (d.contains("waterline")) {
        draft = d["waterline"].get<Scalar>() - hull.keelHeight();
    } else if (hydro.contains("draft")) {
        draft = hydro["draft"].get<Scalar>();
    } else {
        throw CaseSetupError(where + "/domain/waterline: no waterline; give /domain/waterline "
                                     "[m] or the hull's draft in /hydrostatics/draft [m]");
    }
    const Scalar depth = hull.boundingBox().max.z() - hull.keelHeight();
    if (!(draft > 0) || draft > depth) {
        throw CaseSetupError(where + (d.contains("waterline") ? "/domain/waterline"
                                                              : "/hydrostatics/draft") +
                             ": the waterline lies " + number(draft) + " m above the keel of '" +
                             hull.options().name + "', outside the hull's depth (0, " +
                             number(depth) + "] m");
    }
    const HydrostaticProperties p = hull.evaluate({draft, 0.0, 0.0});

    CaseDomain result;
    result.hull.waterline = hull.keelHeight() + draft;
    result.hull.beam = p.waterlineBeam;
    if (d.contains("perpendiculars")) {
        result.hull.aftPerpendicular = d["perpendiculars"].at("aft").get<Scalar>();
        result.hull.forwardPerpendicular = d["perpendiculars"].at("forward").get<Scalar>();
    } else {
        result.hull.aftPerpendicular = p.midshipX - 0.5 * p.waterlineLength;
        result.hull.forwardPerpendicular = p.midshipX + 0.5 * p.waterlineLength;
    }
    const Scalar length = result.hull.forwardPerpendicular - result.hull.aftPerpendicular;

    const Json fluids = doc.value("fluids", Json::object());
    Scalar gravity = 9.81;
    if (fluids.contains("gravity")) {
        const Json& g = fluids["gravity"];
        gravity = Vec3(g[0].get<Scalar>(), g[1].get<Scalar>(), g[2].get<Scalar>()).norm();
    }
    Scalar nu = 1e-6;
    if (fluids.contains("water")) nu = fluids["water"].value("kinematicViscosity", nu);

    const Json& speed = d.at("speed");
    try {
        if (speed.contains("velocity")) {
            result.speed = shipSpeedFromVelocity(speed["velocity"].get<Scalar>(), length, gravity, nu);
        } else if (speed.contains("froude")) {
            result.speed = shipSpeedFromFroude(speed["froude"].get<Scalar>(), length, gravity, nu);
        } else if (speed.contains("reynolds")) {
            result.speed = shipSpeedFromReynolds(speed["reynolds"].get<Scalar>(), length, gravity, nu);
        } else {
            throw std::invalid_argument("give one of velocity [m/s], froude or reynolds");
        }
    } catch (const std::invalid_argument& e) {
        throw CaseSetupError(where + "/domain/speed: " + e.what());
    }

    TowingTankSettings& s = result.settings;
    s.upstream = d.value("upstream", s.upstream);
    s.downstream = d.value("downstream", s.downstream);
    s.side = d.value("side", s.side);
    s.below = d.value("below", s.below);
    s.above = d.value("above", s.above);
    s.halfDomain = d.value("halfDomain", s.halfDomain);
    s.driftAngle = d.value("driftAngle", 0.0) * kDegree;
    s.cellsPerWavelength = d.value("cellsPerWavelength", s.cellsPerWavelength);
    try {
        result.domain = towingTankDomain(result.hull, result.speed, s);
    } catch (const std::invalid_argument& e) {
        throw CaseSetupError(where + "/domain: " + e.what());
    }
    return result;
}

}  // namespace keelson
