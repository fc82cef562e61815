#pragma once
// The rigid-body equations of motion (13) of the reference study (Fossen 1994), about
// the centre of rotation O, in body axes, for nu = (v1, v2) = (u, v, w, p, q, r):
//
//   m [v1_dot + v2 x v1 + v2_dot x r_g + v2 x (v2 x r_g)]             = F = (X, Y, Z)
//   I_O v2_dot + v2 x (I_O v2) + m r_g x (v1_dot + v2 x v1)           = M = (K, M, N)
//
// Written out component by component with I_O as in RigidBodyProperties.h these are the
// six scalar equations printed as (13), e.g. the first
//   m [u_dot - v r + w q - x_g (q^2 + r^2) + y_g (p q - r_dot) + z_g (p r + q_dot)] = X.
// In matrix form M nu_dot = tau - n(nu), with the mass matrix M of RigidBodyProperties
// and the Coriolis/centripetal terms
//
//   n(nu) = ( m [v2 x v1 + v2 x (v2 x r_g)] ,  v2 x (I_O v2) + m r_g x (v2 x v1) ).
//
// The body-axes load tau comes from the earth-axes force and moment about O by the
// projection (11)-(12): F = R^T F_e, M = R^T M_e (R^T = J1^{-1}). M is symmetric
// positive definite and constant; its inverse is formed once (RigidBodyProperties). With
// constraints the reduced system of MotionConstraint.h is solved by LDL^T instead.

#include "solver/core/Types.h"
#include "solver/rigidBody/MotionConstraint.h"
#include "solver/rigidBody/RigidBodyLoad.h"
#include "solver/rigidBody/RigidBodyProperties.h"
#include "solver/rigidBody/RigidBodyState.h"

namespace keelson {

// Time derivatives of the body-axes velocities: v1_dot = (u_dot, v_dot, w_dot) and
// v2_dot = (p_dot, q_dot, r_dot).
struct BodyAcceleration {
    Vec3 linear = Vec3::Zero();   // [m/s^2]
    Vec3 angular = Vec3::Zero();  // [rad/s^2]
};

// n(nu) above, body axes (first three: force-like, last three: moment-like).
Vector6 coriolisCentripetalTerms(const RigidBodyProperties& properties,
                                 const RigidBodyState& state);

// (X, Y, Z, K, M, N) of (11)-(12) from an earth-axes load about O.
Vector6 bodyLoad(const RigidBodyState& state, const RigidBodyLoad& earthLoad);

// Solves (13) for nu_dot under `constraint`. The state's velocity must be admissible
// (MotionConstraint::constrainVelocity); then nu_dot keeps it so.
BodyAcceleration solveEquationsOfMotion(const RigidBodyProperties& properties,
                                        const RigidBodyState& state,
                                        const RigidBodyLoad& earthLoad,
                                        const MotionConstraint& constraint = {});

// The generalised reaction (body axes, about O) the constraints exert for the motion
// nu_dot: M nu_dot + n(nu) - tau. Zero when all degrees of freedom are free.
Vector6 constraintReaction(const RigidBodyProperties& properties, const RigidBodyState& state,
                           const RigidBodyLoad& earthLoad, const BodyAcceleration& acceleration);

// Absolute (inertial) acceleration of O in earth axes, R (v1_dot + v2 x v1): what the
// earth-fixed position x1 experiences.
Vec3 inertialAccelerationOfOrigin(const RigidBodyState& state,
                                  const BodyAcceleration& acceleration);

}  // namespace keelson
