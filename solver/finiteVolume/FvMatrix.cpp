#include "solver/finiteVolume/FvMatrix.h"

#include <stdexcept>

#include "solver/linearSolvers/LinearSolver.h"
#include "solver/mesh/CellFaceGather.h"

namespace keelson {

namespace {

Scalar component(Scalar v, int)
{
    return v;
}
Scalar component(const Vec3& v, int c)
{
    return v[c];
}
void setComponent(Scalar& v, int, Scalar x)
{
    v = x;
}
void setComponent(Vec3& v, int c, Scalar x)
{
    v[c] = x;
}
Scalar componentAverage(Scalar v)
{
    return v;
}
Scalar componentAverage(const Vec3& v)
{
    return v.sum() / 3.0;
}
template <class T>
constexpr int nComponents()
{
    return std::is_same_v<T, Scalar> ? 1 : 3;
}

}  // namespace

template <class T>
FvMatrix<T>::FvMatrix(VolField<T>& field)
    : field_(&field),
      diag_(field.mesh().nCells(), 0.0),
      upper_(field.mesh().nInternalFaces(), 0.0),
      lower_(field.mesh().nInternalFaces(), 0.0),
      source_(field.mesh().nCells(), zeroValue<T>()),
      internalCoeffs_(field.mesh().nBoundaryFacesWithValues(), zeroValue<T>()),
      boundaryCoeffs_(field.mesh().nBoundaryFacesWithValues(), zeroValue<T>())
{
    // Zeroed by one thread: zeroing the 5 MB of a vector matrix on two threads took longer
    // than on one (278 us against 168 us a matrix, dam break, 36,288 cells).
}

template <class T>
void FvMatrix<T>::reset()
{
    const auto nCells = static_cast<Label>(diag_.size());
    const auto nInternal = static_cast<Label>(upper_.size());
    const auto nBoundary = static_cast<Label>(internalCoeffs_.size());
    const T zero = zeroValue<T>();
    const auto lists = [&](auto&& part) {
        part(nCells, [&](Label first, Label last) {
            for (Label i = first; i < last; ++i) {
                diag_[i] = 0.0;
                source_[i] = zero;
            }
        });
        part(nInternal, [&](Label first, Label last) {
            for (Label f = first; f < last; ++f) {
                upper_[f] = 0.0;
                lower_[f] = 0.0;
            }
        });
        part(nBoundary, [&](Label first, Label last) {
            for (Label b = first; b < last; ++b) {
                internalCoeffs_[b] = zero;
                boundaryCoeffs_[b] = zero;
            }
        });
    };
    parallelParts(nInternal, lists);
    symmetric_ = true;
}

template <class T>
FvMatrix<T>& FvMatrix<T>::operator+=(const FvMatrix& other)
{
    if (other.field_ != field_) throw std::logic_error("adding matrices of different fields");
    const auto nCells = static_cast<Label>(diag_.size());
    const auto nInternal = static_cast<Label>(upper_.size());
    const auto nBoundary = static_cast<Label>(internalCoeffs_.size());
    const auto lists = [&](auto&& part) {
        part(nCells, [&](Label first, Label last) {
            for (Label i = first; i < last; ++i) {
                diag_[i] += other.diag_[i];
                source_[i] += other.source_[i];
            }
        });
        part(nInternal, [&](Label first, Label last) {
            for (Label f = first; f < last; ++f) {
                upper_[f] += other.upper_[f];
                lower_[f] += other.lower_[f];
            }
        });
        part(nBoundary, [&](Label first, Label last) {
            for (Label b = first; b < last; ++b) {
                internalCoeffs_[b] += other.internalCoeffs_[b];
                boundaryCoeffs_[b] += other.boundaryCoeffs_[b];
            }
        });
    };
    parallelParts(nInternal, lists);
    symmetric_ = symmetric_ && other.symmetric_;
    return *this;
}

template <class T>
void FvMatrix<T>::addSource(const std::vector<T>& integratedSource)
{
    const auto n = static_cast<Label>(source_.size());
    parallelFor(n, [&](Label i) { source_[i] += integratedSource[i]; });
}

// Boundary coefficients sit on boundary faces: each cell gathers those of its own faces
// (empty patches, which carry none, are not visited), in face order as a face loop would.
template <class T>
ScalarList FvMatrix<T>::A() const
{
    const PolyMesh& m = mesh();
    const Label nInternal = m.nInternalFaces();
    const CellFaceAddressing& cellFaces = m.cellFaceAddressing();
    const ScalarList& V = m.cellVolumes();
    return forEachCell<Scalar>(m, [&](Label c) {
        Scalar a = diag_[c];
        for (Label k = cellFaces.start[c]; k < cellFaces.start[c + 1]; ++k) {
            const Label f = cellFaces.entries[k];
            if (f >= nInternal) a += componentAverage(internalCoeffs_[f - nInternal]);
        }
        return a / V[c];
    });
}

template <class T>
std::vector<T> FvMatrix<T>::H() const
{
    const PolyMesh& m = mesh();
    const auto& x = field_->internal();
    const auto& own = m.owner();
    const auto& nei = m.neighbour();
    const Label nInternal = m.nInternalFaces();
    const CellFaceAddressing& cellFaces = m.cellFaceAddressing();
    const ScalarList& V = m.cellVolumes();
    return forEachCell<T>(m, [&](Label c) {
        T h = source_[c];
        const auto onOwner = [&](Label f) {
            if (f < nInternal) {
                h -= upper_[f] * x[nei[f]];
                return;
            }
            const Label b = f - nInternal;
            h += boundaryCoeffs_[b];
            // The component-averaged part of the implicit boundary coefficient went into
            // A; the remainder acts on the current value explicitly.
            const T& ic = internalCoeffs_[b];
            for (int k = 0; k < nComponents<T>(); ++k) {
                setComponent(h, k,
                             component(h, k) +
                                 (componentAverage(ic) - component(ic, k)) * component(x[c], k));
            }
        };
        forEachCellFace(cellFaces, c, onOwner, [&](Label f) { h -= lower_[f] * x[own[f]]; });
        return T(h / V[c]);
    });
}

template <class T>
void FvMatrix<T>::setReference(Label cell, Scalar value)
{
    // Adds diag·(φ − value) = 0 weight to one row: pins the level without changing
    // the solution of a consistent singular system by more than its null space.
    source_[cell] += diag_[cell] * value * oneValue<T>();
    diag_[cell] += diag_[cell];
}

template <class T>
SolverPerformance FvMatrix<T>::solve(const LinearSolverSettings& settings,
                                     LinearSolverWorkspace* workspace)
{
    const PolyMesh& m = mesh();
    const Label nInternal = m.nInternalFaces();
    LinearSolverWorkspace local;
    LinearSolverWorkspace& w = workspace ? *workspace : local;
    CsrMatrix& csr = w.matrix(m.nCells(), m.owner(), m.neighbour(), diag_, upper_, lower_);
    LinearSolverSettings s = settings;
    if (!symmetric_ && s.method == "PCG") s.method = "PBiCGStab";

    SolverPerformance worst;
    auto& x = field_->internal();
    const CellFaceAddressing& cellFaces = m.cellFaceAddressing();
    const Label nCells = m.nCells();
    // Kept in the workspace and written in full for each component before they are read.
    ScalarList& b = w.vectors().rightHandSide;
    ScalarList& xk = w.vectors().component;
    b.resize(nCells);
    xk.resize(nCells);
    for (int k = 0; k < nComponents<T>(); ++k) {
        // Skip the component normal to a 2D mesh's empty plane.
        if constexpr (nComponents<T>() == 3) {
            if (m.solutionDirections()[k] == 0) continue;
        }
        // The boundary coefficients of each cell's own faces, in face order.
        parallelFor(nCells, [&](Label c) {
            Scalar d = diag_[c];
            Scalar bc = component(source_[c], k);
            for (Label e = cellFaces.start[c]; e < cellFaces.start[c + 1]; ++e) {
                const Label f = cellFaces.entries[e];
                if (f < nInternal) continue;
                d += component(internalCoeffs_[f - nInternal], k);
                bc += component(boundaryCoeffs_[f - nInternal], k);
            }
            csr.diagonal[c] = d;
            b[c] = bc;
            xk[c] = component(x[c], k);
        });
        SolverPerformance perf = solveLinearSystem(csr, xk, b, s, &w);
        parallelFor(nCells, [&](Label c) { setComponent(x[c], k, xk[c]); });
        if (perf.initialResidual >= worst.initialResidual) {
            worst.initialResidual = perf.initialResidual;
        }
        worst.finalResidual = std::max(worst.finalResidual, perf.finalResidual);
        worst.iterations = std::max(worst.iterations, perf.iterations);
        worst.solver = perf.solver;
    }
    worst.field = field_->name();
    worst.converged = worst.finalResidual < s.tolerance ||
                      (s.relTol > 0 && worst.finalResidual < s.relTol * worst.initialResidual);
    return worst;
}

template class FvMatrix<Scalar>;
template class FvMatrix<Vec3>;

}  // namespace keelson
