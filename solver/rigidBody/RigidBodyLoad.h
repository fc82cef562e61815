#pragma once
// A force and a moment acting on a rigid body. Unless a function says otherwise the
// components are earth axes and the moment is about the body's current centre of
// rotation O (the state's x1), as the equations of motion (13) need after the
// projection (11)-(12).

#include <Eigen/Geometry>

#include "solver/core/Types.h"

namespace keelson {

struct RigidBodyLoad {
    Vec3 force = Vec3::Zero();   // [N]
    Vec3 moment = Vec3::Zero();  // [N m]

    // The same load with its moment taken about `newPoint` instead of `point`:
    // M_new = M + (point - newPoint) x F.
    RigidBodyLoad shifted(const Vec3& point, const Vec3& newPoint) const
    {
        return {force, moment + (point - newPoint).cross(force)};
    }
    // A force applied at `applicationPoint`, moment about `referencePoint`.
    static RigidBodyLoad forceAt(const Vec3& force, const Vec3& applicationPoint,
                                 const Vec3& referencePoint)
    {
        return {force, (applicationPoint - referencePoint).cross(force)};
    }

    RigidBodyLoad& operator+=(const RigidBodyLoad& other)
    {
        force += other.force;
        moment += other.moment;
        return *this;
    }
    friend RigidBodyLoad operator+(RigidBodyLoad a, const RigidBodyLoad& b) { return a += b; }
    friend RigidBodyLoad operator*(Scalar s, const RigidBodyLoad& a)
    {
        return {s * a.force, s * a.moment};
    }
};

}  // namespace keelson
