#include "solver/fields/BoundaryCondition.h"

#include "solver/mesh/CellFaceGather.h"
#include "solver/mesh/PolyMesh.h"

namespace keelson {

namespace {

template <class T>
void resize(const Patch& patch, BoundaryCoefficients<T>& coeffs)
{
    coeffs.internal.resize(patch.size);
    coeffs.boundary.resize(patch.size);
}

}  // namespace

template <class T>
void FixedValueCondition<T>::update(const PolyMesh&, const Patch& patch, const std::vector<T>&,
                                    const BoundaryContext&, BoundaryCoefficients<T>& coeffs)
{
    resize(patch, coeffs);
    parallelFor(patch.size, [&](Label i) {
        coeffs.internal[i] = zeroValue<T>();
        coeffs.boundary[i] = value_;
    });
}

template <class T>
void ZeroGradientCondition<T>::update(const PolyMesh&, const Patch& patch,
                                      const std::vector<T>&, const BoundaryContext&,
                                      BoundaryCoefficients<T>& coeffs)
{
    resize(patch, coeffs);
    parallelFor(patch.size, [&](Label i) {
        coeffs.internal[i] = oneValue<T>();
        coeffs.boundary[i] = zeroValue<T>();
    });
}

template <class T>
void InletOutletCondition<T>::update(const PolyMesh&, const Patch& patch,
                                     const std::vector<T>&, const BoundaryContext& context,
                                     BoundaryCoefficients<T>& coeffs)
{
    resize(patch, coeffs);
    parallelFor(patch.size, [&](Label i) {
        const Scalar flux = context.faceFlux ? (*context.faceFlux)[patch.start + i] : 0.0;
        const bool inflow = flux < 0;
        coeffs.internal[i] = inflow ? zeroValue<T>() : oneValue<T>();
        coeffs.boundary[i] = inflow ? inletValue_ : zeroValue<T>();
    });
}

template <class T>
void EmptyCondition<T>::update(const PolyMesh&, const Patch&, const std::vector<T>&,
                               const BoundaryContext&, BoundaryCoefficients<T>& coeffs)
{
    // No coefficients: the operators skip empty patches and the field's boundary values
    // there mirror the cells (VolField). An empty patch is half the faces of a 2D mesh:
    // a = 1, b = 0 on each took 5.8 MB of the 36,288-cell dam break's 92 MB heap.
    coeffs.internal = {};
    coeffs.boundary = {};
}

Tensor3 wedgeSideRotation(const Vec3& faceNormal)
{
    Eigen::Index axis = 0;
    faceNormal.cwiseAbs().maxCoeff(&axis);
    const Vec3 centreNormal = Vec3::Unit(axis) * (faceNormal[axis] < 0 ? -1.0 : 1.0);
    // Rodrigues' formula for the rotation taking a to b (unit vectors, a·b > 0 here since
    // b is nearest to a): R = I + [v]× + [v]×² / (1 + a·b), v = a × b.
    const Vec3 v = centreNormal.cross(faceNormal);
    const Scalar c = centreNormal.dot(faceNormal);
    Tensor3 vx;
    vx << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return Tensor3::Identity() + vx + vx * vx / (1.0 + c);
}

template <>
void WedgeCondition<Scalar>::update(const PolyMesh&, const Patch& patch, const ScalarList&,
                                    const BoundaryContext&, BoundaryCoefficients<Scalar>& coeffs)
{
    resize(patch, coeffs);
    parallelFor(patch.size, [&](Label i) {
        coeffs.internal[i] = 1.0;
        coeffs.boundary[i] = 0.0;
    });
}

template <>
void WedgeCondition<Vec3>::update(const PolyMesh& mesh, const Patch& patch,
                                  const VectorList& internal, const BoundaryContext&,
                                  BoundaryCoefficients<Vec3>& coeffs)
{
    // U_b = R U_P: the diagonal of R is implicit, the rest explicit (as for slip).
    resize(patch, coeffs);
    parallelFor(patch.size, [&](Label i) {
        const Label face = patch.start + i;
        const Tensor3 R = wedgeSideRotation(mesh.faceAreas()[face] / mesh.faceAreaMagnitudes()[face]);
        const Vec3& uP = internal[mesh.owner()[face]];
        const Vec3 a = R.diagonal();
        coeffs.internal[i] = a;
        coeffs.boundary[i] = R * uP - a.cwiseProduct(uP);
    });
}

template class FixedValueCondition<Scalar>;
template class FixedValueCondition<Vec3>;
template class ZeroGradientCondition<Scalar>;
template class ZeroGradientCondition<Vec3>;
template class InletOutletCondition<Scalar>;
template class InletOutletCondition<Vec3>;
template class EmptyCondition<Scalar>;
template class EmptyCondition<Vec3>;
template class WedgeCondition<Scalar>;
template class WedgeCondition<Vec3>;

void FixedGradientCondition::update(const PolyMesh& mesh, const Patch& patch, const ScalarList&,
                                    const BoundaryContext&, BoundaryCoefficients<Scalar>& coeffs)
{
    resize(patch, coeffs);
    gradient_.resize(patch.size, 0.0);
    const ScalarList& deltaCoeffs = mesh.deltaCoeffs();
    for (Label i = 0; i < patch.size; ++i) {
        coeffs.internal[i] = 1.0;
        coeffs.boundary[i] = gradient_[i] / deltaCoeffs[patch.start + i];
    }
}

void TotalPressureCondition::update(const PolyMesh& mesh, const Patch& patch, const ScalarList&,
                                    const BoundaryContext& context,
                                    BoundaryCoefficients<Scalar>& coeffs)
{
    resize(patch, coeffs);
    for (Label i = 0; i < patch.size; ++i) {
        const Label face = patch.start + i;
        Scalar p = p0_;
        const Scalar flux = context.faceFlux ? (*context.faceFlux)[face] : 0.0;
        if (flux < 0 && context.velocityBoundary && context.densityBoundary) {
            const Label b = face - mesh.nInternalFaces();
            p -= 0.5 * (*context.densityBoundary)[b] * (*context.velocityBoundary)[b].squaredNorm();
        }
        coeffs.internal[i] = 0.0;
        coeffs.boundary[i] = p;
    }
}

void SlipCondition::update(const PolyMesh& mesh, const Patch& patch, const VectorList& internal,
                           const BoundaryContext&, BoundaryCoefficients<Vec3>& coeffs)
{
    // U_b = (I − n n) U_P: the diagonal of the projection is implicit, the rest explicit.
    resize(patch, coeffs);
    for (Label i = 0; i < patch.size; ++i) {
        const Label face = patch.start + i;
        const Vec3 n = mesh.faceAreas()[face] / mesh.faceAreaMagnitudes()[face];
        const Vec3& uP = internal[mesh.owner()[face]];
        const Vec3 value = uP - n.dot(uP) * n;
        const Vec3 a = Vec3::Ones() - n.cwiseProduct(n);
        coeffs.internal[i] = a;
        coeffs.boundary[i] = value - a.cwiseProduct(uP);
    }
}

void PressureInletOutletVelocityCondition::update(const PolyMesh& mesh, const Patch& patch,
                                                  const VectorList& internal,
                                                  const BoundaryContext& context,
                                                  BoundaryCoefficients<Vec3>& coeffs)
{
    resize(patch, coeffs);
    for (Label i = 0; i < patch.size; ++i) {
        const Label face = patch.start + i;
        const Scalar flux = context.faceFlux ? (*context.faceFlux)[face] : 0.0;
        if (flux >= 0) {
            coeffs.internal[i] = Vec3::Ones();
            coeffs.boundary[i] = Vec3::Zero();
            continue;
        }
        // Inflow: U_b = (n n) U_P, tangential components held at zero.
        const Vec3 n = mesh.faceAreas()[face] / mesh.faceAreaMagnitudes()[face];
        const Vec3& uP = internal[mesh.owner()[face]];
        const Vec3 value = n.dot(uP) * n;
        const Vec3 a = n.cwiseProduct(n);
        coeffs.internal[i] = a;
        coeffs.boundary[i] = value - a.cwiseProduct(uP);
    }
}

void MovingWallVelocityCondition::update(const PolyMesh& mesh, const Patch& patch,
                                         const VectorList&, const BoundaryContext& context,
                                         BoundaryCoefficients<Vec3>& coeffs)
{
    resize(patch, coeffs);
    wallVelocity_.resize(patch.size, Vec3::Zero());
    for (Label i = 0; i < patch.size; ++i) {
        Vec3 u = wallVelocity_[i];
        if (context.meshFlux) {
            const Label f = patch.start + i;
            const Vec3& S = mesh.faceAreas()[f];
            const Scalar magS = mesh.faceAreaMagnitudes()[f];
            if (magS > 0) {
                const Vec3 n = S / magS;
                u += n * ((*context.meshFlux)[f] / magS - n.dot(u));
            }
        }
        coeffs.internal[i] = Vec3::Zero();
        coeffs.boundary[i] = u;
    }
}

}  // namespace keelson
