#pragma once
// The order in which a Gauss–Seidel sweep visits the rows of a sparse matrix so that it
// runs on several threads and gives the same result, to the bit, for any number of them.
//
// Why not the natural order: each row uses the rows before it, so the sweep is serial, and
// it was the largest serial part of a two-phase step (the velocity and the α predictor
// solves). Why not a colouring of all rows (as the multigrid smoother does): the rows of
// one colour lie all over the mesh, which costs cache misses on one thread, and a
// coloured sweep converges more slowly than the natural one.
//
// Here the rows are cut into a fixed number of contiguous blocks (the count does not
// depend on the threads). A block's interior rows, coupled only to rows of the same block,
// are swept in their natural order, the blocks side by side on the threads; the rows on the
// borders between blocks are then swept colour by colour (a greedy colouring: rows of one
// colour are never coupled), each colour on all threads. Nothing a thread writes is read
// by another thread in the same phase, so the result is fixed by the ordering alone. A
// backward sweep visits the same phases in the reverse order.

#include <functional>

#include "solver/core/Types.h"
#include "solver/linearSolvers/LinearSolver.h"

namespace keelson {

class GaussSeidelOrdering {
public:
    // For the structure of A (its rowStart and column); `blocks` contiguous row blocks,
    // one (the natural order) for a matrix too small to be swept on several threads.
    explicit GaussSeidelOrdering(const CsrMatrix& A, Label blocks = 8);

    // Work on rows [first, last) done in the sweep's parallel region before the sweep
    // itself (all threads finish it first), to save a region of its own.
    using RowPhase = std::function<void(Label first, Label last)>;

    // x_i ← (b_i − Σ_j a_ij x_j) / a_ii for every row, in the forward or backward order,
    // after `before` (when given) over all rows.
    void sweep(const CsrMatrix& A, const ScalarList& b, ScalarList& x, bool forward,
               const RowPhase& before = {}) const;

    // A forward sweep from x = 0 (x is resized to A's rows): each block's rows are zeroed
    // by the thread that sweeps the block, just before it does. The same result as zeroing
    // x and then sweeping, without a pass of its own and the wait after it.
    void forwardSweepFromZero(const CsrMatrix& A, const ScalarList& b, ScalarList& x) const;

    // Whether this ordering was made for A's structure.
    bool fits(const CsrMatrix& A) const;

    Label borderRows() const { return static_cast<Label>(borderRows_.size()); }
    Label colours() const { return static_cast<Label>(colourStart_.size()) - 1; }

private:
    // The sweep; with zeroBlocksFirst, each block's rows are set to zero just before the
    // block is swept (forward only).
    void sweepRows(const CsrMatrix& A, const ScalarList& b, ScalarList& x, bool forward,
                   const RowPhase& before, bool zeroBlocksFirst) const;

    Label n_ = 0;
    Label entries_ = 0;
    LabelList blockStart_;                    // block k holds rows [blockStart_[k], blockStart_[k + 1])
    LabelList interiorStart_, interiorRows_;  // per block, its interior rows ascending
    LabelList colourStart_, borderRows_;      // the border rows grouped by colour
};

// A greedy colouring of `rows` of A (each takes the smallest colour none of its coupled
// rows among `rows` has): the rows grouped by colour into `grouped`, colour c being
// grouped[colourStart[c] .. colourStart[c + 1]).
void colourRows(const CsrMatrix& A, const LabelList& rows, LabelList& colourStart,
                LabelList& grouped);

}  // namespace keelson
