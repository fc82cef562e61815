#include "solver/rigidBody/EquationsOfMotion.h"

#include <Eigen/Cholesky>

namespace keelson {

namespace {

Vector6 stack(const Vec3& a, const Vec3& b)
{
    Vector6 v;
    v << a, b;
    return v;
}

}  // namespace

Vector6 coriolisCentripetalTerms(const RigidBodyProperties& properties,
                                 const RigidBodyState& state)
{
    const Scalar m = properties.mass();
    const Vec3& rg = properties.centreOfGravityOffset();
    const Vec3& v1 = state.linearVelocity;
    const Vec3& w = state.angularVelocity;
    const Vec3 transport = w.cross(v1);
    return stack(m * (transport + w.cross(w.cross(rg))),
                 w.cross(properties.inertiaAboutCentreOfRotation() * w) +
                     m * rg.cross(transport));
}

Vector6 bodyLoad(const RigidBodyState& state, const RigidBodyLoad& earthLoad)
{
    return stack(state.toBody(earthLoad.force), state.toBody(earthLoad.moment));
}

BodyAcceleration solveEquationsOfMotion(const RigidBodyProperties& properties,
                                        const RigidBodyState& state,
                                        const RigidBodyLoad& earthLoad,
                                        const MotionConstraint& constraint)
{
    const Matrix6& mass = properties.massMatrix();
    const Vector6 rhs = bodyLoad(state, earthLoad) - coriolisCentripetalTerms(properties, state);
    Vector6 nuDot = Vector6::Zero();
    if (constraint.allDegreesFree()) {
        nuDot = properties.inverseMassMatrix() * rhs;
    } else if (constraint.freeCount() > 0) {
        using Reduced = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
        using ReducedVector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1, 0, 6, 1>;
        const FreeDirections b = constraint.freeDirections(state.orientation);
        const Vector6 c = constraint.directionRateTerm(state);
        const Reduced reducedMass = b.transpose() * mass * b;
        const ReducedVector reducedRhs = b.transpose() * (rhs - mass * c);
        const ReducedVector xiDot = reducedMass.ldlt().solve(reducedRhs);
        nuDot = b * xiDot + c;
    }
    return {nuDot.head<3>(), nuDot.tail<3>()};
}

Vector6 constraintReaction(const RigidBodyProperties& properties, const RigidBodyState& state,
                           const RigidBodyLoad& earthLoad, const BodyAcceleration& acceleration)
{
    return properties.massMatrix() * stack(acceleration.linear, acceleration.angular) +
           coriolisCentripetalTerms(properties, state) - bodyLoad(state, earthLoad);
}

Vec3 inertialAccelerationOfOrigin(const RigidBodyState& state,
                                  const BodyAcceleration& acceleration)
{
    return state.toEarth(acceleration.linear +
                         state.angularVelocity.cross(state.linearVelocity));
}

}  // namespace keelson
