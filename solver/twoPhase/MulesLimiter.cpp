#include "solver/twoPhase/MulesLimiter.h"

#include <algorithm>
#include <cmath>

#include "solver/mesh/CellFaceGather.h"

namespace keelson {

namespace {

// The antidiffusive flux a (or its limited part) that enters and leaves cell c through its
// faces: a > 0 carries ψ out of the owner and into the neighbour.
void inAndOut(const CellFaceAddressing& cellFaces, Label c, const ScalarList& antidiffusive,
              const ScalarList* lambda, Scalar& in, Scalar& out)
{
    in = 0.0;
    out = 0.0;
    // `outward` is the flux out of c: a through its owned faces, -a through the others.
    const auto add = [&](Scalar outward) {
        if (outward > 0) {
            out += outward;
        } else {
            in -= outward;
        }
    };
    const auto flux = [&](Label f) {
        return lambda ? (*lambda)[f] * antidiffusive[f] : antidiffusive[f];
    };
    forEachCellFace(
        cellFaces, c, [&](Label f) { add(flux(f)); }, [&](Label f) { add(-flux(f)); });
}

}  // namespace

ScalarList mulesLimiter(const PolyMesh& mesh, const ScalarList& psiOld, const ScalarList& lowFlux,
                        const ScalarList& antidiffusiveFlux, Scalar deltaT, MulesBounds bounds,
                        int iterations, const ScalarList* oldVolumes)
{
    const Label nC = mesh.nCells();
    const Label nFaces = mesh.nFacesWithValues();
    const Label nInternal = mesh.nInternalFaces();
    const auto& own = mesh.owner();
    const auto& nei = mesh.neighbour();
    const auto& V = mesh.cellVolumes();
    const CellFaceAddressing& cellFaces = mesh.cellFaceAddressing();

    // The low-order solution, each cell gathering its faces' fluxes in face order.
    ScalarList psiLow(nC);
    ScalarList qPlus(nC), qMinus(nC), sumIn(nC), sumOut(nC);
    parallelPhases(nC, [&](auto&& phase) {
        phase(nC, [&](Label first, Label last) {
            for (Label c = first; c < last; ++c) {
                Scalar low = oldVolumes ? psiOld[c] * ((*oldVolumes)[c] / V[c]) : psiOld[c];
                forEachCellFace(
                    cellFaces, c, [&](Label f) { low -= deltaT * lowFlux[f] / V[c]; },
                    [&](Label f) { low += deltaT * lowFlux[f] / V[c]; });
                psiLow[c] = low;
            }
        });
        // The local extrema of old and low-order values over each cell and its face
        // neighbours, then the allowed increase Q⁺ and decrease Q⁻ of the amount of ψ in
        // each cell over the step.
        phase(nC, [&](Label first, Label last) {
            for (Label c = first; c < last; ++c) {
                Scalar mx = std::max(psiOld[c], psiLow[c]);
                Scalar mn = std::min(psiOld[c], psiLow[c]);
                const auto neighbourValues = [&](Label other) {
                    mx = std::max({mx, psiOld[other], psiLow[other]});
                    mn = std::min({mn, psiOld[other], psiLow[other]});
                };
                forEachCellFace(
                    cellFaces, c,
                    [&](Label f) {
                        if (f < nInternal) neighbourValues(nei[f]);
                    },
                    [&](Label f) { neighbourValues(own[f]); });
                const Scalar psiMax = std::min(mx, bounds.max);
                const Scalar psiMin = std::max(mn, bounds.min);
                qPlus[c] = std::max(psiMax - psiLow[c], 0.0) * V[c] / deltaT;
                qMinus[c] = std::max(psiLow[c] - psiMin, 0.0) * V[c] / deltaT;
                inAndOut(cellFaces, c, antidiffusiveFlux, nullptr, sumIn[c], sumOut[c]);
            }
        });
    });

    // Iteration k credits each cell with the antidiffusive flux that already leaves
    // (enters) it at the limited values of iteration k − 1; starting from λ = 0 the
    // sequence increases and every iterate is bounded (Zalesak's limiter is the first).
    ScalarList lambda(nFaces, 0.0);
    ScalarList lambdaPlus(nC), lambdaMinus(nC);
    constexpr Scalar tiny = 1e-300;
    const int nIterations = std::max(iterations, 1);
    parallelPhases(nC, [&](auto&& phase) {
        for (int iteration = 0; iteration < nIterations; ++iteration) {
            phase(nC, [&](Label first, Label last) {
                for (Label c = first; c < last; ++c) {
                    Scalar limitedIn, limitedOut;
                    inAndOut(cellFaces, c, antidiffusiveFlux, &lambda, limitedIn, limitedOut);
                    lambdaPlus[c] =
                        std::clamp((qPlus[c] + limitedOut) / (sumIn[c] + tiny), 0.0, 1.0);
                    lambdaMinus[c] =
                        std::clamp((qMinus[c] + limitedIn) / (sumOut[c] + tiny), 0.0, 1.0);
                }
            });
            // Faces of empty patches keep λ = 0.
            phase(nInternal, [&](Label first, Label last) {
                for (Label f = first; f < last; ++f) {
                    const Label P = own[f], N = nei[f];
                    lambda[f] = antidiffusiveFlux[f] > 0 ? std::min(lambdaMinus[P], lambdaPlus[N])
                                                         : std::min(lambdaPlus[P], lambdaMinus[N]);
                }
            });
            phase(nC, [&](Label first, Label last) {
                for (Label c = first; c < last; ++c) {
                    for (Label k = cellFaces.start[c]; k < cellFaces.start[c + 1]; ++k) {
                        const Label f = cellFaces.entries[k];
                        if (f < nInternal) continue;
                        lambda[f] = antidiffusiveFlux[f] > 0 ? lambdaMinus[c] : lambdaPlus[c];
                    }
                }
            });
        }
    });
    return lambda;
}

}  // namespace keelson
