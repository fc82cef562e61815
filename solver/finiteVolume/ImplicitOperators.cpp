#include "solver/finiteVolume/ImplicitOperators.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "solver/finiteVolume/ConvectedFaceValue.h"
#include "solver/mesh/CellFaceGather.h"

namespace keelson {

namespace {

// diag and source of the Euler time derivative written into m (nothing else touched).
template <class T>
void fillDdtEuler(FvMatrix<T>& m, const std::vector<T>& oldValues, const ScalarList& rho,
                  const ScalarList& rhoOld, Scalar deltaT, const ScalarList* oldVolumes)
{
    const auto& V = m.mesh().cellVolumes();
    const auto& V0 = oldVolumes ? *oldVolumes : V;
    const Scalar rDeltaT = 1.0 / deltaT;
    parallelFor(m.mesh().nCells(), [&](Label c) {
        m.diag()[c] = rho[c] * V[c] * rDeltaT;
        m.source()[c] = rhoOld[c] * V0[c] * rDeltaT * oldValues[c];
    });
}

// The same for the backward derivative.
template <class T>
void fillDdtBackward(FvMatrix<T>& m, const std::vector<T>& old, const std::vector<T>& oldOld,
                     const ScalarList& rho, const ScalarList& rhoOld, const ScalarList& rhoOldOld,
                     Scalar deltaT, Scalar deltaT0, const ScalarList* oldVolumes,
                     const ScalarList* oldOldVolumes)
{
    const auto [c, c0, c00] = backwardCoefficients(deltaT, deltaT0);
    const auto& V = m.mesh().cellVolumes();
    const auto& V0 = oldVolumes ? *oldVolumes : V;
    const auto& V00 = oldOldVolumes ? *oldOldVolumes : V0;
    const Scalar rDeltaT = 1.0 / deltaT;
    parallelFor(m.mesh().nCells(), [&](Label i) {
        m.diag()[i] = c * rho[i] * V[i] * rDeltaT;
        m.source()[i] =
            rDeltaT * (c0 * rhoOld[i] * V0[i] * old[i] - c00 * rhoOldOld[i] * V00[i] * oldOld[i]);
    });
}

}  // namespace

BackwardCoefficients backwardCoefficients(Scalar deltaT, Scalar deltaT0)
{
    // The quadratic through t⁰⁰, t⁰ and t, differentiated at t.
    const Scalar c = 1.0 + deltaT / (deltaT + deltaT0);
    const Scalar c00 = deltaT * deltaT / (deltaT0 * (deltaT + deltaT0));
    return {c, c + c00, c00};
}

template <class T>
FvMatrix<T> ddtEuler(VolField<T>& field, const std::vector<T>& oldValues, const ScalarList& rho,
                     const ScalarList& rhoOld, Scalar deltaT, const ScalarList* oldVolumes)
{
    FvMatrix<T> m(field);
    fillDdtEuler(m, oldValues, rho, rhoOld, deltaT, oldVolumes);
    return m;
}

template <class T>
void setDdtEuler(FvMatrix<T>& m, const std::vector<T>& oldValues, const ScalarList& rho,
                 const ScalarList& rhoOld, Scalar deltaT, const ScalarList* oldVolumes)
{
    m.reset();
    fillDdtEuler(m, oldValues, rho, rhoOld, deltaT, oldVolumes);
}

template <class T>
FvMatrix<T> ddtBackward(VolField<T>& field, const std::vector<T>& old, const std::vector<T>& oldOld,
                        const ScalarList& rho, const ScalarList& rhoOld,
                        const ScalarList& rhoOldOld, Scalar deltaT, Scalar deltaT0,
                        const ScalarList* oldVolumes, const ScalarList* oldOldVolumes)
{
    FvMatrix<T> m(field);
    fillDdtBackward(m, old, oldOld, rho, rhoOld, rhoOldOld, deltaT, deltaT0, oldVolumes,
                    oldOldVolumes);
    return m;
}

template <class T>
void setDdtBackward(FvMatrix<T>& m, const std::vector<T>& old, const std::vector<T>& oldOld,
                    const ScalarList& rho, const ScalarList& rhoOld, const ScalarList& rhoOldOld,
                    Scalar deltaT, Scalar deltaT0, const ScalarList* oldVolumes,
                    const ScalarList* oldOldVolumes)
{
    m.reset();
    fillDdtBackward(m, old, oldOld, rho, rhoOld, rhoOldOld, deltaT, deltaT0, oldVolumes,
                    oldOldVolumes);
}

template <class T>
FvMatrix<T> convection(VolField<T>& field, const ScalarList& flux, ConvectionScheme scheme,
                       GradientScheme gradientScheme)
{
    FvMatrix<T> m(field);
    addConvection(m, flux, scheme, gradientScheme);
    return m;
}

template <class T>
void addConvection(FvMatrix<T>& m, const ScalarList& flux, ConvectionScheme scheme,
                   GradientScheme gradientScheme)
{
    addConvection(m, flux, scheme,
                  convectionDetail::needsGradient(scheme) ? gradient(m.field(), gradientScheme)
                                                          : std::vector<CellGradient<T>>());
}

template <class T>
void addConvection(FvMatrix<T>& m, const ScalarList& flux, ConvectionScheme scheme,
                   const std::vector<CellGradient<T>>& fieldGradient)
{
    if (convectionDetail::needsGradient(scheme) &&
        static_cast<Label>(fieldGradient.size()) != m.field().mesh().nCells()) {
        throw std::invalid_argument("convection: the field gradient has " +
                                    std::to_string(fieldGradient.size()) + " values for " +
                                    std::to_string(m.field().mesh().nCells()) + " cells");
    }
    VolField<T>& field = m.field();
    const PolyMesh& mesh = field.mesh();
    m.setAsymmetric();
    const auto& own = mesh.owner();
    const auto& nei = mesh.neighbour();
    const Label nInternal = mesh.nInternalFaces();
    const CellFaceAddressing& cellFaces = mesh.cellFaceAddressing();
    // Owner row gains F φ_f, neighbour row loses it; φ_f = w φ_P + (1 − w) φ_N with the
    // upwind weight w. The diagonal is gathered cell by cell, in face order.
    const auto upwindWeight = [&](Label f) { return flux[f] >= 0 ? 1.0 : 0.0; };
    parallelFor(nInternal, [&](Label f) {
        m.upper()[f] += flux[f] * (1.0 - upwindWeight(f));
        m.lower()[f] -= flux[f] * upwindWeight(f);
    });
    parallelFor(mesh.nCells(), [&](Label c) {
        Scalar d = m.diag()[c];
        forEachCellFace(
            cellFaces, c,
            [&](Label f) {
                if (f < nInternal) d += flux[f] * upwindWeight(f);
            },
            [&](Label f) { d -= flux[f] * (1.0 - upwindWeight(f)); });
        m.diag()[c] = d;
    });
    for (const Patch& p : mesh.patches()) {
        if (p.type == PatchType::Empty) continue;
        const Label pi = mesh.findPatch(p.name);
        const auto& coeffs = field.coefficients(pi);
        parallelFor(p.size, [&](Label i) {
            const Label f = p.start + i;
            m.internalCoeffs()[f - nInternal] += flux[f] * coeffs.internal[i];
            m.boundaryCoeffs()[f - nInternal] -= flux[f] * coeffs.boundary[i];
        });
    }
    if (scheme != ConvectionScheme::Upwind) {
        // Deferred correction: the higher-order minus the upwind face value, explicit.
        const auto& x = field.internal();
        std::vector<T> correction(nInternal);
        parallelFor(nInternal, [&](Label f) {
            const T& upwind = flux[f] >= 0 ? x[own[f]] : x[nei[f]];
            correction[f] =
                flux[f] * (convectedFaceValue(field, flux, scheme, fieldGradient, f) - upwind);
        });
        parallelFor(mesh.nCells(), [&](Label c) {
            T s = m.source()[c];
            forEachCellFace(
                cellFaces, c,
                [&](Label f) {
                    if (f < nInternal) s -= correction[f];
                },
                [&](Label f) { s += correction[f]; });
            m.source()[c] = s;
        });
    }
}

namespace {

LaplacianCorrectionScheme schemeOf(bool nonOrthogonalCorrection)
{
    return nonOrthogonalCorrection ? LaplacianCorrectionScheme::SkewCorrected
                                   : LaplacianCorrectionScheme::Uncorrected;
}

}  // namespace

template <class T>
FvMatrix<T> negativeLaplacian(VolField<T>& field, const ScalarList& gammaFace,
                              bool nonOrthogonalCorrection)
{
    return negativeLaplacian(field, gammaFace, schemeOf(nonOrthogonalCorrection));
}

template <class T>
void addNegativeLaplacian(FvMatrix<T>& eqn, const ScalarList& gammaFace,
                          bool nonOrthogonalCorrection)
{
    addNegativeLaplacian(eqn, gammaFace, schemeOf(nonOrthogonalCorrection));
}

ScalarList laplacianFlux(const VolScalarField& field, const ScalarList& gammaFace,
                         bool nonOrthogonalCorrection)
{
    return laplacianFlux(field, gammaFace, schemeOf(nonOrthogonalCorrection));
}

void laplacianFlux(const VolScalarField& field, const ScalarList& gammaFace,
                   bool nonOrthogonalCorrection, ScalarList& flux)
{
    laplacianFlux(field, gammaFace, schemeOf(nonOrthogonalCorrection), flux);
}

template <class T>
FvMatrix<T> negativeLaplacian(VolField<T>& field, const ScalarList& gammaFace,
                              LaplacianCorrectionScheme correctionScheme)
{
    FvMatrix<T> m(field);
    addNegativeLaplacian(m, gammaFace, correctionScheme);
    return m;
}

template <class T>
void addNegativeLaplacian(FvMatrix<T>& m, const ScalarList& gammaFace,
                          LaplacianCorrectionScheme correctionScheme)
{
    VolField<T>& field = m.field();
    const PolyMesh& mesh = field.mesh();
    const auto& own = mesh.owner();
    const auto& nei = mesh.neighbour();
    const auto& magS = mesh.faceAreaMagnitudes();
    const auto& delta = mesh.deltaCoeffs();
    const Label nInternal = mesh.nInternalFaces();
    const CellFaceAddressing& cellFaces = mesh.cellFaceAddressing();
    const auto coefficient = [&](Label f) { return gammaFace[f] * magS[f] * delta[f]; };
    parallelFor(nInternal, [&](Label f) {
        m.upper()[f] -= coefficient(f);
        m.lower()[f] -= coefficient(f);
    });
    // Both rows of a face gain its coefficient; each cell gathers its own, in face order.
    parallelFor(mesh.nCells(), [&](Label c) {
        Scalar d = m.diag()[c];
        const auto add = [&](Label f) {
            if (f < nInternal) d += coefficient(f);
        };
        forEachCellFace(cellFaces, c, add, add);
        m.diag()[c] = d;
    });
    for (const Patch& p : mesh.patches()) {
        if (p.type == PatchType::Empty) continue;
        const auto& coeffs = field.coefficients(mesh.findPatch(p.name));
        parallelFor(p.size, [&](Label i) {
            const Label f = p.start + i;
            // −Γ|S| snGrad with snGrad = δ((a − 1) φ_P + b).
            const Scalar c = coefficient(f);
            m.internalCoeffs()[f - nInternal] += c * (oneValue<T>() - coeffs.internal[i]);
            m.boundaryCoeffs()[f - nInternal] += c * coeffs.boundary[i];
        });
    }
    if (correctionScheme != LaplacianCorrectionScheme::Uncorrected) {
        const std::vector<T> correction =
            laplacianCorrectionFlux(field, gammaFace, correctionScheme);
        for (Label f = 0; f < nInternal; ++f) {
            m.source()[own[f]] += correction[f];
            m.source()[nei[f]] -= correction[f];
        }
        for (Label f = nInternal; f < mesh.nFacesWithValues(); ++f) {
            m.source()[own[f]] += correction[f];
        }
    }
}

ScalarList laplacianFlux(const VolScalarField& field, const ScalarList& gammaFace,
                         LaplacianCorrectionScheme correctionScheme)
{
    ScalarList flux;
    laplacianFlux(field, gammaFace, correctionScheme, flux);
    return flux;
}

void laplacianFlux(const VolScalarField& field, const ScalarList& gammaFace,
                   LaplacianCorrectionScheme correctionScheme, ScalarList& flux)
{
    const PolyMesh& mesh = field.mesh();
    flux.resize(mesh.nFacesWithValues());
    const auto& own = mesh.owner();
    const auto& nei = mesh.neighbour();
    const auto& magS = mesh.faceAreaMagnitudes();
    const auto& delta = mesh.deltaCoeffs();
    const auto& x = field.internal();
    parallelFor(mesh.nInternalFaces(), [&](Label f) {
        flux[f] = gammaFace[f] * magS[f] * delta[f] * (x[nei[f]] - x[own[f]]);
    });
    for (const Patch& p : mesh.patches()) {
        if (mesh.holdsNoValues(p)) continue;
        parallelFor(p.size, [&](Label i) {
            const Label f = p.start + i;
            flux[f] = p.type == PatchType::Empty
                          ? 0.0
                          : gammaFace[f] * magS[f] * delta[f] * (field.boundaryValue(f) - x[own[f]]);
        });
    }
    if (correctionScheme != LaplacianCorrectionScheme::Uncorrected) {
        const ScalarList correction = laplacianCorrectionFlux(field, gammaFace, correctionScheme);
        parallelForFaces(mesh.nInternalFaces(), mesh.nFacesWithValues(),
                         [&](Label f) { flux[f] += correction[f]; });
    }
}

template FvMatrix<Scalar> ddtEuler(VolField<Scalar>&, const ScalarList&, const ScalarList&,
                                   const ScalarList&, Scalar, const ScalarList*);
template FvMatrix<Vec3> ddtEuler(VolField<Vec3>&, const VectorList&, const ScalarList&,
                                 const ScalarList&, Scalar, const ScalarList*);
template void setDdtEuler(FvMatrix<Scalar>&, const ScalarList&, const ScalarList&,
                          const ScalarList&, Scalar, const ScalarList*);
template void setDdtEuler(FvMatrix<Vec3>&, const VectorList&, const ScalarList&,
                          const ScalarList&, Scalar, const ScalarList*);
template void setDdtBackward(FvMatrix<Scalar>&, const ScalarList&, const ScalarList&,
                             const ScalarList&, const ScalarList&, const ScalarList&, Scalar,
                             Scalar, const ScalarList*, const ScalarList*);
template void setDdtBackward(FvMatrix<Vec3>&, const VectorList&, const VectorList&,
                             const ScalarList&, const ScalarList&, const ScalarList&, Scalar,
                             Scalar, const ScalarList*, const ScalarList*);
template FvMatrix<Scalar> ddtBackward(VolField<Scalar>&, const ScalarList&, const ScalarList&,
                                      const ScalarList&, const ScalarList&, const ScalarList&,
                                      Scalar, Scalar, const ScalarList*, const ScalarList*);
template FvMatrix<Vec3> ddtBackward(VolField<Vec3>&, const VectorList&, const VectorList&,
                                    const ScalarList&, const ScalarList&, const ScalarList&, Scalar,
                                    Scalar, const ScalarList*, const ScalarList*);
template FvMatrix<Scalar> convection(VolField<Scalar>&, const ScalarList&, ConvectionScheme,
                                     GradientScheme);
template FvMatrix<Vec3> convection(VolField<Vec3>&, const ScalarList&, ConvectionScheme,
                                   GradientScheme);
template void addConvection(FvMatrix<Scalar>&, const ScalarList&, ConvectionScheme, GradientScheme);
template void addConvection(FvMatrix<Vec3>&, const ScalarList&, ConvectionScheme, GradientScheme);
template void addConvection(FvMatrix<Scalar>&, const ScalarList&, ConvectionScheme,
                            const std::vector<Vec3>&);
template void addConvection(FvMatrix<Vec3>&, const ScalarList&, ConvectionScheme,
                            const std::vector<Tensor3>&);
template void addNegativeLaplacian(FvMatrix<Scalar>&, const ScalarList&, LaplacianCorrectionScheme);
template void addNegativeLaplacian(FvMatrix<Vec3>&, const ScalarList&, LaplacianCorrectionScheme);
template void addNegativeLaplacian(FvMatrix<Scalar>&, const ScalarList&, bool);
template void addNegativeLaplacian(FvMatrix<Vec3>&, const ScalarList&, bool);
template FvMatrix<Scalar> negativeLaplacian(VolField<Scalar>&, const ScalarList&, bool);
template FvMatrix<Vec3> negativeLaplacian(VolField<Vec3>&, const ScalarList&, bool);
template FvMatrix<Scalar> negativeLaplacian(VolField<Scalar>&, const ScalarList&,
                                            LaplacianCorrectionScheme);
template FvMatrix<Vec3> negativeLaplacian(VolField<Vec3>&, const ScalarList&,
                                          LaplacianCorrectionScheme);

}  // namespace keelson
