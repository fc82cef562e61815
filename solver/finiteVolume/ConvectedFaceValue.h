#pragma once
// The value of a transported quantity on an internal face by a convection scheme, for the
// flux direction given: one face at a time, so that a loop forms each value where it uses
// it (the deferred correction of the convection term, α's high-order flux) instead of
// writing a list of face values first and reading it back.

#include <algorithm>
#include <cmath>

#include "solver/fields/VolField.h"
#include "solver/finiteVolume/FaceInterpolation.h"

namespace keelson {

namespace convectionDetail {

// TVD limiter ψ(r) with r the ratio of upwind to local gradient (Sweby's form for
// unstructured meshes: r = 2 d·∇φ_C / (φ_D − φ_C) − 1).
inline Scalar limiter(ConvectionScheme scheme, Scalar r)
{
    switch (scheme) {
        case ConvectionScheme::VanLeer:
            return (r + std::abs(r)) / (1.0 + std::abs(r));
        case ConvectionScheme::LimitedLinear:
            return std::max(std::min(2.0 * r, 1.0), 0.0);
        default:
            return 1.0;
    }
}

// One scalar component: φ_P, φ_N and their gradients, upwind side from the flux sign.
inline Scalar faceValue(ConvectionScheme scheme, Scalar w, Scalar flux, Scalar phiP, Scalar phiN,
                        const Vec3& gradP, const Vec3& gradN, const Vec3& cP, const Vec3& cN,
                        const Vec3& cf)
{
    const bool fromOwner = flux >= 0;
    const Scalar phiC = fromOwner ? phiP : phiN;
    const Scalar phiD = fromOwner ? phiN : phiP;
    const Vec3& gradC = fromOwner ? gradP : gradN;
    switch (scheme) {
        case ConvectionScheme::Upwind:
            return phiC;
        case ConvectionScheme::Linear:
            return w * phiP + (1 - w) * phiN;
        case ConvectionScheme::LinearUpwind:
            return phiC + gradC.dot(cf - (fromOwner ? cP : cN));
        case ConvectionScheme::VanLeer:
        case ConvectionScheme::LimitedLinear: {
            const Scalar linear = w * phiP + (1 - w) * phiN;
            const Scalar dPhi = phiD - phiC;
            const Vec3 d = fromOwner ? Vec3(cN - cP) : Vec3(cP - cN);
            const Scalar r = std::abs(dPhi) > 1e-300 ? 2.0 * d.dot(gradC) / dPhi - 1.0 : 0.0;
            const Scalar psi = limiter(scheme, r);
            return psi * linear + (1 - psi) * phiC;
        }
    }
    return phiC;
}

inline bool needsGradient(ConvectionScheme scheme)
{
    return scheme != ConvectionScheme::Upwind && scheme != ConvectionScheme::Linear;
}

}  // namespace convectionDetail

// φ on internal face f for flux `flux`; `gradient` is the field's cell gradient (not read
// by upwind and linear, which may pass an empty list).
inline Scalar convectedFaceValue(const VolScalarField& field, const ScalarList& flux,
                                 ConvectionScheme scheme, const VectorList& gradient, Label f)
{
    const PolyMesh& mesh = field.mesh();
    const Label P = mesh.owner()[f], N = mesh.neighbour()[f];
    const auto& C = mesh.cellCentres();
    static const Vec3 zeroGrad = Vec3::Zero();
    const bool withGradient = convectionDetail::needsGradient(scheme);
    return convectionDetail::faceValue(scheme, mesh.weights()[f], flux[f], field[P], field[N],
                                       withGradient ? gradient[P] : zeroGrad,
                                       withGradient ? gradient[N] : zeroGrad, C[P], C[N],
                                       mesh.faceCentres()[f]);
}

// U on internal face f, component by component; (∇U)_ij = ∂U_j/∂x_i, so column k of the
// gradient is the gradient of component k.
inline Vec3 convectedFaceValue(const VolVectorField& field, const ScalarList& flux,
                               ConvectionScheme scheme, const std::vector<Tensor3>& gradient,
                               Label f)
{
    const PolyMesh& mesh = field.mesh();
    const Label P = mesh.owner()[f], N = mesh.neighbour()[f];
    const auto& C = mesh.cellCentres();
    const bool withGradient = convectionDetail::needsGradient(scheme);
    Vec3 value;
    for (int k = 0; k < 3; ++k) {
        const Vec3 gP = withGradient ? Vec3(gradient[P].col(k)) : Vec3::Zero();
        const Vec3 gN = withGradient ? Vec3(gradient[N].col(k)) : Vec3::Zero();
        value[k] = convectionDetail::faceValue(scheme, mesh.weights()[f], flux[f], field[P][k],
                                               field[N][k], gP, gN, C[P], C[N],
                                               mesh.faceCentres()[f]);
    }
    return value;
}

}  // namespace keelson
