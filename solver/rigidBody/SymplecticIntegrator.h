#pragma once
// Stoermer-Verlet (velocity Verlet, kick-drift-kick) integration of the rigid body:
//
//   kick   V* = V_n + dt/2 A_n,                  v2* = v2_n + dt/2 v2_dot_n
//   drift  x1_{n+1} = x1_n + dt V*,              q_{n+1} = q_n (x) exp(dt v2*)
//   kick   V_{n+1} = V* + dt/2 A_{n+1},          v2_{n+1} = v2* + dt/2 v2_dot_{n+1}
//
// with A = R (v1_dot + v2 x v1) the absolute acceleration of O and the rates at n + 1
// taken at the end state under the end-of-step load. The second kick depends on the end
// velocity through the gyroscopic and damping terms and is iterated to convergence.
//
// Why: for a translating body in a position-dependent conservative field (gravity,
// springs) this is the classical symplectic leapfrog, exact for constant acceleration,
// with bounded energy error; the scheme is symmetric (its adjoint is itself), hence
// time-reversible and second order for the full motion. The end pose depends only on the
// start state, like OpenFOAM's symplectic sixDoF solver, so in a PIMPLE loop the mesh is
// moved once per time step and the outer iterations refine the end velocity. It does not
// conserve the energy of torque-free tumbling exactly (the error is bounded and O(dt^2));
// use crankNicolson where that matters.

#include "solver/rigidBody/RigidBodyIntegrator.h"

namespace keelson {

class SymplecticIntegrator final : public RigidBodyIntegrator {
public:
    std::string name() const override { return "symplectic"; }
    bool endPoseDependsOnEndLoad() const override { return false; }
    RigidBodyState advance(const RigidBodyDynamics& dynamics, const RigidBodyStepStart& start,
                           const RigidBodyLoad& endExternalLoad, Scalar dt) const override;
};

}  // namespace keelson
