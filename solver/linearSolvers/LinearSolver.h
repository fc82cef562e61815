#pragma once
// Sparse linear solvers for the matrices of FvMatrix, in compressed-row form so rows can
// be processed in parallel and swept in order.

#include <memory>
#include <string>

#include "solver/core/Types.h"
#include "solver/linearSolvers/SolverPerformance.h"

namespace keelson {

struct LinearSolverSettings {
    std::string method = "PCG";  // "PCG" (symmetric), "PBiCGStab" (DILU), "symGaussSeidel"
    double tolerance = 1e-7;
    double relTol = 0.0;
    int maxIterations = 1000;
    int minIterations = 0;
    // PCG only: "DIC" (incomplete Cholesky) or "GAMG" (one V-cycle of aggregation
    // multigrid, AggregationMultigrid.h).
    std::string preconditioner = "DIC";
};

// A square sparse matrix in CSR form with the diagonal kept apart.
struct CsrMatrix {
    Label n = 0;
    LabelList rowStart;  // n + 1 entries
    LabelList column;    // off-diagonal columns, ascending within a row
    ScalarList value;    // off-diagonal values
    ScalarList diagonal;
    LabelList transposeEntry;  // index of entry (j, i) for entry (i, j)

    void multiply(const ScalarList& x, ScalarList& y) const;
    // y_i = (A x)_i for the rows first ≤ i < last only (y sized n already).
    void multiplyRows(const ScalarList& x, ScalarList& y, Label first, Label last) const
    {
        for (Label i = first; i < last; ++i) {
            Scalar sum = diagonal[i] * x[i];
            for (Label k = rowStart[i]; k < rowStart[i + 1]; ++k) sum += value[k] * x[column[k]];
            y[i] = sum;
        }
    }
};

// Row/column structure of an LDU matrix on a mesh, built once and reused.
struct LduAddressing {
    Label nCells = 0;
    LabelList rowStart;
    LabelList column;
    // For each CSR entry, the internal face and whether it is the face's upper (row =
    // owner) or lower (row = neighbour) coefficient.
    LabelList entryFace;
    std::vector<char> entryIsUpper;

    LduAddressing() = default;
    LduAddressing(Label nCells, const LabelList& owner, const LabelList& neighbour);
    void fill(const ScalarList& diag, const ScalarList& upper, const ScalarList& lower,
              CsrMatrix& matrix) const;
};

class AggregationMultigrid;
class GaussSeidelOrdering;

// What repeated solves of one equation on one mesh can share: the CSR addressing of the
// LDU matrix, the CSR matrix itself, and the multigrid preconditioner, which is rebuilt
// only when the coefficients differ from those it was built for. The pressure matrix of a
// PIMPLE step is the same in all its correctors (A⁻¹ is fixed for the step), so its
// hierarchy is built once a step instead of once a solve. Results are bit for bit those
// of solves without a workspace. One workspace serves one solve at a time; a copy starts
// empty.
class LinearSolverWorkspace {
public:
    LinearSolverWorkspace();
    ~LinearSolverWorkspace();
    LinearSolverWorkspace(const LinearSolverWorkspace&);
    LinearSolverWorkspace& operator=(const LinearSolverWorkspace&);

    // The CSR form of the LDU matrix (one upper and one lower coefficient per internal
    // face); the addressing is built on the first call for these owner/neighbour lists.
    CsrMatrix& matrix(Label nCells, const LabelList& owner, const LabelList& neighbour,
                      const ScalarList& diag, const ScalarList& upper, const ScalarList& lower);
    // A multigrid hierarchy for A, kept while A's structure and coefficients stay the
    // same. A must stay alive and unchanged while the hierarchy is used.
    const AggregationMultigrid& multigrid(const CsrMatrix& A);
    // How many hierarchies have been built (a measure of the reuse).
    int multigridBuilds() const { return multigridBuilds_; }
    // The Gauss–Seidel row order for A's structure (GaussSeidelOrdering.h), kept while
    // the structure stays the same.
    const GaussSeidelOrdering& gaussSeidelOrdering(const CsrMatrix& A);

    // Work vectors kept from solve to solve: a new list is zeroed by one thread, and a
    // pressure solve on the 36,288-cell dam break would zero six of them.
    struct Vectors {
        ScalarList residual, preconditioned, direction, product;  // of the iterations
        ScalarList rightHandSide, component;  // one component of b and x (FvMatrix::solve)
    };
    Vectors& vectors() { return vectors_; }

private:
    LduAddressing addressing_;
    const Label* owner_ = nullptr;
    const Label* neighbour_ = nullptr;
    CsrMatrix matrix_;
    std::unique_ptr<AggregationMultigrid> multigrid_;
    const CsrMatrix* multigridMatrix_ = nullptr;
    CsrMatrix multigridCoefficients_;  // a copy of the matrix the hierarchy was built for
    int multigridBuilds_ = 0;
    // The Gauss–Seidel order of A's rows, for symGaussSeidel and for the multigrid's finest
    // level alike: it depends on A's structure alone, which stays while the coefficients
    // change from step to step. Kept for A's row-start storage (the matrix() of this
    // workspace, whose structure changes only when matrix() rebuilds the addressing, which
    // drops it).
    std::shared_ptr<const GaussSeidelOrdering> sharedOrdering(const CsrMatrix& A);
    std::shared_ptr<const GaussSeidelOrdering> ordering_;
    const Label* orderingRowStart_ = nullptr;
    Vectors vectors_;
};

// Solves A x = b from the initial x. A workspace (optional) lends its multigrid hierarchy
// to PCG with the GAMG preconditioner and its row order to symGaussSeidel.
SolverPerformance solveLinearSystem(const CsrMatrix& A, ScalarList& x, const ScalarList& b,
                                    const LinearSolverSettings& settings,
                                    LinearSolverWorkspace* workspace = nullptr);

}  // namespace keelson
