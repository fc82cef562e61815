#pragma once
// The towing-tank domain of a case (issue 8, item 4): /domain (sizes in ship lengths, half
// or full, drift angle, speed as U, Fr or Re, cells per wavelength) around the hull, whose
// waterline is /domain/waterline or, without it, the keel plus /hydrostatics/draft; the
// perpendiculars are /domain/perpendiculars or, without them, the ends of the waterline at
// that height. Gravity and the water's viscosity come from /fluids.
//
// Example:
//   const auto hull = hydrostaticHullFromCase(doc, index, imported, caseFile);
//   const CaseDomain d = towingTankDomainFromCase(doc, hull, caseFile);
//   draw(d.domain.min, d.domain.max);   // the box [m]
//   d.speed.froude;                     // Fr [-]

#include <filesystem>

#include <nlohmann/json_fwd.hpp>

#include "solver/geometry/HydrostaticHull.h"
#include "solver/geometry/TowingTankDomain.h"

namespace keelson {

struct CaseDomain {
    HullExtent hull;             // perpendiculars, beam at the waterline, waterline z [m]
    ShipSpeed speed;             // U [m/s], Fr [-], Re [-] (all three)
    TowingTankSettings settings; // as the case gives them (drift in rad)
    TowingTankDomain domain;     // the box, inflow, patches with their preset, refinements
};

// Whether the case has a /domain section.
bool caseHasDomain(const nlohmann::json& caseDocument);

// Throws CaseSetupError (io/setup/CaseRun.h) naming the case file, the JSON pointer and the
// reason: no /domain, no waterline (neither /domain/waterline nor /hydrostatics/draft), a
// waterline that does not cut the hull, or settings TowingTankDomain refuses.
CaseDomain towingTankDomainFromCase(const nlohmann::json& caseDocument,
                                    const HydrostaticHull& hull,
                                    const std::filesystem::path& caseFile);

}  // namespace keelson
