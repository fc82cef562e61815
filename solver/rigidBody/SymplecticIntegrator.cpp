#include "solver/rigidBody/SymplecticIntegrator.h"

namespace keelson {

RigidBodyState SymplecticIntegrator::advance(const RigidBodyDynamics& dynamics,
                                             const RigidBodyStepStart& start,
                                             const RigidBodyLoad& endExternalLoad,
                                             Scalar dt) const
{
    checkTimeStep(dt);
    const MotionConstraint& constraint = dynamics.constraint();
    const Scalar length = dynamics.properties().characteristicLength();
    const Velocities v0 = velocities(start.state);
    const Velocities half = constrained(
        constraint, start.state, kick(v0, start.state, start.acceleration, 0.5 * dt));
    RigidBodyState end = drift(constraint, start.state, half, dt);

    // Second kick, implicit in the end velocity; predicted with the start acceleration.
    Velocities trial = constrained(constraint, end,
                                   kick(half, start.state, start.acceleration, 0.5 * dt));
    for (int iteration = 0; iteration < maxIterations; ++iteration) {
        end.linearVelocity = end.toBody(trial.linear);
        end.angularVelocity = trial.angular;
        const BodyAcceleration a = dynamics.acceleration(end, endExternalLoad);
        const Velocities next = constrained(constraint, end, kick(half, end, a, 0.5 * dt));
        const bool done = converged(trial, next, v0, length);
        trial = next;
        if (done) {
            end.linearVelocity = end.toBody(trial.linear);
            end.angularVelocity = trial.angular;
            // Again in body axes, so that constrained components are exactly zero there.
            constraint.constrainVelocity(end);
            return end;
        }
    }
    throwNotConverged(start.state, dt);
}

}  // namespace keelson
