#pragma once
// Wave damping zones ("numerical beaches"): the momentum sink
//
//   S_U = −ρ λ(x) (U − U_ref)        [N/m³]
//
// added to the momentum equation next to far boundaries, so that waves running out of the
// region of interest are absorbed instead of reflected. A closed tank otherwise keeps
// ringing at its sloshing periods, and a floating body rides those standing waves long
// after its own motion has died out (the water entry of issue 6). The rate λ rises
// smoothly from 0 where the zone starts to λ_max where it ends and stays there beyond:
//
//   λ = λ_max (1 − cos(π s)) / 2,   s = clamp((d − d_start) / (d_end − d_start), 0, 1)
//
// with d the distance from an axis (a cylindrical tank's wall) or from a plane (a towing
// tank's outlet or side). The smooth start keeps the zone's edge from reflecting what the
// zone is there to absorb. Choosing λ_max: a wave crossing the zone at its group velocity
// c_g must decay many times over, λ_max L / c_g ≫ 1 for a zone of length L (its amplitude
// falls as e^{−λt/2}), while λ_max should not be far above the wave's angular frequency ω,
// or the zone turns into a wall that reflects it.
//
// The sink enters the momentum matrix implicitly (ρ λ V on the diagonal, ρ λ V U_ref in the
// source), so any rate is stable with any time step.

#include <string>
#include <vector>

#include "solver/core/Types.h"

namespace keelson {

class PolyMesh;

enum class DampingDistance {
    Radial,  // distance from the line through `origin` along `direction`
    Planar,  // signed distance from the plane through `origin` with normal `direction`
};

struct DampingZone {
    DampingDistance distance = DampingDistance::Radial;
    Vec3 origin = Vec3::Zero();
    Vec3 direction = Vec3::UnitZ();  // axis (radial) or the normal pointing into the zone
    Scalar start = 0;                // d where damping starts [m]
    Scalar end = 0;                  // d where λ reaches λ_max [m], > start
    Scalar rate = 0;                 // λ_max [1/s], >= 0
    Vec3 referenceVelocity = Vec3::Zero();  // U_ref [m/s]
};

// Throws std::invalid_argument naming the zone (`name`) and the field if a zone cannot be
// used: zero direction, end not beyond start, negative or non-finite rate.
void checkDampingZone(const DampingZone& zone, const std::string& name);

// λ(x) of one zone [1/s].
Scalar dampingRate(const DampingZone& zone, const Vec3& x);

// The sink of all zones per cell, as an implicit and an explicit part: for cell c,
// S_U V = −ρ (implicitRate[c] U − explicitVelocityRate[c]) V with implicitRate = Σ λ_i and
// explicitVelocityRate = Σ λ_i U_ref,i.
struct DampingCoefficients {
    ScalarList implicitRate;          // [1/s]
    VectorList explicitVelocityRate;  // [m/s²]
    bool empty() const { return implicitRate.empty(); }
};
DampingCoefficients dampingCoefficients(const PolyMesh& mesh,
                                        const std::vector<DampingZone>& zones);

}  // namespace keelson
