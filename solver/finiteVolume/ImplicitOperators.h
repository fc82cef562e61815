#pragma once
// Implicit finite-volume operators: each returns the matrix of one term, to be added
// into an equation. Conventions: the matrix represents the left-hand side, terms move
// to the right-hand side through `source`.

#include <type_traits>

#include "solver/finiteVolume/FaceInterpolation.h"
#include "solver/finiteVolume/FvMatrix.h"
#include "solver/finiteVolume/Gradient.h"
#include "solver/finiteVolume/LaplacianCorrection.h"

namespace keelson {

// ∂(ρφ)/∂t, Euler implicit: (ρ φ V − ρ⁰ φ⁰ V⁰) / Δt. ρ per cell (pass ones for φ alone).
// On a moving mesh `oldVolumes` holds V⁰ (the mesh's volumes are V); without it V⁰ = V.
template <class T>
FvMatrix<T> ddtEuler(VolField<T>& field, const std::vector<T>& oldValues, const ScalarList& rho,
                     const ScalarList& rhoOld, Scalar deltaT,
                     const ScalarList* oldVolumes = nullptr);

// ∂(ρφ)/∂t, second-order backward: (1.5 ρφ − 2 ρ⁰φ⁰ + 0.5 ρ⁰⁰φ⁰⁰) V / Δt for constant Δt
// (the coefficients for a changing Δt are used when deltaT != deltaT0). On a moving mesh
// each level carries its own volume: V, V⁰ = *oldVolumes, V⁰⁰ = *oldOldVolumes.
template <class T>
FvMatrix<T> ddtBackward(VolField<T>& field, const std::vector<T>& old, const std::vector<T>& oldOld,
                        const ScalarList& rho, const ScalarList& rhoOld,
                        const ScalarList& rhoOldOld, Scalar deltaT, Scalar deltaT0,
                        const ScalarList* oldVolumes = nullptr,
                        const ScalarList* oldOldVolumes = nullptr);

// The same two written into `eqn`, a matrix of the field kept from step to step, which
// they make the time derivative alone (every other coefficient zeroed, on all threads):
// an equation assembled every step needs no new matrix, whose lists one thread zeroes
// (5 MB for a vector on a 2D mesh of 36,288 cells).
template <class T>
void setDdtEuler(FvMatrix<T>& eqn, const std::vector<T>& oldValues, const ScalarList& rho,
                 const ScalarList& rhoOld, Scalar deltaT, const ScalarList* oldVolumes = nullptr);
template <class T>
void setDdtBackward(FvMatrix<T>& eqn, const std::vector<T>& old, const std::vector<T>& oldOld,
                    const ScalarList& rho, const ScalarList& rhoOld, const ScalarList& rhoOldOld,
                    Scalar deltaT, Scalar deltaT0, const ScalarList* oldVolumes = nullptr,
                    const ScalarList* oldOldVolumes = nullptr);

// Coefficients of the variable-step backward difference dψ/dt ≈ (c ψ − c0 ψ⁰ + c00 ψ⁰⁰)/Δt.
struct BackwardCoefficients {
    Scalar c, c0, c00;
};
BackwardCoefficients backwardCoefficients(Scalar deltaT, Scalar deltaT0);

// ∇·(F φ) with F the face (mass or volume) flux: implicit upwind, and the difference
// to the chosen higher-order scheme as an explicit deferred correction.
template <class T>
FvMatrix<T> convection(VolField<T>& field, const ScalarList& flux, ConvectionScheme scheme,
                       GradientScheme gradientScheme = GradientScheme::GaussLinear);

// The convection terms added into an equation of the same field `eqn` already holds (its
// time derivative, say), without a matrix of their own: a vector matrix on a 2D mesh is
// 5 MB to zero and then to add.
template <class T>
void addConvection(FvMatrix<T>& eqn, const ScalarList& flux, ConvectionScheme scheme,
                   GradientScheme gradientScheme = GradientScheme::GaussLinear);

// The cell gradient of a field of T: a vector for a scalar, (∇U)_ij = ∂U_j/∂x_i for a vector.
template <class T>
using CellGradient = std::conditional_t<std::is_same_v<T, Scalar>, Vec3, Tensor3>;

// The same with the cell gradient of the field's present values already at hand, for an
// equation that needs it for another term too (the momentum equation's viscous stress):
// a vector's gradient is the costliest part of the convection term. Upwind and linear do
// not read it (it may be empty for them).
template <class T>
void addConvection(FvMatrix<T>& eqn, const ScalarList& flux, ConvectionScheme scheme,
                   const std::vector<CellGradient<T>>& fieldGradient);

// −∇·(Γ ∇φ) with Γ given on faces. The orthogonal (two-point) part is implicit; the
// non-orthogonal and skewness parts are explicit (laplacianCorrectionFlux,
// LaplacianCorrection.h). `nonOrthogonalCorrection` true is the SkewCorrected scheme,
// false Uncorrected.
template <class T>
FvMatrix<T> negativeLaplacian(VolField<T>& field, const ScalarList& gammaFace,
                              LaplacianCorrectionScheme correction);
template <class T>
FvMatrix<T> negativeLaplacian(VolField<T>& field, const ScalarList& gammaFace,
                              bool nonOrthogonalCorrection);
// The Laplacian terms added into an equation of the same field (as addConvection).
template <class T>
void addNegativeLaplacian(FvMatrix<T>& eqn, const ScalarList& gammaFace,
                          LaplacianCorrectionScheme correction);
template <class T>
void addNegativeLaplacian(FvMatrix<T>& eqn, const ScalarList& gammaFace,
                          bool nonOrthogonalCorrection);

// Face flux of Γ∇φ·S for the current field (the flux of the Laplacian that
// negativeLaplacian discretises, with the same correction), e.g. the pressure flux after
// a pressure solve.
ScalarList laplacianFlux(const VolScalarField& field, const ScalarList& gammaFace,
                         LaplacianCorrectionScheme correction);
ScalarList laplacianFlux(const VolScalarField& field, const ScalarList& gammaFace,
                         bool nonOrthogonalCorrection);
// The same into a list the caller keeps (FaceInterpolation.h says why); not gammaFace.
void laplacianFlux(const VolScalarField& field, const ScalarList& gammaFace,
                   LaplacianCorrectionScheme correction, ScalarList& flux);
void laplacianFlux(const VolScalarField& field, const ScalarList& gammaFace,
                   bool nonOrthogonalCorrection, ScalarList& flux);

}  // namespace keelson
