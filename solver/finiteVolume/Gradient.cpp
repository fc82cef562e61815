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
    const Label nC = mesh.nCells();
    std::vector<Tensor3> M(nC, Tensor3::Zero());
    std::vector<Eigen::Matrix<Scalar, 3, std::is_same_v<T, Scalar> ? 1 : 3>> rhs(nC);
    for (auto& r : rhs) r.setZero();
    const auto& C = mesh.cellCentres();
    const auto& own = mesh.owner();
    const auto& nei = mesh.neighbour();
    auto asRow = [](const T& v) {
        if constexpr (std::is_same_v<T, Scalar>) {
            return Eigen::Matrix<Scalar, 1, 1>(v);
        } else {
            return Eigen::Matrix<Scalar, 1, 3>(v.transpose());
        }
    };
    for (Label f = 0; f < mesh.nInternalFaces(); ++f) {
        const Label P = own[f], N = nei[f];
        const Vec3 d = C[N] - C[P];
        const Scalar w = 1.0 / d.squaredNorm();
        const Tensor3 dd = w * d * d.transpose();
        M[P] += dd;
        M[N] += dd;
        const auto diff = asRow(field[N] - field[P]);
        rhs[P] += w * d * diff;
        rhs[N] += w * d * diff;
    }
    for (const Patch& p : mesh.patches()) {
        if (p.type == PatchType::Empty) continue;
        for (Label f = p.start; f < p.start + p.size; ++f) {
            const Label P = own[f];
            const Vec3 d = mesh.faceCentres()[f] - C[P];
            const Scalar w = 1.0 / d.squaredNorm();
            M[P] += w * d * d.transpose();
            rhs[P] += w * d * asRow(field.boundaryValue(f) - field[P]);
        }
    }
    const Vec3 emptyDirections = Vec3::Ones() - mesh.solutionDirections();
    std::vector<G> g(nC);
    for (Label c = 0; c < nC; ++c) {
        Tensor3 m = M[c];
        for (int k = 0; k < 3; ++k) m(k, k) += emptyDirections[k];
        const auto solved = m.inverse() * rhs[c];
        if constexpr (std::is_same_v<T, Scalar>) {
            g[c] = Vec3(solved).cwiseProduct(mesh.solutionDirections());
        } else {
            g[c] = mesh.solutionDirections().asDiagonal() * solved;
        }
    }
    return g;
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
