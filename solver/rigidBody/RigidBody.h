#pragma once
// A rigid body with six degrees of freedom (reference study section 2.3): properties,
// state, integrator, constraint and restraints, driven step by step by the flow solver.
//
// Use inside a PIMPLE time loop:
//
//   RigidBody hull(dynamics, initialState, "crankNicolson");
//   hull.setAccelerationRelaxation(0.7);
//   hull.setExternalLoad(fluidLoadAtStart);            // once, before the first step
//   for (each time step) {
//       for (each outer iteration) {
//           hull.update(fluidLoad(hull.state()), dt);  // end-of-step trial state
//           move the mesh to hull.state(), solve the flow ...
//       }
//       hull.commit();                                 // accept the step
//   }
//
// The external load is earth axes with the moment about the body's current centre of
// rotation, hull.state().position (RigidBodyLoad::shifted converts).
//
// Acceleration relaxation. In a partitioned coupling the fluid load responds to the body
// acceleration through the added mass m_a; iterating body and fluid in turn multiplies an
// acceleration error by -m_a/m per outer iteration, which diverges for light bodies
// (m_a >= m, e.g. a sphere of density ratio <= 0.5, for which m_a = rho_w V / 2 >= m).
// Under-relaxing the part of the acceleration that the external load produces,
// a_k = alpha a(tau_k) + (1 - alpha) a_{k-1}, multiplies the error by
// 1 - alpha (1 + m_a/m) instead, which converges for alpha < 2 / (1 + m_a/m) (optimum
// 1 / (1 + m_a/m)). That acceleration is linear in the load, so it is done by relaxing the
// load handed to the integrator: tau*_k = alpha tau_k + (1 - alpha) tau*_{k-1}, starting
// each step from tau*_0 = tau_n. Gravity, restraints and inertia terms are not relaxed,
// and a converged outer loop (tau_k = tau_{k-1}) gives the unrelaxed solution.

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "solver/rigidBody/RigidBodyDynamics.h"
#include "solver/rigidBody/RigidBodyIntegrator.h"

namespace keelson {

class RigidBody {
public:
    // Throws std::invalid_argument if the integrator name is unknown (listing the valid
    // ones), the initial state is not finite, or its velocity violates the constraint by
    // more than 1e-9 relative.
    RigidBody(RigidBodyDynamics dynamics, const RigidBodyState& initialState,
              const std::string& integratorName = "crankNicolson");

    // alpha in (0, 1]; 1 (the default) is no relaxation.
    void setAccelerationRelaxation(Scalar alpha);
    Scalar accelerationRelaxation() const { return relaxation_; }
    // The external load at the current (committed) time, e.g. from the initial flow
    // field; the default is zero. Not allowed while a step is in progress.
    void setExternalLoad(const RigidBodyLoad& externalLoad);
    // Not allowed while a step is in progress.
    void addRestraint(std::shared_ptr<const RigidBodyRestraint> restraint);

    // One outer iteration: the end-of-step state for the latest estimate of the external
    // load at t + dt, computed from the state at the start of the step. dt must be the
    // same in all iterations of a step.
    const RigidBodyState& update(const RigidBodyLoad& externalLoad, Scalar dt);
    // Accepts the last update as the start of the next step. Throws std::logic_error if
    // no update was made since the last commit.
    void commit();
    bool stepInProgress() const { return stepInProgress_; }

    // The latest state: the trial end-of-step state during a step, the committed one
    // otherwise; acceleration and loads belong to it.
    const RigidBodyState& state() const { return state_; }
    const RigidBodyState& startState() const { return start_.state; }
    const BodyAcceleration& acceleration() const { return acceleration_; }
    // The external load last handed in, and the relaxed one the integrator used.
    const RigidBodyLoad& externalLoad() const { return externalLoad_; }
    const RigidBodyLoad& relaxedExternalLoad() const { return relaxedLoad_; }
    // The reaction of the constraints on the body (body axes, about O) at state().
    Vector6 constraintReaction() const;
    // Time of state() [s], counted from 0 at construction.
    Scalar time() const { return stepInProgress_ ? time_ + dt_ : time_; }

    const RigidBodyDynamics& dynamics() const { return dynamics_; }
    const RigidBodyProperties& properties() const { return dynamics_.properties(); }
    const RigidBodyIntegrator& integrator() const { return *integrator_; }

    // Pose of the reference geometry (e.g. the undisplaced hull mesh):
    // x = rotation() x_ref + translation(), translation() = x1 - R centreOfRotation.
    Tensor3 rotation() const { return state_.rotationMatrix(); }
    Vec3 translation() const;
    Vec3 transformReferencePoint(const Vec3& referencePoint) const;
    // Earth-axes velocity of the body point at `referencePoint` (reference geometry).
    Vec3 referencePointVelocity(const Vec3& referencePoint) const;

    // One row of the monitors CSV for state(): position of O, Euler angles, quaternion,
    // body-axes velocities, external load (earth axes, moment about O). Names carry
    // units, e.g. "z [m]", "pitch [deg]"; the order is fixed.
    std::vector<std::pair<std::string, Scalar>> monitorValues() const;

private:
    void requireNoStepInProgress(const char* what) const;

    RigidBodyDynamics dynamics_;
    std::shared_ptr<const RigidBodyIntegrator> integrator_;
    Scalar relaxation_ = 1;

    RigidBodyStepStart start_;
    RigidBodyState state_;
    BodyAcceleration acceleration_;
    RigidBodyLoad externalLoad_;
    RigidBodyLoad relaxedLoad_;
    Scalar time_ = 0;
    Scalar dt_ = 0;
    bool stepInProgress_ = false;
};

}  // namespace keelson
