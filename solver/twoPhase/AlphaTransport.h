#pragma once
// Explicit transport of the volume fraction α with interface compression, reference
// eq. (3):  ∂α/∂t + ∇·(α u) + ∇·(α (1 − α) u_r) = 0,
// with the compression velocity u_r = c_α |u| n̂ (n̂ the interface normal ∇α/|∇α|) taken
// on faces as the flux φ_r = min(c_α |φ|/|S|, max|φ|/|S|) n̂_f·S_f. The convective flux
// uses a TVD scheme (van Leer by default), the compression flux linear interpolation,
// and the MULES limiter keeps 0 ≤ α ≤ 1.

#include "solver/fields/VolField.h"
#include "solver/finiteVolume/FaceInterpolation.h"
#include "solver/linearSolvers/LinearSolver.h"

namespace keelson {

struct AlphaSettings {
    int nAlphaCorr = 2;        // flux re-evaluations per (sub-)step
    int nAlphaSubCycles = 1;   // sub-steps per time step
    Scalar cAlpha = 1.0;       // compression coefficient
    int nLimiterIter = 3;      // MULES limiter iterations
    // Semi-implicit MULES (interFoam's MULESCorr): an implicit upwind predictor (bounded at
    // any Courant number) followed by limited explicit high-order corrections of it, the
    // second and later ones under-relaxed by one half.
    bool semiImplicit = false;
    LinearSolverSettings predictorSolver{"symGaussSeidel", 1e-10, 0.0, 200, 0};
    ConvectionScheme scheme = ConvectionScheme::VanLeer;
};

// Advances α over Δt in place from `alphaOld` (cell values at the start of the step),
// with volumetric flux φ. Returns the face flux of α [m³/s] averaged over the step,
// from which the mass flux ρφ = φ_α (ρ₁ − ρ₂) + φ ρ₂ is formed.
// On a moving mesh φ is the flux relative to the moving faces (φ − φ_mesh) and
// `oldVolumes` the cell volumes at the start of the step, so that
// (α V − α⁰ V⁰)/Δt + Σ φ_α = 0; sub-cycling is then refused (the volumes in between are
// not known). A workspace (optional) keeps the predictor's matrix structure and row
// order from one step to the next.
ScalarList advanceAlpha(VolScalarField& alpha, const ScalarList& alphaOld, const ScalarList& phi,
                        Scalar deltaT, const AlphaSettings& settings,
                        const ScalarList* oldVolumes = nullptr,
                        LinearSolverWorkspace* workspace = nullptr);

// Interface normal on faces n̂_f·S_f (zero where ∇α vanishes). On boundary faces the normal
// component of ∇α is the one α's condition gives, so a zeroGradient wall sees no flux of n̂
// (the interface meets it at 90°, as ∂α/∂n = 0 says).
ScalarList interfaceNormalFlux(const VolScalarField& alpha);
// The same from the cell gradient of α already at hand (the Gauss gradient, as above).
ScalarList interfaceNormalFlux(const VolScalarField& alpha, const VectorList& gradAlpha);

}  // namespace keelson
