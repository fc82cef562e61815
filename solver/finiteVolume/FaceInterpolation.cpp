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
    faces.resize(mesh.nFacesWithValues());
    const auto& own = mesh.owner();
    const Label nInternal = mesh.nInternalFaces(), nFaces = mesh.nFacesWithValues();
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
template void interpolateCells(const PolyMesh&, const std::vector<Scalar>&, std::vector<Scalar>&);
template void interpolateCells(const PolyMesh&, const std::vector<Vec3>&, std::vector<Vec3>&);

ScalarList faceFlux(const PolyMesh& mesh, const VectorList& faceValues)
{
    ScalarList flux(mesh.nFacesWithValues());
    const auto& S = mesh.faceAreas();
    const Label nFaces = mesh.nFacesWithValues();
    parallelForFaces(mesh.nInternalFaces(), nFaces,
                     [&](Label f) { flux[f] = faceValues[f].dot(S[f]); });
    return flux;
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
    const std::vector<Tensor3>& inverses = mesh.reconstructionInverses();
    return forEachCell<Vec3>(mesh, [&](Label c) {
        Vec3 rhs = Vec3::Zero();
        // Both sides of a face add the same term (S F is even in the sign of S).
        auto add = [&](Label f) { rhs += S[f] * (faceValues[f] / magS[f]); };
        forEachCellFace(cellFaces, c, add, add);
        const Vec3 U = inverses[c] * rhs;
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

}  // namespace keelson
