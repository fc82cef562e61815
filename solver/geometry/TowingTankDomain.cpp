#include "solver/geometry/TowingTankDomain.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace keelson {

namespace {

void requirePositive(Scalar value, const char* what)
{
    if (!(value > 0) || !std::isfinite(value)) {
        throw std::invalid_argument(std::string(what) + " must be positive, got " +
                                    std::to_string(value));
    }
}

void requireSpeedInputs(Scalar given, const char* what, Scalar length, Scalar gravity, Scalar nu)
{
    if (!(given >= 0) || !std::isfinite(given)) {
        throw std::invalid_argument(std::string(what) + " must be finite and >= 0, got " +
                                    std::to_string(given));
    }
    requirePositive(length, "ship length L [m]");
    requirePositive(gravity, "gravity g [m/s^2]");
    requirePositive(nu, "kinematic viscosity nu [m^2/s]");
}

}  // namespace

ShipSpeed shipSpeedFromVelocity(Scalar velocity, Scalar length, Scalar gravity, Scalar nu)
{
    requireSpeedInputs(velocity, "speed U [m/s]", length, gravity, nu);
    return {velocity, velocity / std::sqrt(gravity * length), velocity * length / nu};
}

ShipSpeed shipSpeedFromFroude(Scalar froude, Scalar length, Scalar gravity, Scalar nu)
{
    requireSpeedInputs(froude, "Froude number Fr [-]", length, gravity, nu);
    return shipSpeedFromVelocity(froude * std::sqrt(gravity * length), length, gravity, nu);
}

ShipSpeed shipSpeedFromReynolds(Scalar reynolds, Scalar length, Scalar gravity, Scalar nu)
{
    requireSpeedInputs(reynolds, "Reynolds number Re [-]", length, gravity, nu);
    return shipSpeedFromVelocity(reynolds * nu / length, length, gravity, nu);
}

TowingTankDomain towingTankDomain(const HullExtent& hull, const ShipSpeed& speed,
                                  const TowingTankSettings& s)
{
    if (!(hull.forwardPerpendicular > hull.aftPerpendicular)) {
        throw std::invalid_argument("the forward perpendicular must lie ahead of the aft one");
    }
    requirePositive(hull.beam, "beam B [m]");
    for (const auto& [value, name] : {std::pair{s.upstream, "upstream extent [L]"},
                                      {s.downstream, "downstream extent [L]"},
                                      {s.side, "side extent [L]"},
                                      {s.below, "extent below the waterline [L]"},
                                      {s.above, "extent above the waterline [L]"},
                                      {s.cellsPerWavelength, "cells per wavelength [-]"}}) {
        requirePositive(value, name);
    }
    if (!(std::abs(s.driftAngle) < std::numbers::pi / 2)) {
        throw std::invalid_argument("the drift angle must lie within (-90, 90) degrees");
    }
    if (s.halfDomain && s.driftAngle != 0) {
        throw std::invalid_argument(
            "a drift angle makes the flow asymmetric: it needs the full domain, not the half");
    }
    if (s.side * (hull.forwardPerpendicular - hull.aftPerpendicular) <= 0.5 * hull.beam) {
        throw std::invalid_argument("the side extent must reach beyond the hull's side");
    }

    TowingTankDomain d;
    const Scalar L = hull.forwardPerpendicular - hull.aftPerpendicular;
    d.length = L;
    d.min = Vec3(hull.aftPerpendicular - s.downstream * L, s.halfDomain ? 0.0 : -s.side * L,
                 hull.waterline - s.below * L);
    d.max = Vec3(hull.forwardPerpendicular + s.upstream * L, s.side * L,
                 hull.waterline + s.above * L);
    d.inflowVelocity =
        -speed.velocity * Vec3(std::cos(s.driftAngle), std::sin(s.driftAngle), 0.0);
    d.wavelength = 2 * std::numbers::pi * speed.froude * speed.froude * L;

    // The reference study's Table 2.
    const DomainPatch inlet{"inlet", "inlet", 0, 1, "fixedValue", "fixedFluxPressure", "fixedValue"};
    const DomainPatch outlet{"outlet", "outlet", 0, -1, "inletOutlet", "zeroGradient", "inletOutlet"};
    const DomainPatch top{"top", "top", 2, 1, "pressureInletOutletVelocity", "totalPressure",
                          "inletOutlet"};
    const DomainPatch bottom{"bottom", "bottom", 2, -1, "symmetry", "symmetry", "symmetry"};
    const DomainPatch side{"side", "side", 1, 1, "symmetry", "symmetry", "symmetry"};
    d.patches = {inlet, outlet, top, bottom};
    if (s.halfDomain) {
        d.patches.push_back(side);
        d.patches.push_back({"midPlane", "midPlane", 1, -1, "symmetry", "symmetry", "symmetry"});
    } else if (s.driftAngle == 0) {
        d.patches.push_back({"portSide", "side", 1, 1, "symmetry", "symmetry", "symmetry"});
        d.patches.push_back({"starboardSide", "side", 1, -1, "symmetry", "symmetry", "symmetry"});
    } else {
        // The water comes from port for β > 0 (inflow velocity towards −y).
        const int windward = s.driftAngle > 0 ? 1 : -1;
        const std::string names[2] = {"starboardSide", "portSide"};
        DomainPatch in = inlet, out = outlet;
        in.name = names[windward > 0 ? 1 : 0];
        in.role = "inlet";
        in.axis = out.axis = 1;
        in.side = windward;
        out.name = names[windward > 0 ? 0 : 1];
        out.side = -windward;
        d.patches.push_back(in);
        d.patches.push_back(out);
    }

    const Scalar band = 0.1 * d.wavelength;
    const Scalar cell = d.wavelength / s.cellsPerWavelength;
    d.refinements.push_back({"freeSurface",
                             Vec3(d.min.x(), d.min.y(), hull.waterline - band),
                             Vec3(d.max.x(), d.max.y(), hull.waterline + band), cell,
                             "waterline ± 0.1 λ: the steepest unbroken wave is λ/7 high"});
    // The Kelvin wedge (half angle asin(1/3)) from the bow to the outlet.
    const Scalar tanKelvin = std::tan(std::asin(1.0 / 3.0));
    const Scalar spread =
        0.5 * hull.beam + (hull.forwardPerpendicular - d.min.x()) * tanKelvin;
    d.refinements.push_back(
        {"kelvinWake",
         Vec3(d.min.x(), s.halfDomain ? 0.0 : std::max(d.min.y(), -spread),
              hull.waterline - band),
         Vec3(hull.forwardPerpendicular, std::min(d.max.y(), spread), hull.waterline + band),
         cell, "Kelvin wedge of 19.47° from the bow, λ/" +
                   std::to_string(static_cast<int>(s.cellsPerWavelength)) + " cells"});
    return d;
}

}  // namespace keelson
