#include "solver/rigidBody/CrankNicolsonIntegrator.h"

namespace keelson {

RigidBodyState CrankNicolsonIntegrator::advance(const RigidBodyDynamics& dynamics,
                                                const RigidBodyStepStart& start,
                                                const RigidBodyLoad& endExternalLoad,
                                                Scalar dt) const
{
    checkTimeStep(dt);
    const MotionConstraint& constraint = dynamics.constraint();
    const Scalar length = dynamics.properties().characteristicLength();
    const RigidBodyLoad midLoad = 0.5 * (start.externalLoad + endExternalLoad);
    const Velocities v0 = velocities(start.state);

    // Predictor: explicit Euler with the start acceleration.
    Velocities end = kick(v0, start.state, start.acceleration, dt);
    for (int iteration = 0; iteration < maxIterations; ++iteration) {
        const Velocities mean{0.5 * (v0.linear + end.linear), 0.5 * (v0.angular + end.angular)};
        const RigidBodyState mid = drift(constraint, start.state, mean, 0.5 * dt);
        const BodyAcceleration a = dynamics.acceleration(mid, midLoad);
        const Velocities midVelocities = velocities(mid);
        RigidBodyState endState = drift(constraint, start.state, midVelocities, dt);
        const Velocities next = constrained(constraint, endState, kick(v0, mid, a, dt));
        const bool done = converged(end, next, v0, length);
        end = next;
        if (done) {
            endState.linearVelocity = endState.toBody(end.linear);
            endState.angularVelocity = end.angular;
            // Again in body axes, so that constrained components are exactly zero there.
            constraint.constrainVelocity(endState);
            return endState;
        }
    }
    throwNotConverged(start.state, dt);
}

}  // namespace keelson
