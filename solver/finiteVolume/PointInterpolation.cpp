#include "solver/finiteVolume/PointInterpolation.h"

#include <algorithm>

#include <Eigen/Eigenvalues>

#include "solver/core/ParallelLoops.h"

namespace keelson {

namespace {

// Eigenvalues of the stencil's covariance below this fraction of the largest (or mean)
// count as zero: a direction the stencil does not span beyond round-off.
constexpr Scalar rankTolerance = 1e-10;

// The non-empty boundary faces that use each point, in compressed rows: those of point p
// are faces[offsets[p]] ... faces[offsets[p + 1] − 1].
struct PointFaces {
    LabelList offsets;
    LabelList faces;
};

PointFaces boundaryFacesOfPoints(const PolyMesh& mesh)
{
    PointFaces rows;
    rows.offsets.assign(mesh.nPoints() + 1, 0);
    for (const Patch& patch : mesh.patches()) {
        if (patch.type == PatchType::Empty) continue;
        for (Label f = patch.start; f < patch.start + patch.size; ++f) {
            for (Label p : mesh.faces()[f]) ++rows.offsets[p + 1];
        }
    }
    for (Label p = 0; p < mesh.nPoints(); ++p) rows.offsets[p + 1] += rows.offsets[p];
    rows.faces.resize(rows.offsets.back());
    LabelList next(rows.offsets.begin(), rows.offsets.end() - 1);
    for (const Patch& patch : mesh.patches()) {
        if (patch.type == PatchType::Empty) continue;
        for (Label f = patch.start; f < patch.start + patch.size; ++f) {
            for (Label p : mesh.faces()[f]) rows.faces[next[p]++] = f;
        }
    }
    return rows;
}

// C⁺ m for the symmetric positive semi-definite covariance C: the inverse where C is
// well conditioned, else the pseudo-inverse that drops the directions C does not span.
Vec3 pseudoInverseTimes(const Tensor3& covariance, const Vec3& m)
{
    const Scalar meanEigenvalue = covariance.trace() / 3;
    if (covariance.determinant() >
        rankTolerance * meanEigenvalue * meanEigenvalue * meanEigenvalue) {
        return covariance.inverse() * m;
    }
    const Eigen::SelfAdjointEigenSolver<Tensor3> eigen(covariance);
    const Vec3& lambda = eigen.eigenvalues();
    Vec3 inverseLambda = Vec3::Zero();
    for (int k = 0; k < 3; ++k) {
        if (lambda[k] > rankTolerance * lambda[2]) inverseLambda[k] = 1.0 / lambda[k];
    }
    const Tensor3& V = eigen.eigenvectors();
    return V * inverseLambda.asDiagonal() * V.transpose() * m;
}

}  // namespace

template <class T>
std::vector<T> interpolateToPoints(const VolField<T>& field, const std::vector<char>* pointMask)
{
    const PolyMesh& mesh = field.mesh();
    const PointFaces boundaryFaces = boundaryFacesOfPoints(mesh);
    const auto& pointCells = mesh.pointCells();
    const auto& C = mesh.cellCentres();
    const Vec3& dirs = mesh.solutionDirections();
    T zero;
    if constexpr (std::is_same_v<T, Scalar>) {
        zero = 0.0;
    } else {
        zero = Vec3::Zero();
    }
    std::vector<T> values(mesh.nPoints(), zero);
    parallelFor(mesh.nPoints(), [&](Label p) {
        if (pointMask && !(*pointMask)[p]) return;
        const Vec3& x = mesh.points()[p];
        const Label* facesBegin = boundaryFaces.faces.data() + boundaryFaces.offsets[p];
        const Label* facesEnd = boundaryFaces.faces.data() + boundaryFaces.offsets[p + 1];
        const auto cells = pointCells[p];
        if (cells.empty()) return;
        // Offsets are scaled by the distance to the first cell so that the sums are O(1),
        // values taken relative to that cell's against cancellation.
        const Vec3 firstOffset = (C[cells[0]] - x).cwiseProduct(dirs);
        if (!(firstOffset.squaredNorm() > 0)) return;
        const Scalar rScale = 1.0 / firstOffset.norm();
        const T reference = field[cells[0]];
        // Centred weighted least squares from one pass of moments: with W = Σ w, the
        // weighted means d̄ = Σ w d / W, φ̄ = Σ w φ / W, b solves C b = Σ w d φ − W d̄ φ̄
        // with C = Σ w d dᵀ − W d̄ d̄ᵀ, and a = φ̄ − b·d̄. Directions in which C vanishes
        // (the stencil spans no extent there) get b = 0 through the pseudo-inverse.
        Scalar weightSum = 0;
        Vec3 firstMoment = Vec3::Zero();
        Tensor3 secondMoment = Tensor3::Zero();
        T valueSum = zero;
        Eigen::Matrix<Scalar, 3, std::is_same_v<T, Scalar> ? 1 : 3> valueMoment;
        valueMoment.setZero();
        auto add = [&](const Vec3& y, const T& value) {
            const Vec3 d = (y - x).cwiseProduct(dirs) * rScale;
            const Scalar w = 1.0 / d.squaredNorm();
            const T v = value - reference;
            weightSum += w;
            firstMoment += w * d;
            secondMoment += (w * d) * d.transpose();
            valueSum += w * v;
            if constexpr (std::is_same_v<T, Scalar>) {
                valueMoment += (w * v) * d;
            } else {
                valueMoment += (w * d) * v.transpose();
            }
        };
        for (Label c : cells) add(C[c], field[c]);
        for (const Label* f = facesBegin; f != facesEnd; ++f) {
            add(mesh.faceCentres()[*f], field.boundaryValue(*f));
        }
        const Vec3 meanPosition = firstMoment / weightSum;
        const T meanValue = valueSum / weightSum;
        Tensor3 covariance = secondMoment - weightSum * meanPosition * meanPosition.transpose();
        decltype(valueMoment) rhs;
        if constexpr (std::is_same_v<T, Scalar>) {
            rhs = valueMoment - weightSum * meanPosition * meanValue;
        } else {
            rhs = valueMoment - weightSum * meanPosition * meanValue.transpose();
        }
        // The empty direction of a 2D mesh: b = 0 there without the general path.
        for (int k = 0; k < 3; ++k) {
            if (dirs[k] == 0) covariance(k, k) = 1.0;
        }
        const Vec3 meanTimesPseudoInverse = pseudoInverseTimes(covariance, meanPosition);
        if constexpr (std::is_same_v<T, Scalar>) {
            values[p] = reference + meanValue - meanTimesPseudoInverse.dot(rhs.col(0));
        } else {
            values[p] =
                reference + meanValue - (meanTimesPseudoInverse.transpose() * rhs).transpose();
        }
    });
    return values;
}

template ScalarList interpolateToPoints(const VolField<Scalar>&, const std::vector<char>*);
template VectorList interpolateToPoints(const VolField<Vec3>&, const std::vector<char>*);

}  // namespace keelson
