#include "solver/finiteVolume/FvMatrix.h"

#include <stdexcept>

#include "solver/linearSolvers/LinearSolver.h"

namespace keelson {

namespace {

Scalar component(Scalar v, int) { return v; }
Scalar component(const Vec3& v, int c) { return v[c]; }
void setComponent(Scalar& v, int, Scalar x) { v = x; }
void setComponent(Vec3& v, int c, Scalar x) { v[c] = x; }
Scalar componentAverage(Scalar v) { return v; }
Scalar componentAverage(const Vec3& v) { return v.sum() / 3.0; }
template <class T>
constexpr int nComponents() { return std::is_same_v<T, Scalar> ? 1 : 3; }

}  // namespace

template <class T>
FvMatrix<T>::FvMatrix(VolField<T>& field)
    : field_(&field),
      diag_(field.mesh().nCells(), 0.0),
      upper_(field.mesh().nInternalFaces(), 0.0),
      lower_(field.mesh().nInternalFaces(), 0.0),
      source_(field.mesh().nCells(), zeroValue<T>()),
      internalCoeffs_(field.mesh().nFaces() - field.mesh().nInternalFaces(), zeroValue<T>()),
      boundaryCoeffs_(field.mesh().nFaces() - field.mesh().nInternalFaces(), zeroValue<T>())
{
}

template <class T>
FvMatrix<T>& FvMatrix<T>::operator+=(const FvMatrix& other)
{
    if (other.field_ != field_) throw std::logic_error("adding matrices of different fields");
    for (std::size_t i = 0; i < diag_.size(); ++i) {
        diag_[i] += other.diag_[i];
        source_[i] += other.source_[i];
    }
    for (std::size_t f = 0; f < upper_.size(); ++f) {
        upper_[f] += other.upper_[f];
        lower_[f] += other.lower_[f];
    }
    for (std::size_t b = 0; b < internalCoeffs_.size(); ++b) {
        internalCoeffs_[b] += other.internalCoeffs_[b];
        boundaryCoeffs_[b] += other.boundaryCoeffs_[b];
    }
    symmetric_ = symmetric_ && other.symmetric_;
    return *this;
}

template <class T>
void FvMatrix<T>::addSource(const std::vector<T>& integratedSource)
{
    for (std::size_t i = 0; i < source_.size(); ++i) source_[i] += integratedSource[i];
}

template <class T>
ScalarList FvMatrix<T>::A() const
{
    const PolyMesh& m = mesh();
    ScalarList a(diag_);
    const Label nInternal = m.nInternalFaces();
    for (Label f = nInternal; f < m.nFaces(); ++f) {
        a[m.owner()[f]] += componentAverage(internalCoeffs_[f - nInternal]);
    }
    const ScalarList& V = m.cellVolumes();
    for (Label c = 0; c < m.nCells(); ++c) a[c] /= V[c];
    return a;
}

template <class T>
std::vector<T> FvMatrix<T>::H() const
{
    const PolyMesh& m = mesh();
    const auto& x = field_->internal();
    std::vector<T> h(source_);
    const auto& own = m.owner();
    const auto& nei = m.neighbour();
    for (Label f = 0; f < m.nInternalFaces(); ++f) {
        h[own[f]] -= upper_[f] * x[nei[f]];
        h[nei[f]] -= lower_[f] * x[own[f]];
    }
    const Label nInternal = m.nInternalFaces();
    for (Label f = nInternal; f < m.nFaces(); ++f) {
        const Label b = f - nInternal;
        const Label c = own[f];
        h[c] += boundaryCoeffs_[b];
        // The component-averaged part of the implicit boundary coefficient went into A;
        // the remainder acts on the current value explicitly.
        const T& ic = internalCoeffs_[b];
        for (int k = 0; k < nComponents<T>(); ++k) {
            setComponent(h[c], k,
                         component(h[c], k) +
                             (componentAverage(ic) - component(ic, k)) * component(x[c], k));
        }
    }
    const ScalarList& V = m.cellVolumes();
    for (Label c = 0; c < m.nCells(); ++c) h[c] /= V[c];
    return h;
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
SolverPerformance FvMatrix<T>::solve(const LinearSolverSettings& settings)
{
    const PolyMesh& m = mesh();
    const Label nInternal = m.nInternalFaces();
    const LduAddressing addressing(m.nCells(), m.owner(), m.neighbour());
    CsrMatrix csr;
    addressing.fill(diag_, upper_, lower_, csr);
    LinearSolverSettings s = settings;
    if (!symmetric_ && s.method == "PCG") s.method = "PBiCGStab";

    SolverPerformance worst;
    auto& x = field_->internal();
    for (int k = 0; k < nComponents<T>(); ++k) {
        // Skip the component normal to a 2D mesh's empty plane.
        if constexpr (nComponents<T>() == 3) {
            if (m.solutionDirections()[k] == 0) continue;
        }
        ScalarList diagK = diag_;
        ScalarList b(m.nCells()), xk(m.nCells());
        for (Label c = 0; c < m.nCells(); ++c) {
            b[c] = component(source_[c], k);
            xk[c] = component(x[c], k);
        }
        for (Label f = nInternal; f < m.nFaces(); ++f) {
            const Label bf = f - nInternal;
            diagK[m.owner()[f]] += component(internalCoeffs_[bf], k);
            b[m.owner()[f]] += component(boundaryCoeffs_[bf], k);
        }
        csr.diagonal = diagK;
        SolverPerformance perf = solveLinearSystem(csr, xk, b, s);
        for (Label c = 0; c < m.nCells(); ++c) setComponent(x[c], k, xk[c]);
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
