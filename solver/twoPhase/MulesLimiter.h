#pragma once
// Flux-corrected transport limiter for the explicit α equation (Zalesak 1979, the idea
// behind OpenFOAM's MULES). A bounded low-order (upwind) flux is corrected by a limited
// fraction λ_f ∈ [0, 1] of the antidiffusive flux A_f = F_high − F_low, with λ chosen so
// that no cell leaves the range spanned by itself and its neighbours (and [ψ_min, ψ_max])
// at the end of the step.

#include "solver/mesh/PolyMesh.h"

namespace keelson {

struct MulesBounds {
    Scalar min = 0.0;
    Scalar max = 1.0;
};

// Returns λ per face. `psiOld` is the field at the start of the step, `lowFlux` and
// `antidiffusiveFlux` are face fluxes of ψ [ψ·m³/s] (boundary faces included),
// `iterations` refines λ as OpenFOAM's nLimiterIter does. On a moving mesh the update is
// ψ = (ψ⁰ V⁰ − Δt Σ F) / V with V⁰ = *oldVolumes and V the mesh's current volumes.
ScalarList mulesLimiter(const PolyMesh& mesh, const ScalarList& psiOld, const ScalarList& lowFlux,
                        const ScalarList& antidiffusiveFlux, Scalar deltaT, MulesBounds bounds,
                        int iterations, const ScalarList* oldVolumes = nullptr);

}  // namespace keelson
