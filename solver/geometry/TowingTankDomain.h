#pragma once
// The towing-tank domain proposed from a hull (issue 8, item 4): a box sized in ship
// lengths around the hull, full or half (centre-plane symmetry), the reference study's
// boundary conditions as the preset (its Table 2), refinement regions for the free-surface
// band and the Kelvin wake, and the ship speed as U, Fr and Re together.
//
// Ship axes: x forward (the bow at +x), y to port, z up; the water flows past the ship
// towards −x. Distances are in L = L_pp = x_FP − x_AP:
//   upstream   ahead of the forward perpendicular (default 1.5 L),
//   downstream behind the aft perpendicular (3 L),
//   side       from the centre plane (1.5 L),
//   below      under the waterline (1.5 L),
//   above      over the waterline (0.5 L).
// A drift angle β turns the inflow, not the mesh: the water arrives with velocity
// −U (cos β, sin β, 0) (β > 0: the ship moves with its bow turned to port of its course,
// so the water comes from ahead and from port), which needs the full domain, and the side
// the water comes from becomes an inlet, the other an outlet.
//
// Refinement proposals (why, in each region's note):
//   - freeSurface: the band waterline ± 0.1 λ over the whole box, λ = 2π Fr² L the
//     wavelength of the transverse Kelvin waves; the steepest wave that does not break has
//     height λ/7 (crest to trough), so ±0.1 λ holds every crest and trough;
//   - kelvinWake: from the bow to the outlet, within the Kelvin wedge of half angle
//     asin(1/3) = 19.47° from the bow (its bounding box, widened by the half beam), in the
//     same band; cells of λ/cellsPerWavelength there.

#include <string>
#include <vector>

#include "solver/core/Types.h"

namespace keelson {

struct ShipSpeed {
    Scalar velocity = 0;  // U [m/s]
    Scalar froude = 0;    // Fr = U / √(g L) [-]
    Scalar reynolds = 0;  // Re = U L / ν [-]
};

// The other two from one of them; L [m], g [m/s²] and ν [m²/s] must be positive, the given
// value non-negative (std::invalid_argument naming the quantity otherwise).
ShipSpeed shipSpeedFromVelocity(Scalar velocity, Scalar length, Scalar gravity, Scalar nu);
ShipSpeed shipSpeedFromFroude(Scalar froude, Scalar length, Scalar gravity, Scalar nu);
ShipSpeed shipSpeedFromReynolds(Scalar reynolds, Scalar length, Scalar gravity, Scalar nu);

struct HullExtent {
    Scalar aftPerpendicular = 0;      // x_AP [m]
    Scalar forwardPerpendicular = 0;  // x_FP [m], > x_AP
    Scalar beam = 0;                  // B [m], > 0
    Scalar waterline = 0;             // z of the still waterline [m]
};

struct TowingTankSettings {
    Scalar upstream = 1.5, downstream = 3.0, side = 1.5, below = 1.5, above = 0.5;  // [L]
    bool halfDomain = true;  // y >= 0 with a centre-plane symmetry
    Scalar driftAngle = 0;   // β [rad]
    Scalar cellsPerWavelength = 20;
};

// One boundary of the box with its preset conditions (field → condition type).
struct DomainPatch {
    std::string name;
    std::string role;  // "inlet", "outlet", "top", "bottom", "side", "midPlane"
    int axis = 0;      // the box face lies at min (side = -1) or max (+1) of this axis
    int side = 1;
    std::string U, pRgh, alpha;
};

struct RefinementRegion {
    std::string name;
    Vec3 min = Vec3::Zero(), max = Vec3::Zero();  // [m]
    Scalar cellSize = 0;                          // proposed [m]
    std::string note;
};

struct TowingTankDomain {
    Scalar length = 0;  // L [m]
    Vec3 min = Vec3::Zero(), max = Vec3::Zero();
    Vec3 inflowVelocity = Vec3::Zero();  // [m/s]
    Scalar wavelength = 0;               // λ = 2π Fr² L [m]
    std::vector<DomainPatch> patches;
    std::vector<RefinementRegion> refinements;
};

// Throws std::invalid_argument naming the setting: x_FP <= x_AP, B <= 0, a non-positive
// extent, a drift angle with the half domain, |β| >= 90°, cellsPerWavelength <= 0.
TowingTankDomain towingTankDomain(const HullExtent& hull, const ShipSpeed& speed,
                                  const TowingTankSettings& settings = {});

}  // namespace keelson
