#include "solver/twoPhase/MulesLimiter.h"

#include <algorithm>
#include <cmath>

namespace keelson {

ScalarList mulesLimiter(const PolyMesh& mesh, const ScalarList& psiOld, const ScalarList& lowFlux,
                        const ScalarList& antidiffusiveFlux, Scalar deltaT, MulesBounds bounds,
                        int iterations, const ScalarList* oldVolumes)
{
    const Label nC = mesh.nCells();
    const Label nInternal = mesh.nInternalFaces();
    const auto& own = mesh.owner();
    const auto& nei = mesh.neighbour();
    const auto& V = mesh.cellVolumes();
    const std::vector<char> emptyFace = [&] {
        std::vector<char> m(mesh.nFaces(), 0);
        for (const Patch& p : mesh.patches()) {
            if (p.type == PatchType::Empty) std::fill(m.begin() + p.start, m.begin() + p.start + p.size, 1);
        }
        return m;
    }();

    // The low-order solution, and the local extrema of old and low-order values.
    ScalarList psiLow(psiOld);
    if (oldVolumes) {
        for (Label c = 0; c < nC; ++c) psiLow[c] *= (*oldVolumes)[c] / V[c];
    }
    for (Label f = 0; f < nInternal; ++f) {
        psiLow[own[f]] -= deltaT * lowFlux[f] / V[own[f]];
        psiLow[nei[f]] += deltaT * lowFlux[f] / V[nei[f]];
    }
    for (Label f = nInternal; f < mesh.nFaces(); ++f) {
        if (!emptyFace[f]) psiLow[own[f]] -= deltaT * lowFlux[f] / V[own[f]];
    }
    ScalarList psiMax(nC), psiMin(nC);
    for (Label c = 0; c < nC; ++c) {
        psiMax[c] = std::max(psiOld[c], psiLow[c]);
        psiMin[c] = std::min(psiOld[c], psiLow[c]);
    }
    for (Label f = 0; f < nInternal; ++f) {
        const Label P = own[f], N = nei[f];
        psiMax[P] = std::max({psiMax[P], psiOld[N], psiLow[N]});
        psiMin[P] = std::min({psiMin[P], psiOld[N], psiLow[N]});
        psiMax[N] = std::max({psiMax[N], psiOld[P], psiLow[P]});
        psiMin[N] = std::min({psiMin[N], psiOld[P], psiLow[P]});
    }
    // Allowed increase Q⁺ and decrease Q⁻ of the amount of ψ in each cell over the step.
    ScalarList qPlus(nC), qMinus(nC), sumIn(nC, 0.0), sumOut(nC, 0.0);
    for (Label c = 0; c < nC; ++c) {
        psiMax[c] = std::min(psiMax[c], bounds.max);
        psiMin[c] = std::max(psiMin[c], bounds.min);
        qPlus[c] = std::max(psiMax[c] - psiLow[c], 0.0) * V[c] / deltaT;
        qMinus[c] = std::max(psiLow[c] - psiMin[c], 0.0) * V[c] / deltaT;
    }
    // A_f > 0 carries ψ out of the owner and into the neighbour.
    for (Label f = 0; f < mesh.nFaces(); ++f) {
        if (emptyFace[f]) continue;
        const Scalar A = antidiffusiveFlux[f];
        if (A > 0) {
            sumOut[own[f]] += A;
            if (f < nInternal) sumIn[nei[f]] += A;
        } else {
            sumIn[own[f]] -= A;
            if (f < nInternal) sumOut[nei[f]] -= A;
        }
    }

    // Iteration k credits each cell with the antidiffusive flux that already leaves
    // (enters) it at the limited values of iteration k − 1; starting from λ = 0 the
    // sequence increases and every iterate is bounded (Zalesak's limiter is the first).
    ScalarList lambda(mesh.nFaces(), 0.0);
    ScalarList lambdaPlus(nC), lambdaMinus(nC), limitedIn(nC), limitedOut(nC);
    constexpr Scalar tiny = 1e-300;
    for (int iteration = 0; iteration < std::max(iterations, 1); ++iteration) {
        std::fill(limitedIn.begin(), limitedIn.end(), 0.0);
        std::fill(limitedOut.begin(), limitedOut.end(), 0.0);
        for (Label f = 0; f < mesh.nFaces(); ++f) {
            if (emptyFace[f]) continue;
            const Scalar lA = lambda[f] * antidiffusiveFlux[f];
            if (lA > 0) {
                limitedOut[own[f]] += lA;
                if (f < nInternal) limitedIn[nei[f]] += lA;
            } else {
                limitedIn[own[f]] -= lA;
                if (f < nInternal) limitedOut[nei[f]] -= lA;
            }
        }
        for (Label c = 0; c < nC; ++c) {
            lambdaPlus[c] = std::clamp((qPlus[c] + limitedOut[c]) / (sumIn[c] + tiny), 0.0, 1.0);
            lambdaMinus[c] = std::clamp((qMinus[c] + limitedIn[c]) / (sumOut[c] + tiny), 0.0, 1.0);
        }
        for (Label f = 0; f < nInternal; ++f) {
            lambda[f] = antidiffusiveFlux[f] > 0 ? std::min(lambdaMinus[own[f]], lambdaPlus[nei[f]])
                                                 : std::min(lambdaPlus[own[f]], lambdaMinus[nei[f]]);
        }
        for (Label f = nInternal; f < mesh.nFaces(); ++f) {
            if (emptyFace[f]) continue;
            lambda[f] = antidiffusiveFlux[f] > 0 ? lambdaMinus[own[f]] : lambdaPlus[own[f]];
        }
    }
    return lambda;
}

}  // namespace keelson
