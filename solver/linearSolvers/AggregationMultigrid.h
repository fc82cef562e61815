#pragma once
// Algebraic multigrid by pairwise aggregation, as the preconditioner of the conjugate-
// gradient pressure solve (issue 3: "PCG with a strong preconditioner for pressure").
//
// Why: the incomplete-Cholesky (DIC) preconditioner leaves the iteration count growing with
// the number of cells (about 50 per p_rgh solve on the 36,288-cell dam break), because it
// only smooths the error locally; a multigrid cycle also removes its smooth, long-wave
// part on coarser levels, so the count stays nearly flat as the mesh is refined.
//
// Setup (once for a matrix structure, LinearSolverWorkspace; refresh() then takes new
// coefficients on the same aggregates): on each level, cells are paired with the free
// neighbour they are most strongly coupled to (the most negative off-diagonal
// coefficient), twice in a row, so a coarse cell gathers about four fine ones; a cell
// without a free neighbour joins the aggregate of its strongest neighbour. The coarse
// matrix is the Galerkin product P^T A P for the piecewise-constant prolongation P (the
// sums of the coefficients between aggregates), so it stays symmetric and keeps the
// matrix's row sums. Levels are added until at most `coarsestSize` cells remain, which
// are solved exactly (dense Cholesky).
//
// apply() is one V-cycle from a zero guess: a forward Gauss–Seidel sweep, the coarse-level
// correction (over-corrected by a fixed factor, see the .cpp), a backward sweep. The sweeps
// visit each level's rows in a GaussSeidelOrdering: natural order within fixed row blocks
// swept side by side, then the rows on the blocks' borders colour by colour, so that the
// result is the same for any number of threads (levels small enough for one thread keep
// the natural order). Forward before and backward after make the cycle a symmetric
// positive-definite operator, as the conjugate-gradient method needs.

#include <memory>
#include <vector>

#include <Eigen/Dense>

#include "solver/core/Types.h"
#include "solver/linearSolvers/GaussSeidelOrdering.h"
#include "solver/linearSolvers/LinearSolver.h"

namespace keelson {

class AggregationMultigrid {
public:
    // `A` must outlive this object (the finest level refers to it). Symmetric, with
    // positive diagonal (an M-matrix, as the p_rgh Laplacian is).
    // `fineOrdering`, when given, is the Gauss–Seidel order of A's rows (made for A's
    // structure), which a caller solving many systems of one structure can keep: the
    // finest level's ordering is the costliest part of the setup that depends on the
    // structure alone.
    explicit AggregationMultigrid(const CsrMatrix& A, Label coarsestSize = 200,
                                  std::shared_ptr<const GaussSeidelOrdering> fineOrdering = {});

    // The same aggregates and coarse structure for new coefficients: `A` must have the
    // structure of the matrix the hierarchy was built for (the same rows and columns; a
    // different row or entry count is refused) and takes its place (it must outlive this
    // object). Only the coarse coefficients (the Galerkin sums, by all threads) and the
    // coarsest level's factorisation are computed again, none of the aggregation, member
    // lists and Gauss–Seidel orderings, which are most of a build and run on one thread.
    // Aggregates chosen from older coefficients may couple less strongly than fresh ones
    // would, so a cycle may do a little less (LinearSolverWorkspace.cpp gives what was
    // measured). The result does not depend on the number of threads.
    void refresh(const CsrMatrix& A);

    // z = M^{-1} r by one symmetric V-cycle.
    void apply(const ScalarList& r, ScalarList& z) const;

    int levelCount() const { return static_cast<int>(levels_.size()); }
    Label cellsOnLevel(int level) const;

private:
    struct Level {
        std::unique_ptr<CsrMatrix> owned;  // null on the finest level
        const CsrMatrix* A = nullptr;
        LabelList aggregate;             // cell -> cell of the next level (empty on the coarsest)
        LabelList memberStart, members;  // the cells of each next-level cell, ascending
        // Where each off-diagonal entry of A is summed on the next level: an index into its
        // values, or kIntoDiagonal (both cells in one aggregate).
        LabelList coarseEntry;
        std::shared_ptr<const GaussSeidelOrdering> smoother;  // the Gauss–Seidel order of A's rows
        mutable ScalarList x, b, r;  // x and b empty on the finest level (apply's r and z)
    };
    // One V-cycle on `level` from a zero guess: x ≈ A⁻¹ b.
    void cycle(std::size_t level, const ScalarList& b, ScalarList& x) const;
    // The coarsest level's dense factorisation, from its matrix.
    void factoriseCoarsest();

    static constexpr Label kIntoDiagonal = -1;

    std::size_t fineEntries_ = 0;  // the off-diagonal entries of the matrix built for

    std::vector<Level> levels_;
    Eigen::LLT<Eigen::MatrixXd> coarsest_;
    Eigen::LDLT<Eigen::MatrixXd> coarsestSemidefinite_;  // when Cholesky fails (singular)
    bool useSemidefinite_ = false;
};

}  // namespace keelson
