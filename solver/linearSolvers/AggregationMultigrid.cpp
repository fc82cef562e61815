#include "solver/linearSolvers/AggregationMultigrid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <omp.h>

#include "solver/core/ParallelLoops.h"
#include "solver/linearSolvers/GaussSeidelOrdering.h"

namespace keelson {

namespace {

// A piecewise-constant prolongation represents a smooth error on an aggregate by one value,
// and the Galerkin coarse matrix then sees that error as stiffer than it is, so the coarse
// correction comes out too small; over-correcting by a fixed factor is the classic remedy
// for aggregation multigrid (Braess 1995; Vaněk, Mandel & Brezina 1996 use 1.5 to 2). A
// fixed factor keeps the cycle a linear, symmetric operator, and one below 2 keeps it
// positive definite (the exact two-level correction I - w Q, Q an A-orthogonal projector,
// has the eigenvalues 1 and 1 - w). Measured PCG iterations to 1e-8 on 32^2 / 64^2 / 128^2
// Poisson grids (LinearSolverTest): 17/24/35 with 1.0, 13/17/22 with 1.3, 11/12/14 with
// 1.6, 10/11/12 with 1.8; 1.6 leaves a margin to 2.
constexpr Scalar kCoarseCorrectionScale = 1.6;

// Pairs each cell with its most strongly coupled free neighbour (the most negative
// off-diagonal coefficient); a cell left without a free neighbour joins the aggregate of its
// strongest neighbour, or stays alone when it has no negative coupling at all. Returns the
// number of aggregates.
Label pairwiseAggregation(const CsrMatrix& A, LabelList& aggregate)
{
    aggregate.assign(A.n, -1);
    Label count = 0;
    for (Label i = 0; i < A.n; ++i) {
        if (aggregate[i] >= 0) continue;
        Label freeBest = -1, anyBest = -1;
        Scalar freeStrength = 0, anyStrength = 0;
        for (Label k = A.rowStart[i]; k < A.rowStart[i + 1]; ++k) {
            const Label j = A.column[k];
            const Scalar strength = -A.value[k];
            if (strength > anyStrength) {
                anyStrength = strength;
                anyBest = j;
            }
            if (aggregate[j] < 0 && strength > freeStrength) {
                freeStrength = strength;
                freeBest = j;
            }
        }
        if (freeBest >= 0) {
            aggregate[i] = aggregate[freeBest] = count++;
        } else if (anyBest >= 0) {
            aggregate[i] = aggregate[anyBest];
        } else {
            aggregate[i] = count++;
        }
    }
    return count;
}

// Levels smaller than this are swept by one thread: below it, starting threads costs
// more than the sweep.
constexpr Label kParallelRows = 4096;

// The fine cells of each aggregate in ascending order (a counting sort): aggregate I holds
// members[start[I]] ... members[start[I + 1] - 1].
void aggregateMembers(const LabelList& aggregate, Label nCoarse, LabelList& start,
                      LabelList& members)
{
    start.assign(nCoarse + 1, 0);
    for (Label a : aggregate) ++start[a + 1];
    for (Label I = 0; I < nCoarse; ++I) start[I + 1] += start[I];
    members.resize(aggregate.size());
    LabelList next(start.begin(), start.end() - 1);
    for (Label i = 0; i < static_cast<Label>(aggregate.size()); ++i) {
        members[next[aggregate[i]]++] = i;
    }
}

// A coarse row's entries in ascending column. Straight insertion: a row holds a handful of
// entries (four to five on average on the dam break's levels), too few for std::sort's
// set-up to pay; the Galerkin products' share of a one-thread run of the 36,288-cell dam
// break fell from 2.50 % to 2.27 % of the samples (perf), the result the same to the bit.
void sortByColumn(std::vector<std::pair<Label, Scalar>>& row)
{
    for (std::size_t a = 1; a < row.size(); ++a) {
        const auto entry = row[a];
        std::size_t b = a;
        for (; b > 0 && row[b - 1].first > entry.first; --b) row[b] = row[b - 1];
        row[b] = entry;
    }
}

// P^T A P for the piecewise-constant prolongation of `aggregate` (nCoarse aggregates).
// Every coarse row is summed over its members in ascending order by one thread, and the
// rows are laid out in order, so the product is the same for any number of threads.
CsrMatrix galerkinProduct(const CsrMatrix& A, const LabelList& aggregate, Label nCoarse)
{
    LabelList start, members;
    aggregateMembers(aggregate, nCoarse, start, members);
    CsrMatrix C;
    C.n = nCoarse;
    C.diagonal.assign(nCoarse, 0.0);
    C.rowStart.assign(nCoarse + 1, 0);
    // Each thread builds a contiguous block of rows into its own lists; the blocks are
    // then joined in order. The lists live on the thread's stack while they grow and are
    // handed over at the end: vector headers side by side in one array share a cache line,
    // and two threads pushing onto them made the product five times slower on two threads
    // than on one.
    const int maxThreads = omp_get_max_threads();
    std::vector<LabelList> blockColumns(static_cast<std::size_t>(maxThreads));
    std::vector<ScalarList> blockValues(static_cast<std::size_t>(maxThreads));
#pragma omp parallel if (A.n > kParallelRows)
    {
        const int thread = omp_get_thread_num();
        const int nThreads = omp_get_num_threads();
        const Label first = static_cast<Label>(std::int64_t(nCoarse) * thread / nThreads);
        const Label last = static_cast<Label>(std::int64_t(nCoarse) * (thread + 1) / nThreads);
        LabelList columns;
        ScalarList values;
        columns.reserve(A.column.size() / 2 / nThreads);
        values.reserve(A.column.size() / 2 / nThreads);
        LabelList slot(nCoarse, -1);  // where coarse column J sits in the row being built
        std::vector<std::pair<Label, Scalar>> row;
        for (Label I = first; I < last; ++I) {
            row.clear();
            for (Label m = start[I]; m < start[I + 1]; ++m) {
                const Label i = members[m];
                C.diagonal[I] += A.diagonal[i];
                for (Label k = A.rowStart[i]; k < A.rowStart[i + 1]; ++k) {
                    const Label J = aggregate[A.column[k]];
                    if (J == I) {
                        C.diagonal[I] += A.value[k];
                    } else if (slot[J] < 0) {
                        slot[J] = static_cast<Label>(row.size());
                        row.emplace_back(J, A.value[k]);
                    } else {
                        row[slot[J]].second += A.value[k];
                    }
                }
            }
            for (const auto& [J, v] : row) slot[J] = -1;
            sortByColumn(row);
            for (const auto& [J, v] : row) {
                columns.push_back(J);
                values.push_back(v);
            }
            C.rowStart[I + 1] = static_cast<Label>(row.size());
        }
        blockColumns[thread] = std::move(columns);
        blockValues[thread] = std::move(values);
    }
    for (Label I = 0; I < nCoarse; ++I) C.rowStart[I + 1] += C.rowStart[I];
    C.column.reserve(C.rowStart[nCoarse]);
    C.value.reserve(C.rowStart[nCoarse]);
    for (int t = 0; t < maxThreads; ++t) {
        C.column.insert(C.column.end(), blockColumns[t].begin(), blockColumns[t].end());
        C.value.insert(C.value.end(), blockValues[t].begin(), blockValues[t].end());
    }
    return C;
}

void requirePositiveDiagonal(const CsrMatrix& A)
{
    for (Label i = 0; i < A.n; ++i) {
        if (!(A.diagonal[i] > 0)) {
            throw std::invalid_argument("AggregationMultigrid: row " + std::to_string(i) +
                                        " has a diagonal that is not positive");
        }
    }
}

// For each off-diagonal entry of the fine matrix A, where the Galerkin product sums it:
// the index of entry (aggregate[i], aggregate[j]) among the coarse matrix C's values, or
// `intoDiagonal` when i and j lie in one aggregate. C's rows hold ascending columns.
LabelList coarseEntries(const CsrMatrix& A, const LabelList& aggregate, const CsrMatrix& C,
                        Label intoDiagonal)
{
    LabelList target(A.column.size());
    for (Label i = 0; i < A.n; ++i) {
        const Label I = aggregate[i];
        const auto rowBegin = C.column.begin() + C.rowStart[I];
        const auto rowEnd = C.column.begin() + C.rowStart[I + 1];
        for (Label k = A.rowStart[i]; k < A.rowStart[i + 1]; ++k) {
            const Label J = aggregate[A.column[k]];
            if (J == I) {
                target[k] = intoDiagonal;
                continue;
            }
            const auto at = std::lower_bound(rowBegin, rowEnd, J);
            if (at == rowEnd || *at != J) {
                throw std::logic_error("AggregationMultigrid: a coarse entry is missing");
            }
            target[k] = static_cast<Label>(at - C.column.begin());
        }
    }
    return target;
}

}  // namespace

AggregationMultigrid::AggregationMultigrid(const CsrMatrix& A, Label coarsestSize,
                                           std::shared_ptr<const GaussSeidelOrdering> fineOrdering)
{
    if (fineOrdering && !fineOrdering->fits(A)) {
        throw std::invalid_argument(
            "AggregationMultigrid: the finest level's Gauss–Seidel "
            "ordering was made for another matrix");
    }
    if (coarsestSize < 1) throw std::invalid_argument("AggregationMultigrid: coarsestSize < 1");
    requirePositiveDiagonal(A);
    fineEntries_ = A.column.size();
    levels_.emplace_back();
    levels_.back().A = &A;
    while (levels_.back().A->n > coarsestSize) {
        Level& fine = levels_.back();
        // Two pairings in a row: about four fine cells per coarse one.
        LabelList first, second;
        const Label nFirst = pairwiseAggregation(*fine.A, first);
        const CsrMatrix middle = galerkinProduct(*fine.A, first, nFirst);
        const Label nSecond = pairwiseAggregation(middle, second);
        // Stop when aggregation no longer coarsens (e.g. cells without negative couplings).
        if (nSecond > fine.A->n * 9 / 10) break;
        fine.aggregate.resize(fine.A->n);
        for (Label i = 0; i < fine.A->n; ++i) fine.aggregate[i] = second[first[i]];
        Level coarse;
        coarse.owned = std::make_unique<CsrMatrix>(galerkinProduct(middle, second, nSecond));
        coarse.A = coarse.owned.get();
        levels_.push_back(std::move(coarse));
    }
    for (std::size_t l = 0; l + 1 < levels_.size(); ++l) {
        Level& fine = levels_[l];
        const CsrMatrix& coarse = *levels_[l + 1].A;
        aggregateMembers(fine.aggregate, coarse.n, fine.memberStart, fine.members);
        fine.coarseEntry = coarseEntries(*fine.A, fine.aggregate, coarse, kIntoDiagonal);
    }
    levels_.front().smoother = std::move(fineOrdering);
    for (std::size_t l = 0; l < levels_.size(); ++l) {
        Level& level = levels_[l];
        if (!level.smoother) level.smoother = std::make_shared<GaussSeidelOrdering>(*level.A);
        level.r.assign(level.A->n, 0.0);
        // The finest level's right-hand side and solution are apply()'s arguments.
        if (l > 0) {
            level.x.assign(level.A->n, 0.0);
            level.b.assign(level.A->n, 0.0);
        }
    }
    factoriseCoarsest();
}

void AggregationMultigrid::factoriseCoarsest()
{
    // The coarsest level exactly, as a dense matrix.
    const CsrMatrix& C = *levels_.back().A;
    Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(C.n, C.n);
    for (Label i = 0; i < C.n; ++i) {
        dense(i, i) = C.diagonal[i];
        for (Label k = C.rowStart[i]; k < C.rowStart[i + 1]; ++k)
            dense(i, C.column[k]) = C.value[k];
    }
    coarsest_.compute(dense);
    if (coarsest_.info() != Eigen::Success) {
        coarsestSemidefinite_.compute(dense);
        useSemidefinite_ = true;
    }
}

void AggregationMultigrid::refresh(const CsrMatrix& A)
{
    if (A.n != levels_.front().A->n || A.column.size() != fineEntries_) {
        throw std::invalid_argument(
            "AggregationMultigrid::refresh: the matrix has another structure than the one "
            "the hierarchy was built for");
    }
    requirePositiveDiagonal(A);
    levels_.front().A = &A;
    for (std::size_t l = 0; l + 1 < levels_.size(); ++l) {
        const Level& level = levels_[l];
        const CsrMatrix& fine = *level.A;
        CsrMatrix& coarse = *levels_[l + 1].owned;
        // Each coarse row sums its members' rows in ascending order, as the build does, so
        // the rows are independent and the sums the same for any number of threads.
        auto sumRows = [&](Label first, Label last) {
            for (Label I = first; I < last; ++I) {
                Scalar diagonal = 0.0;
                for (Label k = coarse.rowStart[I]; k < coarse.rowStart[I + 1]; ++k) {
                    coarse.value[k] = 0.0;
                }
                for (Label m = level.memberStart[I]; m < level.memberStart[I + 1]; ++m) {
                    const Label i = level.members[m];
                    diagonal += fine.diagonal[i];
                    for (Label k = fine.rowStart[i]; k < fine.rowStart[i + 1]; ++k) {
                        const Label target = level.coarseEntry[k];
                        if (target == kIntoDiagonal) {
                            diagonal += fine.value[k];
                        } else {
                            coarse.value[target] += fine.value[k];
                        }
                    }
                }
                coarse.diagonal[I] = diagonal;
            }
        };
        parallelRanges(coarse.n, sumRows);
    }
    useSemidefinite_ = false;
    factoriseCoarsest();
}

Label AggregationMultigrid::cellsOnLevel(int level) const
{
    return levels_.at(static_cast<std::size_t>(level)).A->n;
}

void AggregationMultigrid::cycle(std::size_t l, const ScalarList& b, ScalarList& x) const
{
    const Level& level = levels_[l];
    const CsrMatrix& A = *level.A;
    if (l + 1 == levels_.size()) {
        const Eigen::Map<const Eigen::VectorXd> rhs(b.data(), A.n);
        Eigen::Map<Eigen::VectorXd> solution(x.data(), A.n);
        solution = useSemidefinite_ ? Eigen::VectorXd(coarsestSemidefinite_.solve(rhs))
                                    : Eigen::VectorXd(coarsest_.solve(rhs));
        return;
    }
    // Each step that only prepares the next shares its region: the zeroing and the
    // prolongation run in the sweeps' regions (the zeroing block by block, as each block is
    // swept), the restriction in the product's.
    level.smoother->forwardSweepFromZero(A, b, x);
    const Level& coarse = levels_[l + 1];
    parallelPhases(A.n, [&](auto&& phase) {
        phase(A.n, [&](Label first, Label last) { A.multiplyRows(x, level.r, first, last); });
        // Restriction: each coarse cell sums the residuals of its members in ascending order.
        phase(coarse.A->n, [&](Label first, Label last) {
            for (Label I = first; I < last; ++I) {
                Scalar sum = 0.0;
                for (Label m = level.memberStart[I]; m < level.memberStart[I + 1]; ++m) {
                    const Label i = level.members[m];
                    sum += b[i] - level.r[i];
                }
                coarse.b[I] = sum;
            }
        });
    });
    cycle(l + 1, coarse.b, coarse.x);
    level.smoother->sweep(A, b, x, false, [&](Label first, Label last) {
        for (Label i = first; i < last; ++i) {
            x[i] += kCoarseCorrectionScale * coarse.x[level.aggregate[i]];
        }
    });
}

void AggregationMultigrid::apply(const ScalarList& r, ScalarList& z) const
{
    // The finest level works on r and z themselves (no copies in and out).
    z.resize(static_cast<std::size_t>(levels_.front().A->n));
    cycle(0, r, z);
}

}  // namespace keelson
