#include "solver/linearSolvers/LinearSolver.h"

#include <cmath>
#include <numeric>
#include <optional>
#include <stdexcept>

#include "solver/core/ParallelLoops.h"
#include "solver/linearSolvers/AggregationMultigrid.h"
#include "solver/linearSolvers/GaussSeidelOrdering.h"

namespace keelson {

namespace {

// Whether a and b have the same rows and columns, and the same coefficients, compared by
// all threads (the multigrid checks both every solve).
bool sameStructure(const CsrMatrix& a, const CsrMatrix& b)
{
    return a.n == b.n && equalInParallel(a.column, b.column) &&
           equalInParallel(a.rowStart, b.rowStart);
}

bool sameCoefficients(const CsrMatrix& a, const CsrMatrix& b)
{
    return equalInParallel(a.value, b.value) && equalInParallel(a.diagonal, b.diagonal);
}

// to = the coefficients of from, and with `structure` its rows and columns too, copied by
// all threads.
void copyMatrixCoefficients(const CsrMatrix& from, CsrMatrix& to, bool structure)
{
    if (structure) {
        to.n = from.n;
        assignInParallel(to.rowStart, from.rowStart);
        assignInParallel(to.column, from.column);
    }
    assignInParallel(to.value, from.value);
    assignInParallel(to.diagonal, from.diagonal);
}

}  // namespace

void CsrMatrix::multiply(const ScalarList& x, ScalarList& y) const
{
    y.resize(n);
    parallelRanges(n, [&](Label first, Label last) { multiplyRows(x, y, first, last); });
}

LduAddressing::LduAddressing(Label cells, const LabelList& owner, const LabelList& neighbour)
    : nCells(cells)
{
    const Label nInternal = static_cast<Label>(neighbour.size());
    LabelList count(nCells + 1, 0);
    for (Label f = 0; f < nInternal; ++f) {
        ++count[owner[f] + 1];
        ++count[neighbour[f] + 1];
    }
    rowStart.assign(nCells + 1, 0);
    for (Label i = 0; i < nCells; ++i) rowStart[i + 1] = rowStart[i] + count[i + 1];
    column.assign(rowStart[nCells], 0);
    entryFace.assign(rowStart[nCells], 0);
    entryIsUpper.assign(rowStart[nCells], 0);
    // Faces are in upper-triangular order, so filling rows face by face, lower entries
    // (column = owner < row) first, keeps each row's columns ascending.
    LabelList next(rowStart.begin(), rowStart.end() - 1);
    for (Label f = 0; f < nInternal; ++f) {
        const Label k = next[neighbour[f]]++;
        column[k] = owner[f];
        entryFace[k] = f;
        entryIsUpper[k] = 0;
    }
    for (Label f = 0; f < nInternal; ++f) {
        const Label k = next[owner[f]]++;
        column[k] = neighbour[f];
        entryFace[k] = f;
        entryIsUpper[k] = 1;
    }
}

void LduAddressing::fill(const ScalarList& diag, const ScalarList& upper, const ScalarList& lower,
                         CsrMatrix& matrix) const
{
    matrix.n = nCells;
    if (matrix.rowStart.size() != rowStart.size()) {
        matrix.rowStart = rowStart;
        matrix.column = column;
        // Partner entries: the upper and lower entries of the same face.
        LabelList upperEntry(upper.size()), lowerEntry(upper.size());
        for (std::size_t k = 0; k < column.size(); ++k) {
            (entryIsUpper[k] ? upperEntry : lowerEntry)[entryFace[k]] = static_cast<Label>(k);
        }
        matrix.transposeEntry.resize(column.size());
        for (std::size_t k = 0; k < column.size(); ++k) {
            const Label f = entryFace[k];
            matrix.transposeEntry[k] = entryIsUpper[k] ? lowerEntry[f] : upperEntry[f];
        }
    }
    assignInParallel(matrix.diagonal, diag);
    matrix.value.resize(column.size());
    const auto nEntries = static_cast<Label>(column.size());
    parallelFor(nEntries, [&](Label k) {
        matrix.value[k] = entryIsUpper[k] ? upper[entryFace[k]] : lower[entryFace[k]];
    });
}

namespace {

Scalar sumMagnitude(const ScalarList& v)
{
    return parallelSum(static_cast<Label>(v.size()), [&](Label i) { return std::abs(v[i]); });
}

// r = b − q, element by element.
void difference(const ScalarList& b, const ScalarList& q, ScalarList& r)
{
    const auto n = static_cast<Label>(b.size());
    r.resize(b.size());
    parallelFor(n, [&](Label i) { r[i] = b[i] - q[i]; });
}

// OpenFOAM-style normalisation factor, so residuals are independent of the scale of the
// equation and of the level of the solution.
Scalar normFactor(const CsrMatrix& A, const ScalarList& x, const ScalarList& b,
                  const ScalarList& Ax)
{
    const Label n = A.n;
    const Scalar sumX = parallelSum(n, [&](Label i) { return x[i]; });
    const Scalar mean = n > 0 ? sumX / n : 0;
    // Row i of A times the uniform field of the mean, summed as CsrMatrix::multiply sums it
    // (the same value to the bit) but without storing the product.
    const Scalar s = parallelSum(n, [&](Label i) {
        Scalar rowSum = A.diagonal[i] * mean;
        for (Label k = A.rowStart[i]; k < A.rowStart[i + 1]; ++k) rowSum += A.value[k] * mean;
        return std::abs(Ax[i] - rowSum) + std::abs(b[i] - rowSum);
    });
    return s + 1e-20;
}

// Diagonal incomplete factorisation: the DIC preconditioner for symmetric matrices and
// DILU for asymmetric ones, M = (D* + L) D*⁻¹ (D* + U). Only D* is stored.
ScalarList incompleteDiagonal(const CsrMatrix& A)
{
    ScalarList rD(A.diagonal);
    for (Label i = 0; i < A.n; ++i) {
        for (Label k = A.rowStart[i]; k < A.rowStart[i + 1]; ++k) {
            const Label j = A.column[k];
            if (j >= i) break;
            rD[i] -= A.value[k] * A.value[A.transposeEntry[k]] / rD[j];
        }
    }
    for (Scalar& d : rD) d = 1.0 / d;
    return rD;
}

void applyIncompletePreconditioner(const CsrMatrix& A, const ScalarList& rD, const ScalarList& r,
                                   ScalarList& z)
{
    z.resize(A.n);
    for (Label i = 0; i < A.n; ++i) {
        Scalar s = r[i];
        for (Label k = A.rowStart[i]; k < A.rowStart[i + 1]; ++k) {
            const Label j = A.column[k];
            if (j >= i) break;
            s -= A.value[k] * z[j];
        }
        z[i] = rD[i] * s;
    }
    for (Label i = A.n - 1; i >= 0; --i) {
        Scalar s = 0;
        for (Label k = A.rowStart[i + 1] - 1; k >= A.rowStart[i]; --k) {
            const Label j = A.column[k];
            if (j <= i) break;
            s += A.value[k] * z[j];
        }
        z[i] -= rD[i] * s;
    }
}

Scalar dot(const ScalarList& a, const ScalarList& b)
{
    return parallelSum(static_cast<Label>(a.size()), [&](Label i) { return a[i] * b[i]; });
}

bool converged(const SolverPerformance& perf, const LinearSolverSettings& settings)
{
    return perf.finalResidual < settings.tolerance ||
           (settings.relTol > 0 && perf.finalResidual < settings.relTol * perf.initialResidual);
}

SolverPerformance preconditionedConjugateGradient(const CsrMatrix& A, ScalarList& x,
                                                  const ScalarList& b,
                                                  const LinearSolverSettings& settings,
                                                  LinearSolverWorkspace* workspace)
{
    SolverPerformance perf;
    perf.solver = "PCG";
    const Label n = A.n;
    LinearSolverWorkspace::Vectors own;
    LinearSolverWorkspace::Vectors& kept = workspace ? workspace->vectors() : own;
    // Each is written in full before it is read.
    ScalarList& r = kept.residual;
    ScalarList& z = kept.preconditioned;
    ScalarList& p = kept.direction;
    ScalarList& q = kept.product;
    r.resize(n);
    z.resize(n);
    p.resize(n);
    q.resize(n);
    A.multiply(x, q);
    const Scalar norm = normFactor(A, x, b, q);
    difference(b, q, r);
    perf.initialResidual = perf.finalResidual = sumMagnitude(r) / norm;
    if (perf.finalResidual < settings.tolerance && settings.minIterations == 0) {
        perf.converged = true;
        return perf;
    }
    std::optional<AggregationMultigrid> ownMultigrid;
    const AggregationMultigrid* multigrid = nullptr;
    ScalarList rD;
    if (settings.preconditioner == "GAMG") {
        multigrid = workspace ? &workspace->multigrid(A) : &ownMultigrid.emplace(A);
    } else if (settings.preconditioner == "DIC") {
        rD = incompleteDiagonal(A);
    } else {
        throw std::invalid_argument("unknown preconditioner '" + settings.preconditioner +
                                    "' (valid: DIC, GAMG)");
    }
    Scalar rzOld = 0;
    while (perf.iterations < settings.maxIterations) {
        if (multigrid) {
            multigrid->apply(r, z);
        } else {
            applyIncompletePreconditioner(A, rD, r, z);
        }
        const Scalar rz = dot(r, z);
        const bool first = perf.iterations == 0;
        const Scalar beta = first ? 0 : rz / rzOld;
        rzOld = rz;
        // The new direction, its product and p·q in one region (each step waits for the
        // one before on all threads), then the update and |r| in another.
        BlockSums pqSums(n, [&](Label i) { return p[i] * q[i]; });
        parallelPhases(n, [&](auto&& phase) {
            phase(n, [&](Label from, Label to) {
                for (Label i = from; i < to; ++i) p[i] = first ? z[i] : z[i] + beta * p[i];
            });
            phase(n, [&](Label from, Label to) { A.multiplyRows(p, q, from, to); });
            phase(
                pqSums.blockCount(), [&](Label from, Label to) { pqSums.blocks(from, to); },
                kSumBlock);
        });
        const Scalar pq = pqSums.total();
        if (pq == 0) break;
        const Scalar alpha = rz / pq;
        BlockSums residualSums(n, [&](Label i) { return std::abs(r[i]); });
        parallelPhases(n, [&](auto&& phase) {
            phase(n, [&](Label from, Label to) {
                for (Label i = from; i < to; ++i) {
                    x[i] += alpha * p[i];
                    r[i] -= alpha * q[i];
                }
            });
            phase(
                residualSums.blockCount(),
                [&](Label from, Label to) { residualSums.blocks(from, to); }, kSumBlock);
        });
        ++perf.iterations;
        perf.finalResidual = residualSums.total() / norm;
        if (perf.iterations >= settings.minIterations && converged(perf, settings)) break;
    }
    perf.converged = converged(perf, settings);
    return perf;
}

SolverPerformance biConjugateGradientStabilised(const CsrMatrix& A, ScalarList& x,
                                                const ScalarList& b,
                                                const LinearSolverSettings& settings)
{
    SolverPerformance perf;
    perf.solver = "PBiCGStab";
    const Label n = A.n;
    ScalarList r(n), r0(n), p(n, 0.0), v(n, 0.0), y(n), s(n), zs(n), t(n);
    A.multiply(x, t);
    const Scalar norm = normFactor(A, x, b, t);
    difference(b, t, r);
    perf.initialResidual = perf.finalResidual = sumMagnitude(r) / norm;
    if (perf.finalResidual < settings.tolerance && settings.minIterations == 0) {
        perf.converged = true;
        return perf;
    }
    const ScalarList rD = incompleteDiagonal(A);
    r0 = r;
    Scalar rho = 1, alpha = 1, omega = 1;
    while (perf.iterations < settings.maxIterations) {
        const Scalar rhoNew = dot(r0, r);
        if (rhoNew == 0) break;
        const Scalar beta = (rhoNew / rho) * (alpha / omega);
        rho = rhoNew;
        parallelFor(n, [&](Label i) { p[i] = r[i] + beta * (p[i] - omega * v[i]); });
        applyIncompletePreconditioner(A, rD, p, y);
        A.multiply(y, v);
        const Scalar r0v = dot(r0, v);
        if (r0v == 0) break;
        alpha = rho / r0v;
        parallelFor(n, [&](Label i) { s[i] = r[i] - alpha * v[i]; });
        ++perf.iterations;
        perf.finalResidual = sumMagnitude(s) / norm;
        if (perf.iterations >= settings.minIterations && converged(perf, settings)) {
            parallelFor(n, [&](Label i) { x[i] += alpha * y[i]; });
            break;
        }
        applyIncompletePreconditioner(A, rD, s, zs);
        A.multiply(zs, t);
        const Scalar tt = dot(t, t);
        omega = tt > 0 ? dot(t, s) / tt : 0;
        parallelFor(n, [&](Label i) {
            x[i] += alpha * y[i] + omega * zs[i];
            r[i] = s[i] - omega * t[i];
        });
        perf.finalResidual = sumMagnitude(r) / norm;
        if (perf.iterations >= settings.minIterations && converged(perf, settings)) break;
        if (omega == 0) break;
    }
    perf.converged = converged(perf, settings);
    return perf;
}

SolverPerformance symmetricGaussSeidel(const CsrMatrix& A, ScalarList& x, const ScalarList& b,
                                       const LinearSolverSettings& settings,
                                       const GaussSeidelOrdering& ordering,
                                       LinearSolverWorkspace::Vectors& kept)
{
    SolverPerformance perf;
    perf.solver = "symGaussSeidel";
    const Label n = A.n;
    // Both are written in full before they are read.
    ScalarList& Ax = kept.product;
    ScalarList& r = kept.residual;
    Ax.resize(n);
    r.resize(n);
    A.multiply(x, Ax);
    const Scalar norm = normFactor(A, x, b, Ax);
    difference(b, Ax, r);
    perf.initialResidual = perf.finalResidual = sumMagnitude(r) / norm;
    while (perf.iterations < settings.maxIterations &&
           (perf.iterations < settings.minIterations || !converged(perf, settings))) {
        ordering.sweep(A, b, x, true);
        ordering.sweep(A, b, x, false);
        ++perf.iterations;
        // The residual and |r| in one region.
        BlockSums residualSums(n, [&](Label i) { return std::abs(r[i]); });
        parallelPhases(n, [&](auto&& phase) {
            phase(n, [&](Label from, Label to) {
                A.multiplyRows(x, Ax, from, to);
                for (Label i = from; i < to; ++i) r[i] = b[i] - Ax[i];
            });
            phase(
                residualSums.blockCount(),
                [&](Label from, Label to) { residualSums.blocks(from, to); }, kSumBlock);
        });
        perf.finalResidual = residualSums.total() / norm;
    }
    perf.converged = converged(perf, settings);
    return perf;
}

}  // namespace

LinearSolverWorkspace::LinearSolverWorkspace() = default;
LinearSolverWorkspace::~LinearSolverWorkspace() = default;
LinearSolverWorkspace::LinearSolverWorkspace(const LinearSolverWorkspace&) {}

LinearSolverWorkspace& LinearSolverWorkspace::operator=(const LinearSolverWorkspace& other)
{
    if (this == &other) return *this;
    addressing_ = LduAddressing();
    owner_ = neighbour_ = nullptr;
    matrix_ = CsrMatrix();
    multigrid_.reset();
    multigridMatrix_ = nullptr;
    multigridCoefficients_ = CsrMatrix();
    ordering_.reset();
    orderingRowStart_ = nullptr;
    vectors_ = Vectors();
    return *this;
}

CsrMatrix& LinearSolverWorkspace::matrix(Label nCells, const LabelList& owner,
                                         const LabelList& neighbour, const ScalarList& diag,
                                         const ScalarList& upper, const ScalarList& lower)
{
    if (addressing_.nCells != nCells || owner_ != owner.data() || neighbour_ != neighbour.data() ||
        addressing_.entryFace.size() != 2 * neighbour.size()) {
        addressing_ = LduAddressing(nCells, owner, neighbour);
        owner_ = owner.data();
        neighbour_ = neighbour.data();
        matrix_ = CsrMatrix();
        ordering_.reset();
    }
    addressing_.fill(diag, upper, lower, matrix_);
    return matrix_;
}

const AggregationMultigrid& LinearSolverWorkspace::multigrid(const CsrMatrix& A)
{
    // The matrix a hierarchy was made for is known by its copy: A may be the same object
    // with other contents (matrix() refills its own).
    const bool knownStructure =
        multigrid_ && multigridMatrix_ == &A && sameStructure(multigridCoefficients_, A);
    if (knownStructure && sameCoefficients(multigridCoefficients_, A)) return *multigrid_;
    // New coefficients on the same structure keep the aggregates of the first build (as
    // GAMG's agglomeration in OpenFOAM stays with the mesh). Measured (session 17, the
    // monitors' pressure iterations): the 36,288-cell dam break to 0.2 s took 4,640
    // iterations against 5,170 with aggregates built anew every step, and 17-19 % less
    // time on one thread, 7 % on two; floatingBox and floatingSphereWedge to 1 s on two
    // threads took 9 % and 5 % more iterations and 14 % and 10 % less time (no more
    // iterations a step in the last quarter of the run than over all of it).
    if (knownStructure) {
        multigrid_->refresh(A);
        ++multigridRefreshes_;
    } else {
        multigrid_ = std::make_unique<AggregationMultigrid>(A, 200, sharedOrdering(A));
        multigridMatrix_ = &A;
        ++multigridBuilds_;
    }
    // A refresh kept the structure, which the copy holds already.
    copyMatrixCoefficients(A, multigridCoefficients_, !knownStructure);
    return *multigrid_;
}

std::shared_ptr<const GaussSeidelOrdering> LinearSolverWorkspace::sharedOrdering(const CsrMatrix& A)
{
    if (!ordering_ || orderingRowStart_ != A.rowStart.data() || !ordering_->fits(A)) {
        ordering_ = std::make_shared<GaussSeidelOrdering>(A);
        orderingRowStart_ = A.rowStart.data();
    }
    return ordering_;
}

const GaussSeidelOrdering& LinearSolverWorkspace::gaussSeidelOrdering(const CsrMatrix& A)
{
    return *sharedOrdering(A);
}

SolverPerformance solveLinearSystem(const CsrMatrix& A, ScalarList& x, const ScalarList& b,
                                    const LinearSolverSettings& settings,
                                    LinearSolverWorkspace* workspace)
{
    if (settings.method == "PCG") {
        return preconditionedConjugateGradient(A, x, b, settings, workspace);
    }
    if (settings.method == "PBiCGStab") return biConjugateGradientStabilised(A, x, b, settings);
    if (settings.method == "symGaussSeidel") {
        if (workspace) {
            return symmetricGaussSeidel(A, x, b, settings, workspace->gaussSeidelOrdering(A),
                                        workspace->vectors());
        }
        LinearSolverWorkspace::Vectors own;
        return symmetricGaussSeidel(A, x, b, settings, GaussSeidelOrdering(A), own);
    }
    throw std::invalid_argument("unknown linear solver '" + settings.method +
                                "' (valid: PCG, PBiCGStab, symGaussSeidel)");
}

}  // namespace keelson
