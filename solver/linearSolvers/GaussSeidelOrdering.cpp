#include "solver/linearSolvers/GaussSeidelOrdering.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "solver/core/ParallelLoops.h"

namespace keelson {

namespace {

// Matrices smaller than this are swept by one thread: starting threads costs more.
constexpr Label kParallelRows = 4096;

// In the natural order each row needs the row just before it, so the rows form one chain
// of dependent operations. The reciprocal of the diagonal does not depend on x and is
// worked out ahead; dividing s itself would put a division's latency (several times a
// multiplication's) on the chain of every row.
inline void relaxRow(const CsrMatrix& A, const ScalarList& b, ScalarList& x, Label i)
{
    const Scalar inverseDiagonal = 1.0 / A.diagonal[i];
    Scalar s = b[i];
    for (Label k = A.rowStart[i]; k < A.rowStart[i + 1]; ++k) s -= A.value[k] * x[A.column[k]];
    x[i] = s * inverseDiagonal;
}

}  // namespace

void colourRows(const CsrMatrix& A, const LabelList& rows, LabelList& colourStart,
                LabelList& grouped)
{
    LabelList colour(A.n, -1);
    std::vector<char> taken;
    Label nColours = 0;
    for (Label i : rows) {
        taken.assign(static_cast<std::size_t>(nColours) + 1, 0);
        for (Label k = A.rowStart[i]; k < A.rowStart[i + 1]; ++k) {
            const Label c = colour[A.column[k]];
            if (c >= 0) taken[static_cast<std::size_t>(c)] = 1;
        }
        Label c = 0;
        while (taken[static_cast<std::size_t>(c)]) ++c;
        colour[i] = c;
        nColours = std::max(nColours, c + 1);
    }
    colourStart.assign(nColours + 1, 0);
    for (Label i : rows) ++colourStart[colour[i] + 1];
    for (Label c = 0; c < nColours; ++c) colourStart[c + 1] += colourStart[c];
    grouped.resize(rows.size());
    LabelList next(colourStart.begin(), colourStart.end() - 1);
    for (Label i : rows) grouped[next[colour[i]]++] = i;
}

GaussSeidelOrdering::GaussSeidelOrdering(const CsrMatrix& A, Label blocks)
    : n_(A.n), entries_(static_cast<Label>(A.column.size()))
{
    if (blocks < 1) {
        throw std::invalid_argument("GaussSeidelOrdering: " + std::to_string(blocks) +
                                    " blocks (at least 1)");
    }
    // A matrix swept by one thread keeps the natural order (one block, no border rows):
    // the order Gauss–Seidel converges fastest in on these matrices.
    if (A.n <= kParallelRows) blocks = 1;
    auto blockOf = [&](Label row) {
        return static_cast<Label>(static_cast<long long>(row) * blocks / std::max<Label>(A.n, 1));
    };
    blockStart_.assign(blocks + 1, 0);
    interiorStart_.assign(blocks + 1, 0);
    interiorRows_.clear();
    interiorRows_.reserve(A.n);
    LabelList border;
    // Rows ascend, and so do their blocks: the interior rows come out grouped by block.
    for (Label i = 0; i < A.n; ++i) {
        const Label own = blockOf(i);
        ++blockStart_[own + 1];
        bool interior = true;
        for (Label k = A.rowStart[i]; k < A.rowStart[i + 1] && interior; ++k) {
            interior = blockOf(A.column[k]) == own;
        }
        if (interior) {
            interiorRows_.push_back(i);
            ++interiorStart_[own + 1];
        } else {
            border.push_back(i);
        }
    }
    for (Label blk = 0; blk < blocks; ++blk) {
        blockStart_[blk + 1] += blockStart_[blk];
        interiorStart_[blk + 1] += interiorStart_[blk];
    }
    colourRows(A, border, colourStart_, borderRows_);
}

bool GaussSeidelOrdering::fits(const CsrMatrix& A) const
{
    return A.n == n_ && static_cast<Label>(A.column.size()) == entries_;
}

void GaussSeidelOrdering::sweep(const CsrMatrix& A, const ScalarList& b, ScalarList& x,
                                bool forward, const RowPhase& before) const
{
    sweepRows(A, b, x, forward, before, false);
}

void GaussSeidelOrdering::forwardSweepFromZero(const CsrMatrix& A, const ScalarList& b,
                                               ScalarList& x) const
{
    x.resize(static_cast<std::size_t>(A.n));
    sweepRows(A, b, x, true, {}, true);
}

void GaussSeidelOrdering::sweepRows(const CsrMatrix& A, const ScalarList& b, ScalarList& x,
                                    bool forward, const RowPhase& before,
                                    bool zeroBlocksFirst) const
{
    if (!fits(A)) {
        throw std::invalid_argument("GaussSeidelOrdering: made for " + std::to_string(n_) +
                                    " rows, used on " + std::to_string(A.n));
    }
    const auto nBlocks = static_cast<Label>(interiorStart_.size()) - 1;
    const Label nColours = colours();
    auto interiorBlocks = [&](Label first, Label last) {
        for (Label blk = first; blk < last; ++blk) {
            // A block's interior rows read only rows of the block, and the border rows
            // come after every block: zeroed here, no row is read before it is zero.
            if (zeroBlocksFirst) {
                std::fill(x.begin() + blockStart_[blk], x.begin() + blockStart_[blk + 1], 0.0);
            }
            if (forward) {
                for (Label m = interiorStart_[blk]; m < interiorStart_[blk + 1]; ++m) {
                    relaxRow(A, b, x, interiorRows_[m]);
                }
            } else {
                for (Label m = interiorStart_[blk + 1] - 1; m >= interiorStart_[blk]; --m) {
                    relaxRow(A, b, x, interiorRows_[m]);
                }
            }
        }
    };
    auto borderColour = [&](Label c, Label first, Label last) {
        for (Label m = colourStart_[c] + first; m < colourStart_[c] + last; ++m) {
            relaxRow(A, b, x, borderRows_[m]);
        }
    };
    if (A.n <= kParallelRows || !shareOut(A.n)) {
        if (before) before(0, A.n);
        if (forward) interiorBlocks(0, nBlocks);
        for (Label n = 0; n < nColours; ++n) {
            const Label c = forward ? n : nColours - 1 - n;
            borderColour(c, 0, colourStart_[c + 1] - colourStart_[c]);
        }
        if (!forward) interiorBlocks(0, nBlocks);
        return;
    }
    // One parallel region for the whole sweep, its phases parted by barriers: the border
    // colours hold a few hundred rows each, too few to pay for starting the threads anew
    // (each phase in its own region took longer on two threads than on one).
    const Label rowsPerBlock =
        std::max<Label>(1, static_cast<Label>(interiorRows_.size()) / nBlocks);
    parallelRegion([&](ThreadBalance& balance) {
        if (before) {
            shareOfRegion(balance, A.n, before);
            waitForTeam(balance);
        }
        auto interior = [&] { shareOfRegion(balance, nBlocks, interiorBlocks, rowsPerBlock); };
        auto borders = [&] {
            for (Label n = 0; n < nColours; ++n) {
                const Label c = forward ? n : nColours - 1 - n;
                shareOfRegion(balance, colourStart_[c + 1] - colourStart_[c],
                              [&](Label first, Label last) { borderColour(c, first, last); });
                waitForTeam(balance);
            }
        };
        if (forward) {
            interior();
            waitForTeam(balance);
            borders();
        } else {
            borders();
            interior();
        }
    });
}

}  // namespace keelson
