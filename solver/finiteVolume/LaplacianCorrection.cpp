#include "solver/finiteVolume/LaplacianCorrection.h"

#include <cmath>
#include <stdexcept>

#include "solver/core/ParallelLoops.h"
#include "solver/finiteVolume/Gradient.h"
#include "solver/finiteVolume/PointInterpolation.h"
#include "solver/mesh/CellFaceGather.h"

namespace keelson {

namespace {

// Dimensionless sizes (|k|, δ|s|) below which a face counts as orthogonal / unskewed:
// what round-off leaves of zero in the geometry of an orthogonal mesh.
constexpr Scalar roundOff = 1e-12;

Scalar project(const Vec3& k, const Vec3& grad)
{
    return k.dot(grad);
}
Vec3 project(const Vec3& k, const Tensor3& grad)
{
    return grad.transpose() * k;
}

Scalar zeroOf(Scalar)
{
    return 0.0;
}
Vec3 zeroOf(const Vec3&)
{
    return Vec3::Zero();
}

// (∇_t φ)_f·k on face f from point values: k·Σ_e ½(φ_a + φ_b)(e × n) / |S|.
template <class T>
T tangentialDerivative(const PolyMesh& mesh, const std::vector<T>& pointValues, Label f,
                       const Vec3& k)
{
    const auto& face = mesh.faces()[f];
    const Vec3 n = mesh.faceAreas()[f] / mesh.faceAreaMagnitudes()[f];
    T sum = zeroOf(T{});
    for (std::size_t i = 0; i < face.size(); ++i) {
        const Label a = face[i];
        const Label b = face[(i + 1) % face.size()];
        const Scalar weight = k.dot((mesh.points()[b] - mesh.points()[a]).cross(n));
        sum += 0.5 * weight * (pointValues[a] + pointValues[b]);
    }
    return sum / mesh.faceAreaMagnitudes()[f];
}

}  // namespace

LaplacianCorrectionScheme laplacianCorrectionSchemeFromString(const std::string& name)
{
    if (name == "uncorrected") return LaplacianCorrectionScheme::Uncorrected;
    if (name == "cellGradient") return LaplacianCorrectionScheme::CellGradient;
    if (name == "corrected") return LaplacianCorrectionScheme::SkewCorrected;
    throw std::invalid_argument("unknown Laplacian correction '" + name +
                                "' (valid: uncorrected, cellGradient, corrected)");
}

Vec3 skewnessVector(const PolyMesh& mesh, Label f)
{
    const auto& C = mesh.cellCentres();
    const Vec3& cP = C[mesh.owner()[f]];
    const Vec3 d = C[mesh.neighbour()[f]] - cP;
    const Vec3& S = mesh.faceAreas()[f];
    const Scalar dS = d.dot(S);
    if (!(std::abs(dS) > 0)) return Vec3::Zero();
    const Vec3 intersection = cP + d * (S.dot(mesh.faceCentres()[f] - cP) / dS);
    return mesh.faceCentres()[f] - intersection;
}

VectorList skewnessVectors(const PolyMesh& mesh)
{
    VectorList s(mesh.nFaces(), Vec3::Zero());
    parallelFor(mesh.nInternalFaces(), [&](Label f) { s[f] = skewnessVector(mesh, f); });
    return s;
}

template <class T>
std::vector<T> laplacianCorrectionFlux(const VolField<T>& field, const ScalarList& gammaFace,
                                       LaplacianCorrectionScheme scheme)
{
    const PolyMesh& mesh = field.mesh();
    const Label nInternal = mesh.nInternalFaces();
    const auto& k = mesh.nonOrthCorrectionVectors();
    const auto& delta = mesh.deltaCoeffs();
    const auto& magS = mesh.faceAreaMagnitudes();
    const auto& own = mesh.owner();
    const auto& nei = mesh.neighbour();
    std::vector<T> flux(mesh.nFacesWithValues(), zeroOf(T{}));
    if (scheme == LaplacianCorrectionScheme::Uncorrected) return flux;
    const bool pointTangential = scheme == LaplacianCorrectionScheme::SkewCorrected;
    // The skewness vector of a face is formed where it is used (a list of them took 24
    // bytes a face); the cell-gradient form does without it.
    const auto skewness = [&](Label f) -> Vec3 {
        return pointTangential ? skewnessVector(mesh, f) : Vec3::Zero();
    };

    std::vector<char> nonOrthogonal(mesh.nFacesWithValues(), 0);
    std::vector<char> skewed(mesh.nFacesWithValues(), 0);
    // Whether the correction of an internal face uses the cells' gradient: a skewed face,
    // a non-orthogonal one corrected by the cell gradient, or one whose k has a normal part
    // (the same expression as the correction below, so the same round-off).
    std::vector<char> usesCellGradient(nInternal, 0);
    // The faces' flags on all threads; the loop below, which marks points and cells, on one.
    parallelFor(nInternal, [&](Label f) {
        skewed[f] = delta[f] * skewness(f).norm() > roundOff;
        nonOrthogonal[f] = k[f].norm() > roundOff;
        const auto hasNormalPart = [&] {
            const Vec3 n = mesh.faceAreas()[f] / magS[f];
            return std::abs(k[f].dot(n)) > roundOff;
        };
        usesCellGradient[f] =
            skewed[f] || (nonOrthogonal[f] && (!pointTangential || hasNormalPart()));
    });
    std::vector<char> pointMask(mesh.nPoints(), 0);
    // The cells whose gradient a correction uses: both cells of a face that uses it, the
    // cell of a fixed-value boundary face (below). On a mesh that is orthogonal but for
    // round-off here and there, those are few.
    std::vector<char> needsGradient(mesh.nCells(), 0);
    bool anyNonOrthogonal = false;
    bool anyCorrection = false;
    for (Label f = 0; f < nInternal; ++f) {
        if (nonOrthogonal[f]) {
            for (Label p : mesh.faces()[f]) pointMask[p] = 1;
        }
        anyNonOrthogonal = anyNonOrthogonal || nonOrthogonal[f];
        anyCorrection = anyCorrection || nonOrthogonal[f] || skewed[f];
        if (usesCellGradient[f]) needsGradient[own[f]] = needsGradient[nei[f]] = 1;
    }
    std::vector<char> fixedBoundary(mesh.nFacesWithValues(), 0);
    for (std::size_t pi = 0; pi < mesh.patches().size(); ++pi) {
        const Patch& patch = mesh.patches()[pi];
        const auto* condition = field.condition(static_cast<Label>(pi));
        if (patch.type == PatchType::Empty || !condition || !condition->fixesValue()) continue;
        for (Label f = patch.start; f < patch.start + patch.size; ++f) {
            fixedBoundary[f] = k[f].norm() > roundOff;
            anyCorrection = anyCorrection || fixedBoundary[f];
            if (fixedBoundary[f]) needsGradient[own[f]] = 1;
        }
    }

    if (!anyCorrection) return flux;
    const auto grad = leastSquaresGradientOfCells(field, needsGradient);
    std::vector<T> pointValues;
    if (anyNonOrthogonal && pointTangential) pointValues = interpolateToPoints(field, &pointMask);
    parallelFor(nInternal, [&](Label f) {
        T correction = zeroOf(T{});
        if (skewed[f])
            correction += delta[f] * project(skewness(f), (grad[nei[f]] - grad[own[f]]).eval());
        if (nonOrthogonal[f] && !pointTangential) {
            const Scalar w = mesh.weights()[f];
            correction += project(k[f], (w * grad[own[f]] + (1.0 - w) * grad[nei[f]]).eval());
        } else if (nonOrthogonal[f]) {
            correction += tangentialDerivative(mesh, pointValues, f, k[f]);
            // k has a normal part only where PolyMesh floors d·n on faces beyond ~87°;
            // that part takes the interpolated cell gradient.
            const Vec3 n = mesh.faceAreas()[f] / magS[f];
            const Scalar kn = k[f].dot(n);
            if (std::abs(kn) > roundOff) {
                const Scalar w = mesh.weights()[f];
                correction += kn * project(n, (w * grad[own[f]] + (1.0 - w) * grad[nei[f]]).eval());
            }
        }
        flux[f] = gammaFace[f] * magS[f] * correction;
    });
    for (Label f = nInternal; f < mesh.nFacesWithValues(); ++f) {
        if (fixedBoundary[f]) flux[f] = gammaFace[f] * magS[f] * project(k[f], grad[own[f]]);
    }
    return flux;
}

template ScalarList laplacianCorrectionFlux(const VolField<Scalar>&, const ScalarList&,
                                            LaplacianCorrectionScheme);
template VectorList laplacianCorrectionFlux(const VolField<Vec3>&, const ScalarList&,
                                            LaplacianCorrectionScheme);

}  // namespace keelson
