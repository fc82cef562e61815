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
// LDU matrix, the CSR matrix itself, and the multigrid preconditioner. The hierarchy is
// built (aggregates and all) for the first matrix of a structure and only refreshed
// (AggregationMultigrid::refresh: new coarse coefficients on the same aggregates) when
// the coefficients change, as they do from one PIMPLE step to the next; the pressure
// matrix is the same in all correctors of a step (A⁻¹ is fixed for the step), which
// reuse the hierarchy as it stands. So solves through a workspace agree with solves
// without one to the solver's tolerance, and to the bit while no refresh has happened.
// One workspace serves one solve at a time; a copy starts empty.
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
    // A multigrid hierarchy for A: kept as it is while A's coefficients stay the same,
    // refreshed when only they change, built anew for another matrix or structure. A must
    // stay alive and unchanged while the hierarchy is used.
    const AggregationMultigrid& multigrid(const CsrMatrix& A);
    // How many hierarchies have been built, and refreshed for new coefficients (a measure
    // of the reuse).
    int multigridBuilds() const { return multigridBuilds_; }
    int multigridRefreshes() const { return multigridRefreshes_; }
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
    CsrMatrix multigridCoefficients_;  // a copy of the matrix the hierarchy was made for
    int multigridBuilds_ = 0;
    int multigridRefreshes_ = 0;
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
