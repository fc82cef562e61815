#include "solver/finiteVolume/FaceInterpolation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/LU>

#include "solver/mesh/CellFaceGather.h"

namespace keelson {

namespace {

template <class T>
void copyBoundaryValues(const VolField<T>& field, std::vector<T>& faces)
{
    const auto& boundary = field.boundaryValues();
    const Label nInternal = field.mesh().nInternalFaces();
    const auto nBoundary = static_cast<Label>(boundary.size());
    parallelFor(nBoundary, [&](Label b) { faces[nInternal + b] = boundary[b]; });
}

}  // namespace

template <class T>
std::vector<T> interpolateCells(const PolyMesh& mesh, const std::vector<T>& cells)
{
    std::vector<T> faces;
    interpolateCells(mesh, cells, faces);
    return faces;
}

template <class T>
void interpolateCells(const PolyMesh& mesh, const std::vector<T>& cells, std::vector<T>& faces)
{
    faces.resize(mesh.nFaces());
    const auto& own = mesh.owner();
    const Label nInternal = mesh.nInternalFaces(), nFaces = mesh.nFaces();
    parallelForFaces(nInternal, nFaces, [&](Label f) {
        faces[f] = f < nInternal ? linearFaceValue(mesh, cells, f) : cells[own[f]];
    });
}

template <class T>
std::vector<T> interpolateLinear(const VolField<T>& field)
{
    const PolyMesh& mesh = field.mesh();
    std::vector<T> faces = interpolateCells(mesh, field.internal());
    copyBoundaryValues(field, faces);
    return faces;
}

template std::vector<Scalar> interpolateLinear(const VolField<Scalar>&);
template std::vector<Vec3> interpolateLinear(const VolField<Vec3>&);
template std::vector<Scalar> interpolateCells(const PolyMesh&, const std::vector<Scalar>&);
template std::vector<Vec3> interpolateCells(const PolyMesh&, const std::vector<Vec3>&);
template std::vector<Tensor3> interpolateCells(const PolyMesh&, const std::vector<Tensor3>&);
template void interpolateCells(const PolyMesh&, const std::vector<Scalar>&, std::vector<Scalar>&);
template void interpolateCells(const PolyMesh&, const std::vector<Vec3>&, std::vector<Vec3>&);

ScalarList faceFlux(const PolyMesh& mesh, const VectorList& faceValues)
{
    ScalarList flux;
    faceFlux(mesh, faceValues, flux);
    return flux;
}

void faceFlux(const PolyMesh& mesh, const VectorList& faceValues, ScalarList& flux)
{
    flux.resize(mesh.nFaces());
    const auto& S = mesh.faceAreas();
    const Label nFaces = mesh.nFaces();
    parallelForFaces(mesh.nInternalFaces(), nFaces, [&](Label f) { flux[f] = faceValues[f].dot(S[f]); });
}

ScalarList faceFlux(const VolVectorField& U)
{
    return faceFlux(U.mesh(), interpolateLinear(U));
}

std::vector<char> emptyFaceMask(const PolyMesh& mesh)
{
    std::vector<char> mask(mesh.nFaces(), 0);
    for (const Patch& p : mesh.patches()) {
        if (p.type != PatchType::Empty) continue;
        std::fill(mask.begin() + p.start, mask.begin() + p.start + p.size, 1);
    }
    return mask;
}

ScalarList surfaceSum(const PolyMesh& mesh, const ScalarList& faceValues)
{
    ScalarList sums;
    surfaceSum(mesh, faceValues, sums);
    return sums;
}

void surfaceSum(const PolyMesh& mesh, const ScalarList& faceValues, ScalarList& sums)
{
    const CellFaceAddressing& cellFaces = mesh.cellFaceAddressing();
    sums.resize(mesh.nCells());
    parallelFor(mesh.nCells(), [&](Label c) {
        sums[c] = gatherSigned(cellFaces, c, 0.0, [&](Label f) { return faceValues[f]; });
    });
}

ScalarList divergence(const PolyMesh& mesh, const ScalarList& faceValues)
{
    const CellFaceAddressing& cellFaces = mesh.cellFaceAddressing();
    const auto& V = mesh.cellVolumes();
    return forEachCell<Scalar>(mesh, [&](Label c) {
        return gatherSigned(cellFaces, c, 0.0, [&](Label f) { return faceValues[f]; }) / V[c];
    });
}

VectorList reconstruct(const PolyMesh& mesh, const ScalarList& faceValues)
{
    const auto& S = mesh.faceAreas();
    const auto& magS = mesh.faceAreaMagnitudes();
    const CellFaceAddressing& cellFaces = mesh.cellFaceAddressing();
    // In 2D the face projections span only the solved plane; the unit diagonal in the
    // empty direction makes the tensor invertible and keeps that component zero.
    const Vec3 emptyDirections = Vec3::Ones() - mesh.solutionDirections();
    return forEachCell<Vec3>(mesh, [&](Label c) {
        Tensor3 t = Tensor3::Zero();
        Vec3 rhs = Vec3::Zero();
        // Both sides of a face add the same terms (S Sᵀ and S F are even in the sign of S).
        auto add = [&](Label f) {
            t += S[f] * S[f].transpose() / magS[f];
            rhs += S[f] * (faceValues[f] / magS[f]);
        };
        forEachCellFace(cellFaces, c, add, add);
        for (int k = 0; k < 3; ++k) t(k, k) += emptyDirections[k];
        const Vec3 U = t.inverse() * rhs;
        return Vec3(U.cwiseProduct(mesh.solutionDirections()));
    });
}

ConvectionScheme convectionSchemeFromString(const std::string& name)
{
    if (name == "upwind") return ConvectionScheme::Upwind;
    if (name == "linearUpwind") return ConvectionScheme::LinearUpwind;
    if (name == "vanLeer") return ConvectionScheme::VanLeer;
    if (name == "limitedLinear") return ConvectionScheme::LimitedLinear;
    if (name == "linear") return ConvectionScheme::Linear;
    throw std::invalid_argument("unknown convection scheme '" + name +
                                "' (valid: upwind, linearUpwind, vanLeer, limitedLinear, linear)");
}

namespace {

// TVD limiter ψ(r) with r the ratio of upwind to local gradient (Sweby's form for
// unstructured meshes: r = 2 d·∇φ_C / (φ_D − φ_C) − 1).
Scalar limiter(ConvectionScheme scheme, Scalar r)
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

Scalar faceValue(ConvectionScheme scheme, Scalar w, Scalar flux, Scalar phiP, Scalar phiN,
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

}  // namespace

ScalarList convectedFaceValues(const VolScalarField& field, const ScalarList& flux,
                               ConvectionScheme scheme, const VectorList& gradient)
{
    const PolyMesh& mesh = field.mesh();
    ScalarList faces(mesh.nFaces());
    const auto& own = mesh.owner();
    const auto& nei = mesh.neighbour();
    const auto& C = mesh.cellCentres();
    const auto& Cf = mesh.faceCentres();
    const auto& w = mesh.weights();
    const auto& x = field.internal();
    static const Vec3 zeroGrad = Vec3::Zero();
    const bool needsGradient =
        scheme != ConvectionScheme::Upwind && scheme != ConvectionScheme::Linear;
    const Label nInternal = mesh.nInternalFaces();
    parallelFor(nInternal, [&](Label f) {
        const Label P = own[f], N = nei[f];
        faces[f] =
            faceValue(scheme, w[f], flux[f], x[P], x[N], needsGradient ? gradient[P] : zeroGrad,
                      needsGradient ? gradient[N] : zeroGrad, C[P], C[N], Cf[f]);
    });
    copyBoundaryValues(field, faces);
    return faces;
}

VectorList convectedFaceValues(const VolVectorField& field, const ScalarList& flux,
                               ConvectionScheme scheme, const std::vector<Tensor3>& gradient)
{
    const PolyMesh& mesh = field.mesh();
    VectorList faces(mesh.nFaces());
    const auto& own = mesh.owner();
    const auto& nei = mesh.neighbour();
    const auto& C = mesh.cellCentres();
    const auto& Cf = mesh.faceCentres();
    const auto& w = mesh.weights();
    const auto& x = field.internal();
    const bool needsGradient =
        scheme != ConvectionScheme::Upwind && scheme != ConvectionScheme::Linear;
    const Label nInternal = mesh.nInternalFaces();
    parallelFor(nInternal, [&](Label f) {
        const Label P = own[f], N = nei[f];
        for (int k = 0; k < 3; ++k) {
            // (∇U)_ij = ∂U_j/∂x_i: column k is the gradient of component k.
            const Vec3 gP = needsGradient ? Vec3(gradient[P].col(k)) : Vec3::Zero();
            const Vec3 gN = needsGradient ? Vec3(gradient[N].col(k)) : Vec3::Zero();
            faces[f][k] =
                faceValue(scheme, w[f], flux[f], x[P][k], x[N][k], gP, gN, C[P], C[N], Cf[f]);
        }
    });
    copyBoundaryValues(field, faces);
    return faces;
}

}  // namespace keelson
