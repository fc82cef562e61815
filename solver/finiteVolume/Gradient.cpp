#include "solver/finiteVolume/Gradient.h"

#include <stdexcept>
#include <type_traits>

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

namespace {

// Gauss with linear face values, each cell forming the values of its faces as it gathers
// them rather than reading them from a face list made first: no list to allocate, zero
// and fill and then read back (1.2 MB for a scalar, 3.5 MB for a vector on the
// 36,288-cell dam break; its zeroing was one thread's work). An internal face's value is
// formed twice, once for each of its two cells, by linearFaceValue, so the gradient is the
// same to the bit as that of interpolateCells' face values.
template <class T, class G>
std::vector<G> gaussLinearGradient(const VolField<T>& field)
{
    const PolyMesh& mesh = field.mesh();
    const auto& S = mesh.faceAreas();
    const auto& V = mesh.cellVolumes();
    const Label nInternal = mesh.nInternalFaces();
    const auto& boundary = field.boundaryValues();
    const Vec3& dirs = mesh.solutionDirections();
    const CellFaceAddressing& cellFaces = mesh.cellFaceAddressing();
    const auto faceTerm = [&](Label f) {
        const T value = f < nInternal ? linearFaceValue(mesh, field.internal(), f)
                                      : boundary[f - nInternal];
        if constexpr (std::is_same_v<T, Scalar>) {
            return G(value * S[f]);
        } else {
            return G(S[f] * value.transpose());
        }
    };
    return forEachCell<G>(mesh, [&](Label c) {
        const G sum = gatherSigned(cellFaces, c, G(G::Zero()), faceTerm);
        if constexpr (std::is_same_v<T, Scalar>) {
            return G((sum / V[c]).cwiseProduct(dirs));
        } else {
            return G(dirs.asDiagonal() * (sum / V[c]));
        }
    });
}

// Least-squares gradient: minimises Σ_N w (φ_N − φ_P − d·∇φ)², w = 1/|d|², over the
// face neighbours and boundary face centres.
template <class T, class G>
std::vector<G> leastSquaresGradient(const VolField<T>& field,
                                    const std::vector<char>* cells = nullptr)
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
        if (cells && !(*cells)[c]) return G(G::Zero());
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
    return gaussLinearGradient<Scalar, Vec3>(field);
}

std::vector<Tensor3> gradient(const VolVectorField& field, GradientScheme scheme)
{
    if (scheme == GradientScheme::LeastSquares) return leastSquaresGradient<Vec3, Tensor3>(field);
    return gaussLinearGradient<Vec3, Tensor3>(field);
}

VectorList leastSquaresGradientOfCells(const VolScalarField& field, const std::vector<char>& cells)
{
    return leastSquaresGradient<Scalar, Vec3>(field, &cells);
}

std::vector<Tensor3> leastSquaresGradientOfCells(const VolVectorField& field,
                                                 const std::vector<char>& cells)
{
    return leastSquaresGradient<Vec3, Tensor3>(field, &cells);
}

}  // namespace keelson
