#pragma once
// Free-floating equilibrium in heave and pitch: the draft and trim at which a hull of
// given mass and centre of gravity G floats, at a fixed heel.
//
// Residuals (ship axes, n the waterplane normal):
//   F1 = (ρ∇ − m)/m                         (weight = buoyancy)
//   F2 = [(B − G) × n]_y / L                (B and G on one vertical: no pitch moment)
// with L the hull's bounding-box length. Newton's method with the exact Jacobian from
// the waterplane integrals: moving the plane by δT along the ship's z axis changes the
// volume by A_wp n_z δT, turning it by δθ about the transverse line through P_ref by
// A_wp s_F δθ (s_F the LCF from P_ref along u), and the first moment ∇B by
// n_z A_wp F δT and (A_wp s_F F + I_L u + I_LT v) δθ; dn/dθ = −u. Steps are halved while
// they do not reduce |F|. The start is the level draft at which ρ∇ = m (safeguarded
// Newton on the draft alone).

#include "solver/core/Types.h"
#include "solver/geometry/HydrostaticHull.h"

namespace keelson {

struct FloatingEquilibriumOptions {
    Scalar heel = 0.0;  // rad, held fixed
    int maxIterations = 50;
    Scalar tolerance = 1e-12;  // on |F1| and |F2|
};

struct FloatingEquilibrium {
    FloatingPosition position;
    HydrostaticProperties properties;
    int iterations = 0;
    Scalar massResidual = 0.0;   // ρ∇ − m, kg
    Scalar trimmingLever = 0.0;  // [(B − G) × n]_y, m
};

// Throws std::invalid_argument for a non-positive mass or a non-finite G,
// std::domain_error when the mass exceeds the buoyancy of the fully submerged hull
// (it sinks), and std::runtime_error naming the last iterate and its residuals when
// Newton's method does not converge.
FloatingEquilibrium findFloatingEquilibrium(const HydrostaticHull& hull, Scalar mass,
                                            const Vec3& centreOfGravity,
                                            const FloatingEquilibriumOptions& options = {});

}  // namespace keelson
