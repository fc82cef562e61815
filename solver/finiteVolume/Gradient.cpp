#include "solver/finiteVolume/Gradient.h"

#include <stdexcept>

#include <Eigen/LU>

#include "solver/finiteVolume/FaceInterpolation.h"
#include "solver/mesh/CellFaceGather.h"

namespace keelson {

GradientScheme gradientSchemeFromString(const std::string& name)
{
    if (name == "linear" || name == "Gauss linear") return GradientScheme::GaussLinear;
    if (name == "leastSquares") return GradientScheme::LeastSquares;
    throw std::invalid_argument("unknown gradient scheme '" + name +
                                "' (valid: linear, leastSquares)");
}

VectorList gaussGradient(const PolyMesh& mesh, const ScalarList& faceValues)
{
    // Gauss: ∇φ = Σ_f ±φ_f S_f / V, each cell gathering its own faces in face order.
    const auto& S = mesh.faceAreas();
    const auto& V = mesh.cellVolumes();
    const Vec3& dirs = mesh.solutionDirections();
    const CellFaceAddressing& cellFaces = mesh.cellFaceAddressing();
    return forEachCell<Vec3>(mesh, [&](Label c) {
        const Vec3 sum = gatherSigned(cellFaces, c, Vec3(Vec3::Zero()),
                                      [&](Label f) { return Vec3(faceValues[f] * S[f]); });
        return Vec3((sum / V[c]).cwiseProduct(dirs));
    });
}

namespace {

// Least-squares gradient: minimises Σ_N w (φ_N − φ_P − d·∇φ)², w = 1/|d|², over the
// face neighbours and boundary face centres.
template <class T, class G>
std::vector<G> leastSquaresGradient(const VolField<T>& field)
{
    const PolyMesh& mesh = field.mesh();
    using Rhs = Eigen::Matrix<Scalar, 3, std::is_same_v<T, Scalar> ? 1 : 3>;
    const auto& C = mesh.cellCentres();
    const auto& own = mesh.owner();
    const auto& nei = mesh.neighbour();
    const Label nInternal = mesh.nInternalFaces();
    const CellFaceAddressing& cellFaces = mesh.cellFaceAddressing();
    const Vec3 emptyDirections = Vec3::Ones() - mesh.solutionDirections();
    auto asRow = [](const T& v) {
        if constexpr (std::is_same_v<T, Scalar>) {
            return Eigen::Matrix<Scalar, 1, 1>(v);
        } else {
            return Eigen::Matrix<Scalar, 1, 3>(v.transpose());
        }
    };
    // Each cell gathers its faces in ascending order (internal faces, then the boundary
    // faces patch by patch, empty patches left out), the order of a serial face loop.
    return forEachCell<G>(mesh, [&](Label c) {
        Tensor3 M = Tensor3::Zero();
        Rhs rhs = Rhs::Zero();
        const auto addFace = [&](Label f) {
            const Label P = own[f];
            if (f < nInternal) {
                // d and φ_N − φ_P change sign together, so both cells add the same terms.
                const Label N = nei[f];
                const Vec3 d = C[N] - C[P];
                const Scalar w = 1.0 / d.squaredNorm();
                const Tensor3 dd = w * d * d.transpose();
                M += dd;
                const auto diff = asRow(field[N] - field[P]);
                rhs += w * d * diff;
            } else {
                const Vec3 d = mesh.faceCentres()[f] - C[P];
                const Scalar w = 1.0 / d.squaredNorm();
                M += w * d * d.transpose();
                rhs += w * d * asRow(field.boundaryValue(f) - field[P]);
            }
        };
        forEachCellFace(cellFaces, c, addFace, addFace);
        for (int k = 0; k < 3; ++k) M(k, k) += emptyDirections[k];
        const auto solved = M.inverse() * rhs;
        if constexpr (std::is_same_v<T, Scalar>) {
            return G(Vec3(solved).cwiseProduct(mesh.solutionDirections()));
        } else {
            return G(mesh.solutionDirections().asDiagonal() * solved);
        }
    });
}

}  // namespace

VectorList gradient(const VolScalarField& field, GradientScheme scheme)
{
    if (scheme == GradientScheme::LeastSquares) return leastSquaresGradient<Scalar, Vec3>(field);
    return gaussGradient(field.mesh(), interpolateLinear(field));
}

std::vector<Tensor3> gradient(const VolVectorField& field, GradientScheme scheme)
{
    if (scheme == GradientScheme::LeastSquares) return leastSquaresGradient<Vec3, Tensor3>(field);
    const PolyMesh& mesh = field.mesh();
    const VectorList Uf = interpolateLinear(field);
    const auto& S = mesh.faceAreas();
    const auto& V = mesh.cellVolumes();
    const auto dirs = mesh.solutionDirections().asDiagonal();
    const CellFaceAddressing& cellFaces = mesh.cellFaceAddressing();
    return forEachCell<Tensor3>(mesh, [&](Label c) {
        const Tensor3 sum =
            gatherSigned(cellFaces, c, Tensor3(Tensor3::Zero()),
                         [&](Label f) { return Tensor3(S[f] * Uf[f].transpose()); });
        return Tensor3(dirs * (sum / V[c]));
    });
}

}  // namespace keelson
