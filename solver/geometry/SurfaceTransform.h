#pragma once
// A similarity-type transform of geometry: p' = R (S p) + t, i.e. scale first (about the
// origin, per axis), then rotate (about the origin), then translate. This is the order a
// user states "scale the CAD export by 0.001, turn it by 90 degrees about z, move it up by
// 0.2 m" in, and the order io's geometry import applies after its unit and axis conversion.

#include "solver/core/Types.h"

namespace keelson {

struct SurfaceTransform {
    Vec3 scale = Vec3::Ones();               // per-axis factors; negative factors mirror
    Tensor3 rotation = Tensor3::Identity();  // proper rotation (orthonormal, det = +1)
    Vec3 translation = Vec3::Zero();         // metres

    // p' = R (S p) + t
    Vec3 apply(const Vec3& p) const;
    // The linear part R S.
    Tensor3 linearPart() const;
    // True when R S has a negative determinant (an odd number of mirrored axes), so a
    // transformed surface must reverse its triangles to keep its orientation.
    bool mirrors() const;
    // Throws std::invalid_argument when a scale factor is zero or not finite, or the
    // rotation is not orthonormal with determinant +1 (to 1e-9).
    void validate() const;
};

// Rotation by Tait–Bryan angles in radians, applied about the fixed x axis first, then y,
// then z: R = Rz(angleZ) Ry(angleY) Rx(angleX). Positive angles turn right-handed.
Tensor3 rotationFromAngles(Scalar angleX, Scalar angleY, Scalar angleZ);

// Same with the angles in degrees (what a user types).
Tensor3 rotationFromDegrees(const Vec3& degrees);

}  // namespace keelson
