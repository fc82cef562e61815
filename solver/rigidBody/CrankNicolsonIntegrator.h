#pragma once
// Implicit second-order integration of the rigid body in Crank-Nicolson form: the
// external load is the average of its values at the two ends of the step (the flow
// solver provides loads at time levels only), and the body's own dynamics (inertia,
// gyroscopic terms, gravity, restraints) is taken at the midpoint of the step:
//
//   V* = (V_n + V_{n+1}) / 2,   v2* = (v2_n + v2_{n+1}) / 2
//   mid state: x1_n + dt/2 V*, q_n (x) exp(dt/2 v2*), velocities (V*, v2*)
//   nu_dot*  from (13) at the mid state under (tau_n + tau_{n+1}) / 2 + own load
//   V_{n+1} = V_n + dt A*,      v2_{n+1} = v2_n + dt v2_dot*
//   x1_{n+1} = x1_n + dt V*,    q_{n+1} = q_n (x) exp(dt v2*)
//
// solved by fixed-point iteration on (V_{n+1}, v2_{n+1}) (contraction ~ dt |v2| / 2 and
// (dt omega_spring)^2 / 4, so it converges for any time step that resolves the motion).
//
// Why: for linear dynamics this is the trapezoidal rule (A-stable, no numerical damping,
// second order). The midpoint form preserves every quadratic invariant of the body's own
// dynamics, so the kinetic energy 1/2 v2.I v2 and |I v2| of torque-free rotation are
// conserved to round-off for any time step, and the stability of spin about each principal
// axis is that of the exact motion. The end pose depends on the end load, so each outer iteration of
// a PIMPLE loop moves the body, which is what strongly coupled cases need.

#include "solver/rigidBody/RigidBodyIntegrator.h"

namespace keelson {

class CrankNicolsonIntegrator final : public RigidBodyIntegrator {
public:
    std::string name() const override { return "crankNicolson"; }
    bool endPoseDependsOnEndLoad() const override { return true; }
    RigidBodyState advance(const RigidBodyDynamics& dynamics, const RigidBodyStepStart& start,
                           const RigidBodyLoad& endExternalLoad, Scalar dt) const override;
};

}  // namespace keelson
