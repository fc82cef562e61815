#pragma once
// Time integration of the rigid-body motion over one time step [t_n, t_n + dt], in the
// form a partitioned fluid-structure loop needs (PIMPLE outer correctors):
//
// - the committed state at t_n, with the external (fluid) load tau_n and the
//   acceleration nu_dot_n at t_n, is kept unchanged during the step (RigidBodyStepStart);
// - every outer iteration hands in the latest estimate of the external load at
//   t_{n+1} and the integrator recomputes the end-of-step state from the start state
//   (advance() is a pure function of its arguments, so calling it again with the same
//   load gives the same state);
// - the body's own load (gravity, restraints) and the gyroscopic terms are evaluated at
//   the integrator's trial states and iterated to convergence inside advance().
//
// The integrators work with the earth-axes velocity of O, V = R v1, and the body-axes
// angular velocity v2, whose rates are R (v1_dot + v2 x v1) and v2_dot; in these
// variables a body in free flight (no load, CoG at O) translates exactly in a straight
// line while it spins. The attitude advances by the exponential map
// q_{n+1} = q_n (x) exp(dt v2*), the exact solution of eq. (10) for a constant rate v2*,
// and is renormalised after every step.
//
// Available integrators (makeRigidBodyIntegrator):
// - "symplectic" (SymplecticIntegrator.h): Stoermer-Verlet kick-drift-kick. The end
//   pose depends on the start state only, so the mesh moves once per time step and the
//   outer iterations only correct the end velocity; symplectic for the translational
//   motion in conservative fields and time-reversible; second order.
// - "crankNicolson" (CrankNicolsonIntegrator.h): implicit, second order, the external load
//   averaged between t_n and t_{n+1} and the body's dynamics at the midpoint of the step.
//   The end pose responds to the end load, which makes it the choice for strongly
//   coupled cases (water entry, light bodies); it conserves the kinetic energy and the
//   angular-momentum magnitude of torque-free rotation to round-off.

#include <memory>
#include <string>
#include <vector>

#include "solver/rigidBody/RigidBodyDynamics.h"

namespace keelson {

// The committed state at the start of a time step.
struct RigidBodyStepStart {
    RigidBodyState state;
    RigidBodyLoad externalLoad;     // tau_n: earth axes, moment about state.position
    BodyAcceleration acceleration;  // nu_dot_n under tau_n
};

class RigidBodyIntegrator {
public:
    virtual ~RigidBodyIntegrator() = default;

    // The name makeRigidBodyIntegrator accepts.
    virtual std::string name() const = 0;
    // False if the end-of-step position and attitude do not depend on the end load, so
    // that mesh motion need not be repeated in the outer iterations of a step.
    virtual bool endPoseDependsOnEndLoad() const = 0;

    // The state at t_n + dt, given the external load at t_n + dt (earth axes, moment about
    // the centre of rotation). Throws std::invalid_argument if dt <= 0 or not finite and
    // std::runtime_error if the internal iteration fails to converge (dt too large for
    // the rotation rate or restraint stiffness).
    virtual RigidBodyState advance(const RigidBodyDynamics& dynamics,
                                   const RigidBodyStepStart& start,
                                   const RigidBodyLoad& endExternalLoad, Scalar dt) const = 0;

protected:
    // (V, v2): earth-axes velocity of O and body-axes angular velocity.
    struct Velocities {
        Vec3 linear = Vec3::Zero();
        Vec3 angular = Vec3::Zero();
    };

    static Velocities velocities(const RigidBodyState& state);
    // `velocities` made admissible at the pose of `pose`.
    static Velocities constrained(const MotionConstraint& constraint,
                                  const RigidBodyState& pose, const Velocities& velocities);
    // The start pose moved for `time` with the constant (V, v2) (exact flow of (9)-(10)
    // for that motion, constrained), carrying `velocities` (constrained at the new pose).
    static RigidBodyState drift(const MotionConstraint& constraint, const RigidBodyState& start,
                                const Velocities& velocities, Scalar time);
    // velocities + time * (R (v1_dot + v2 x v1), v2_dot) with the rates taken at `at`.
    static Velocities kick(const Velocities& velocities, const RigidBodyState& at,
                           const BodyAcceleration& acceleration, Scalar time);

    // Fixed-point iteration on the end-of-step velocities: at most maxIterations sweeps,
    // converged when |dV| + L |dv2| between sweeps is below `tolerance` times the same
    // measure of the velocities and of their change over the step (L:
    // RigidBodyProperties::characteristicLength), so round-off in either part cannot stall
    // the test.
    static constexpr int maxIterations = 100;
    static constexpr Scalar tolerance = 1e-13;
    static bool converged(const Velocities& previous, const Velocities& next,
                          const Velocities& start, Scalar length);
    [[noreturn]] void throwNotConverged(const RigidBodyState& start, Scalar dt) const;
    void checkTimeStep(Scalar dt) const;
};

// The names of the available integrators, for messages and user interfaces.
std::vector<std::string> rigidBodyIntegratorNames();

// Throws std::invalid_argument naming the valid integrators if `name` is unknown.
std::unique_ptr<RigidBodyIntegrator> makeRigidBodyIntegrator(const std::string& name);

}  // namespace keelson
