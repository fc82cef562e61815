#include "solver/rigidBody/MotionConstraint.h"

namespace keelson {

namespace {

// Zeroes the components of v whose `free` flag is false.
Vec3 keepFree(const Vec3& v, const std::array<bool, 3>& free)
{
    return {free[0] ? v.x() : 0.0, free[1] ? v.y() : 0.0, free[2] ? v.z() : 0.0};
}

int count(const std::array<bool, 3>& free)
{
    return int(free[0]) + int(free[1]) + int(free[2]);
}

bool all(const std::array<bool, 3>& free) { return count(free) == 3; }

std::string axes(ConstraintFrame frame, const std::array<bool, 3>& free)
{
    if (count(free) == 0) return "none";
    std::string s = frame == ConstraintFrame::earth ? "earth" : "body";
    const char* names[3] = {" x", " y", " z"};
    for (int i = 0; i < 3; ++i) {
        if (free[i]) s += names[i];
    }
    return s;
}

}  // namespace

MotionConstraint::MotionConstraint(ConstraintFrame translationFrame,
                                   std::array<bool, 3> freeTranslation,
                                   ConstraintFrame rotationFrame,
                                   std::array<bool, 3> freeRotation)
    : translationFrame_(translationFrame),
      rotationFrame_(rotationFrame),
      freeTranslation_(freeTranslation),
      freeRotation_(freeRotation)
{
}

MotionConstraint MotionConstraint::fixed()
{
    return {ConstraintFrame::earth, {false, false, false}, ConstraintFrame::body,
            {false, false, false}};
}

int MotionConstraint::freeCount() const
{
    return count(freeTranslation_) + count(freeRotation_);
}

std::string MotionConstraint::describe() const
{
    return "translation free along " + axes(translationFrame_, freeTranslation_) +
           "; rotation free about " + axes(rotationFrame_, freeRotation_);
}

FreeDirections MotionConstraint::freeDirections(const UnitQuaternion& attitude) const
{
    FreeDirections b(6, freeCount());
    b.setZero();
    // An earth axis e_i in body axes is R^T e_i, the i-th row of R.
    const Tensor3 r = attitude.rotationMatrix();
    int column = 0;
    for (int i = 0; i < 3; ++i) {
        if (!freeTranslation_[i]) continue;
        b.block<3, 1>(0, column++) = translationFrame_ == ConstraintFrame::earth
                                         ? Vec3(r.row(i).transpose())
                                         : Vec3(Vec3::Unit(i));
    }
    for (int i = 0; i < 3; ++i) {
        if (!freeRotation_[i]) continue;
        b.block<3, 1>(3, column++) = rotationFrame_ == ConstraintFrame::earth
                                         ? Vec3(r.row(i).transpose())
                                         : Vec3(Vec3::Unit(i));
    }
    return b;
}

Vector6 MotionConstraint::directionRateTerm(const RigidBodyState& state) const
{
    Vector6 c = Vector6::Zero();
    if (translationFrame_ == ConstraintFrame::earth && !all(freeTranslation_)) {
        c.head<3>() = -state.angularVelocity.cross(state.linearVelocity);
    }
    return c;
}

void MotionConstraint::constrainVelocity(RigidBodyState& state) const
{
    if (!all(freeTranslation_)) {
        if (translationFrame_ == ConstraintFrame::earth) {
            state.linearVelocity = state.toBody(keepFree(state.earthVelocity(), freeTranslation_));
        } else {
            state.linearVelocity = keepFree(state.linearVelocity, freeTranslation_);
        }
    }
    if (!all(freeRotation_)) {
        if (rotationFrame_ == ConstraintFrame::earth) {
            state.angularVelocity =
                state.toBody(keepFree(state.earthAngularVelocity(), freeRotation_));
        } else {
            state.angularVelocity = keepFree(state.angularVelocity, freeRotation_);
        }
    }
}

Vec3 MotionConstraint::constrainDisplacement(const Vec3& displacement) const
{
    if (translationFrame_ == ConstraintFrame::body) return displacement;
    return keepFree(displacement, freeTranslation_);
}

UnitQuaternion MotionConstraint::rotate(const UnitQuaternion& attitude,
                                        const Vec3& phiBody) const
{
    if (rotationFrame_ == ConstraintFrame::body || all(freeRotation_)) {
        return (attitude * UnitQuaternion::fromRotationVector(keepFree(phiBody, freeRotation_)))
            .normalised();
    }
    // q (x) exp(phi) = exp(R phi) (x) q: an earth-axes increment is applied on the left.
    const Vec3 phiEarth = keepFree(attitude.rotate(phiBody), freeRotation_);
    return (UnitQuaternion::fromRotationVector(phiEarth) * attitude).normalised();
}

}  // namespace keelson
