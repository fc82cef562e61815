#include "solver/twoPhase/AlphaTransport.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "solver/finiteVolume/Gradient.h"
#include "solver/finiteVolume/ImplicitOperators.h"
#include "solver/mesh/CellFaceGather.h"
#include "solver/twoPhase/MulesLimiter.h"

namespace keelson {

ScalarList interfaceNormalFlux(const VolScalarField& alpha)
{
    const PolyMesh& mesh = alpha.mesh();
    const VectorList gradAlpha = gradient(alpha);
    const VectorList gradAlphaFaces = interpolateCells(mesh, gradAlpha);
    // δ_N keeps n̂ finite where α is uniform; scaled with the mean cell size as is usual.
    const Scalar meanVolume = mesh.totalVolume() / mesh.nCells();
    const Scalar deltaN = 1e-8 / std::cbrt(meanVolume);
    ScalarList nHatFlux(mesh.nFaces(), 0.0);
    const auto& S = mesh.faceAreas();
    const Label nFaces = mesh.nFaces();
#pragma omp parallel for schedule(static) if (nFaces > kMinParallelLoop)
    for (Label f = 0; f < nFaces; ++f) {
        nHatFlux[f] = gradAlphaFaces[f].dot(S[f]) / (gradAlphaFaces[f].norm() + deltaN);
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
                                   const ScalarList* oldVolumes)
{
    const PolyMesh& mesh = alpha.mesh();
    updateBoundary(alpha, phi);
    const ScalarList ones(mesh.nCells(), 1.0);
    FvScalarMatrix eqn = ddtEuler(alpha, alphaStart, ones, ones, dt, oldVolumes);
    eqn += convection(alpha, phi, ConvectionScheme::Upwind);
    eqn.solve(settings.predictorSolver);
    updateBoundary(alpha, phi);
    const auto& own = mesh.owner();
    const auto& nei = mesh.neighbour();
    const auto& a = alpha.internal();
    ScalarList flux(mesh.nFaces(), 0.0);
    const Label nInternal = mesh.nInternalFaces(), nFaces = mesh.nFaces();
#pragma omp parallel for schedule(static) if (nFaces > kMinParallelLoop)
    for (Label f = 0; f < nFaces; ++f) {
        flux[f] = f < nInternal ? phi[f] * (phi[f] >= 0 ? a[own[f]] : a[nei[f]])
                                : phi[f] * alpha.boundaryValue(f);
    }
    return flux;
}

// One MULES step of length dt from alphaStart; returns the limited flux of α.
ScalarList mulesStep(VolScalarField& alpha, const ScalarList& alphaStart, const ScalarList& phi,
                     Scalar dt, const AlphaSettings& settings, const ScalarList* oldVolumes)
{
    const PolyMesh& mesh = alpha.mesh();
    const Label nInternal = mesh.nInternalFaces();
    const Label nFaces = mesh.nFaces();
    const bool parallel = nFaces > kMinParallelLoop;
    const auto& own = mesh.owner();
    const auto& nei = mesh.neighbour();
    const auto& magS = mesh.faceAreaMagnitudes();

    ScalarList alphaFlux(nFaces, 0.0);
    ScalarList implicitFlux;
    if (settings.semiImplicit) {
        implicitFlux = implicitUpwindPredictor(alpha, alphaStart, phi, dt, settings, oldVolumes);
    }
    for (int corr = 0; corr < settings.nAlphaCorr; ++corr) {
        updateBoundary(alpha, phi);
        const VectorList grad = gradient(alpha);
        const ScalarList alphaFaces = convectedFaceValues(alpha, phi, settings.scheme, grad);
        const ScalarList alphaLinear = interpolateLinear(alpha);
        const ScalarList nHatFlux = interfaceNormalFlux(alpha);

        Scalar maxPhic = 0;
#pragma omp parallel for schedule(static) reduction(max : maxPhic) if (parallel)
        for (Label f = 0; f < nFaces; ++f) {
            if (magS[f] > 0) maxPhic = std::max(maxPhic, std::abs(phi[f]) / magS[f]);
        }
        ScalarList lowFlux(nFaces), antidiffusive(nFaces, 0.0);
#pragma omp parallel for schedule(static) if (parallel)
        for (Label f = 0; f < nInternal; ++f) {
            const Scalar phic = std::min(settings.cAlpha * std::abs(phi[f]) / magS[f], maxPhic);
            const Scalar phir = phic * nHatFlux[f];
            const Scalar high = phi[f] * alphaFaces[f] +
                                phir * alphaLinear[f] * (1.0 - alphaLinear[f]);
            // The bounded low-order flux is upwind from the start of the step, so that the
            // low-order update is monotone whatever α the high-order flux was evaluated at.
            lowFlux[f] = phi[f] * (phi[f] >= 0 ? alphaStart[own[f]] : alphaStart[nei[f]]);
            antidiffusive[f] = high - lowFlux[f];
        }
        // Boundary faces carry the boundary value; compression acts only inside.
        for (std::size_t pi = 0; pi < mesh.patches().size(); ++pi) {
            const Patch& patch = mesh.patches()[pi];
            const auto& coeffs = alpha.coefficients(static_cast<Label>(pi));
#pragma omp parallel for schedule(static) if (patch.size > kMinParallelLoop)
            for (Label i = 0; i < patch.size; ++i) {
                const Label f = patch.start + i;
                const Scalar alphaBoundaryStart =
                    coeffs.internal[i] * alphaStart[own[f]] + coeffs.boundary[i];
                lowFlux[f] = phi[f] * alphaBoundaryStart;
                antidiffusive[f] = phi[f] * alpha.boundaryValue(f) - lowFlux[f];
            }
        }
        if (settings.semiImplicit) {
            // The low-order flux is the implicit predictor's; its update from alphaStart is
            // the (bounded) predictor itself.
#pragma omp parallel for schedule(static) if (parallel)
            for (Label f = 0; f < nFaces; ++f) {
                antidiffusive[f] += lowFlux[f] - implicitFlux[f];
                lowFlux[f] = implicitFlux[f];
            }
        }
        const ScalarList lambda = mulesLimiter(mesh, alphaStart, lowFlux, antidiffusive, dt,
                                               MulesBounds{0.0, 1.0}, settings.nLimiterIter, oldVolumes);
#pragma omp parallel for schedule(static) if (parallel)
        for (Label f = 0; f < nFaces; ++f) {
            alphaFlux[f] = lowFlux[f] + lambda[f] * antidiffusive[f];
        }
        // α = (α⁰ V⁰ − Δt Σ ±φ_α) / V, restarting from the start of the step each
        // correction.
        const ScalarList divFlux = divergence(mesh, alphaFlux);
        const auto& V = mesh.cellVolumes();
        auto& x = alpha.internal();
        const Label nCells = mesh.nCells();
#pragma omp parallel for schedule(static) if (nCells > kMinParallelLoop)
        for (Label c = 0; c < nCells; ++c) {
            const Scalar volumeRatio = oldVolumes ? (*oldVolumes)[c] / V[c] : 1.0;
            x[c] = alphaStart[c] * volumeRatio - dt * divFlux[c];
        }
    }
    updateBoundary(alpha, phi);
    return alphaFlux;
}

}  // namespace

ScalarList advanceAlpha(VolScalarField& alpha, const ScalarList& alphaOld, const ScalarList& phi,
                        Scalar deltaT, const AlphaSettings& settings,
                        const ScalarList* oldVolumes)
{
    const int nSub = std::max(settings.nAlphaSubCycles, 1);
    if (nSub == 1) return mulesStep(alpha, alphaOld, phi, deltaT, settings, oldVolumes);
    if (oldVolumes) {
        throw std::invalid_argument(
            "alpha transport: nAlphaSubCycles > 1 is not available on a moving mesh; use 1 "
            "(with semiImplicit MULES for large Courant numbers)");
    }
    const Scalar dt = deltaT / nSub;
    ScalarList total(alpha.mesh().nFaces(), 0.0);
    ScalarList start = alphaOld;
    for (int s = 0; s < nSub; ++s) {
        const ScalarList flux = mulesStep(alpha, start, phi, dt, settings, nullptr);
        const auto n = static_cast<Label>(total.size());
#pragma omp parallel for schedule(static) if (n > kMinParallelLoop)
        for (Label f = 0; f < n; ++f) total[f] += flux[f] / nSub;
        start = alpha.internal();
    }
    return total;
}

}  // namespace keelson
