#include "solver/twoPhase/AlphaTransport.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "solver/core/ParallelLoops.h"
#include "solver/finiteVolume/ConvectedFaceValue.h"
#include "solver/finiteVolume/Gradient.h"
#include "solver/finiteVolume/ImplicitOperators.h"
#include "solver/mesh/CellFaceGather.h"
#include "solver/twoPhase/MulesLimiter.h"

namespace keelson {

ScalarList interfaceNormalFlux(const VolScalarField& alpha)
{
    return interfaceNormalFlux(alpha, gradient(alpha));
}

ScalarList interfaceNormalFlux(const VolScalarField& alpha, const VectorList& gradAlpha)
{
    const PolyMesh& mesh = alpha.mesh();
    const auto& S = mesh.faceAreas();
    const auto& magS = mesh.faceAreaMagnitudes();
    const auto& own = mesh.owner();
    const Label nInternal = mesh.nInternalFaces();
    // δ_N keeps n̂ finite where α is uniform; scaled with the mean cell size as is usual.
    const Scalar meanVolume = mesh.totalVolume() / mesh.nCells();
    const Scalar deltaN = 1e-8 / std::cbrt(meanVolume);
    ScalarList nHatFlux(mesh.nFacesWithValues());
    const auto setFlux = [&](Label f, const Vec3& faceGradient) {
        nHatFlux[f] = faceGradient.dot(S[f]) / (faceGradient.norm() + deltaN);
    };
    // ∇α on a face is formed where it is used, not kept in a list of face vectors.
    parallelFor(nInternal, [&](Label f) { setFlux(f, linearFaceValue(mesh, gradAlpha, f)); });
    // On a boundary face ∇α keeps the cell's tangential part but takes the normal part the
    // condition gives (as a Gauss gradient's boundary value does in interFoam): zero on a
    // zeroGradient wall, where the interface then meets the wall at 90° and n̂ has no flux.
    // With the cell's normal part instead, n̂ crossed the bed of the Martin & Moyce dam
    // break and the curvature in the bed row at the tip held the front 2 cells behind
    // interFoam's (a/dx = 40).
    const auto& deltaCoeffs = mesh.deltaCoeffs();
    for (const Patch& patch : mesh.patches()) {
        if (mesh.holdsNoValues(patch)) continue;
        const bool empty = patch.type == PatchType::Empty;
        parallelFor(patch.size, [&](Label i) {
            const Label f = patch.start + i;
            if (empty) {
                setFlux(f, Vec3::Zero());
                return;
            }
            Vec3 faceGradient = gradAlpha[own[f]];
            const Vec3 n = S[f] / magS[f];
            const Scalar snGrad = deltaCoeffs[f] * (alpha.boundaryValue(f) - alpha[own[f]]);
            faceGradient += n * (snGrad - n.dot(faceGradient));
            setFlux(f, faceGradient);
        });
    }
    return nHatFlux;
}

namespace {

void updateBoundary(VolScalarField& alpha, const ScalarList& phi)
{
    BoundaryContext context;
    context.faceFlux = &phi;
    alpha.correctBoundaryConditions(context);
}

// The implicit upwind solution of the α equation over dt (an M-matrix, so bounded for any
// step) and its face flux, which is the low-order flux of the corrections.
ScalarList implicitUpwindPredictor(VolScalarField& alpha, const ScalarList& alphaStart,
                                   const ScalarList& phi, Scalar dt, const AlphaSettings& settings,
                                   const ScalarList* oldVolumes, LinearSolverWorkspace* workspace)
{
    const PolyMesh& mesh = alpha.mesh();
    updateBoundary(alpha, phi);
    const ScalarList ones(mesh.nCells(), 1.0);
    FvScalarMatrix eqn = ddtEuler(alpha, alphaStart, ones, ones, dt, oldVolumes);
    addConvection(eqn, phi, ConvectionScheme::Upwind);
    eqn.solve(settings.predictorSolver, workspace);
    updateBoundary(alpha, phi);
    const auto& own = mesh.owner();
    const auto& nei = mesh.neighbour();
    const auto& a = alpha.internal();
    ScalarList flux(mesh.nFacesWithValues(), 0.0);
    const Label nInternal = mesh.nInternalFaces(), nFaces = mesh.nFacesWithValues();
    parallelForFaces(nInternal, nFaces, [&](Label f) {
        flux[f] = f < nInternal ? phi[f] * (phi[f] >= 0 ? a[own[f]] : a[nei[f]])
                                : phi[f] * alpha.boundaryValue(f);
    });
    return flux;
}

// The high-order face flux of α at its present value: the TVD-interpolated convective flux
// plus the compression flux φ_r α_f (1 − α_f) with linear α_f inside; boundary faces carry
// the boundary value and no compression.
ScalarList highOrderFlux(const VolScalarField& alpha, const ScalarList& phi,
                         const AlphaSettings& settings)
{
    const PolyMesh& mesh = alpha.mesh();
    const Label nInternal = mesh.nInternalFaces();
    const Label nFaces = mesh.nFacesWithValues();
    const auto& magS = mesh.faceAreaMagnitudes();
    const VectorList grad = gradient(alpha);
    const ScalarList nHatFlux = interfaceNormalFlux(alpha, grad);

    const Scalar maxPhic = parallelReduce(
        nFaces, Scalar(0), [&](Label f) { return magS[f] > 0 ? std::abs(phi[f]) / magS[f] : 0.0; },
        [](Scalar a, Scalar b) { return std::max(a, b); });
    ScalarList high(nFaces, 0.0);
    parallelForFaces(nInternal, nFaces, [&](Label f) {
        if (f >= nInternal) {
            high[f] = phi[f] * alpha.boundaryValue(f);
            return;
        }
        const Scalar phic = std::min(settings.cAlpha * std::abs(phi[f]) / magS[f], maxPhic);
        const Scalar phir = phic * nHatFlux[f];
        const Scalar alphaLinear = linearFaceValue(mesh, alpha.internal(), f);
        high[f] = phi[f] * convectedFaceValue(alpha, phi, settings.scheme, grad, f) +
                  phir * alphaLinear * (1.0 - alphaLinear);
    });
    return high;
}

// α = (α⁰ V⁰ − Δt Σ ±F) / V (V⁰ = V on a static mesh).
void applyFlux(VolScalarField& alpha, const ScalarList& start, const ScalarList& flux, Scalar dt,
               const ScalarList* oldVolumes)
{
    const PolyMesh& mesh = alpha.mesh();
    const ScalarList divFlux = divergence(mesh, flux);
    const auto& V = mesh.cellVolumes();
    auto& x = alpha.internal();
    const Label nCells = mesh.nCells();
    parallelFor(nCells, [&](Label c) {
        const Scalar volumeRatio = oldVolumes ? (*oldVolumes)[c] / V[c] : 1.0;
        x[c] = start[c] * volumeRatio - dt * divFlux[c];
    });
}

// Explicit MULES over dt from alphaStart; returns the limited flux of α. Every corrector
// limits the high-order flux of the latest α against the upwind flux of alphaStart and
// restarts from alphaStart.
ScalarList explicitMulesStep(VolScalarField& alpha, const ScalarList& alphaStart,
                             const ScalarList& phi, Scalar dt, const AlphaSettings& settings,
                             const ScalarList* oldVolumes)
{
    const PolyMesh& mesh = alpha.mesh();
    const Label nInternal = mesh.nInternalFaces();
    const Label nFaces = mesh.nFacesWithValues();
    const auto& own = mesh.owner();
    const auto& nei = mesh.neighbour();

    ScalarList alphaFlux(nFaces, 0.0);
    for (int corr = 0; corr < settings.nAlphaCorr; ++corr) {
        updateBoundary(alpha, phi);
        const ScalarList high = highOrderFlux(alpha, phi, settings);
        ScalarList lowFlux(nFaces), antidiffusive(nFaces, 0.0);
        // The bounded low-order flux is upwind from the start of the step, so that the
        // low-order update is monotone whatever α the high-order flux was evaluated at.
        parallelFor(nInternal, [&](Label f) {
            lowFlux[f] = phi[f] * (phi[f] >= 0 ? alphaStart[own[f]] : alphaStart[nei[f]]);
            antidiffusive[f] = high[f] - lowFlux[f];
        });
        for (std::size_t pi = 0; pi < mesh.patches().size(); ++pi) {
            const Patch& patch = mesh.patches()[pi];
            if (mesh.holdsNoValues(patch)) continue;
            const auto& coeffs = alpha.coefficients(static_cast<Label>(pi));
            // An empty condition keeps no coefficients: its faces mirror the cell.
            const BoundaryCondition<Scalar>* condition = alpha.condition(static_cast<Label>(pi));
            const bool empty = condition != nullptr && condition->isEmpty();
            parallelFor(patch.size, [&](Label i) {
                const Label f = patch.start + i;
                const Scalar alphaBoundaryStart =
                    empty ? alphaStart[own[f]]
                          : coeffs.internal[i] * alphaStart[own[f]] + coeffs.boundary[i];
                lowFlux[f] = phi[f] * alphaBoundaryStart;
                antidiffusive[f] = high[f] - lowFlux[f];
            });
        }
        const ScalarList lambda =
            mulesLimiter(mesh, alphaStart, lowFlux, antidiffusive, dt, MulesBounds{0.0, 1.0},
                         settings.nLimiterIter, oldVolumes);
        parallelForFaces(mesh.nInternalFaces(), nFaces, [&](Label f) {
            alphaFlux[f] = lowFlux[f] + lambda[f] * antidiffusive[f];
        });
        applyFlux(alpha, alphaStart, alphaFlux, dt, oldVolumes);
    }
    updateBoundary(alpha, phi);
    return alphaFlux;
}

// Semi-implicit MULES over dt from alphaStart, the algorithm of interFoam's MULESCorr: the
// implicit upwind predictor, then nAlphaCorr corrections of the flux accumulated so far
// towards the high-order flux of the latest α. Each correction is limited about the α it
// corrects (bounds from that α and its neighbours), so every iterate stays bounded; the
// corrections after the first are under-relaxed by one half, in α and in the flux alike.
// Restarting every correction from the predictor at full weight is a different iteration:
// on the Martin & Moyce dam break at maxCo = 1 its surge front ran 2.3 cells ahead of
// interFoam's at T = 3 (a/dx = 20); with this one, and the wall treatment of
// interfaceNormalFlux, the fronts agree to 0.006 cells when both take the same steps.
// Returns the accumulated flux of α, consistent with the final α.
ScalarList semiImplicitMulesStep(VolScalarField& alpha, const ScalarList& alphaStart,
                                 const ScalarList& phi, Scalar dt, const AlphaSettings& settings,
                                 const ScalarList* oldVolumes, LinearSolverWorkspace* workspace)
{
    const PolyMesh& mesh = alpha.mesh();
    const Label nFaces = mesh.nFacesWithValues();
    ScalarList alphaFlux =
        implicitUpwindPredictor(alpha, alphaStart, phi, dt, settings, oldVolumes, workspace);
    const ScalarList noFlux(nFaces, 0.0);
    for (int corr = 0; corr < settings.nAlphaCorr; ++corr) {
        updateBoundary(alpha, phi);
        ScalarList correction = highOrderFlux(alpha, phi, settings);
        parallelForFaces(mesh.nInternalFaces(), nFaces,
                         [&](Label f) { correction[f] -= alphaFlux[f]; });
        const ScalarList current = alpha.internal();
        // The present α already holds the present volumes: no volume ratio.
        const ScalarList lambda = mulesLimiter(mesh, current, noFlux, correction, dt,
                                               MulesBounds{0.0, 1.0}, settings.nLimiterIter);
        const Scalar weight = corr == 0 ? 1.0 : 0.5;
        parallelForFaces(mesh.nInternalFaces(), nFaces,
                         [&](Label f) { correction[f] *= weight * lambda[f]; });
        applyFlux(alpha, current, correction, dt, nullptr);
        parallelForFaces(mesh.nInternalFaces(), nFaces,
                         [&](Label f) { alphaFlux[f] += correction[f]; });
    }
    updateBoundary(alpha, phi);
    return alphaFlux;
}

// One MULES step of length dt from alphaStart; returns the flux of α over the step.
ScalarList mulesStep(VolScalarField& alpha, const ScalarList& alphaStart, const ScalarList& phi,
                     Scalar dt, const AlphaSettings& settings, const ScalarList* oldVolumes,
                     LinearSolverWorkspace* workspace)
{
    return settings.semiImplicit
               ? semiImplicitMulesStep(alpha, alphaStart, phi, dt, settings, oldVolumes, workspace)
               : explicitMulesStep(alpha, alphaStart, phi, dt, settings, oldVolumes);
}

}  // namespace

ScalarList advanceAlpha(VolScalarField& alpha, const ScalarList& alphaOld, const ScalarList& phi,
                        Scalar deltaT, const AlphaSettings& settings, const ScalarList* oldVolumes,
                        LinearSolverWorkspace* workspace)
{
    const int nSub = std::max(settings.nAlphaSubCycles, 1);
    if (nSub == 1) return mulesStep(alpha, alphaOld, phi, deltaT, settings, oldVolumes, workspace);
    if (oldVolumes) {
        throw std::invalid_argument(
            "alpha transport: nAlphaSubCycles > 1 is not available on a moving mesh; use 1 "
            "(with semiImplicit MULES for large Courant numbers)");
    }
    const Scalar dt = deltaT / nSub;
    ScalarList total(alpha.mesh().nFacesWithValues(), 0.0);
    ScalarList start = alphaOld;
    for (int s = 0; s < nSub; ++s) {
        const ScalarList flux = mulesStep(alpha, start, phi, dt, settings, nullptr, workspace);
        const auto n = static_cast<Label>(total.size());
        parallelForFaces(alpha.mesh().nInternalFaces(), n,
                         [&](Label f) { total[f] += flux[f] / nSub; });
        start = alpha.internal();
    }
    return total;
}

}  // namespace keelson
