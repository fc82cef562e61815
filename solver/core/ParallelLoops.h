#pragma once
// Loops shared out among the threads, for lists of any kind (cells, faces, matrix rows).
// Each thread takes one contiguous part, the same part in every loop over a list of that
// length, so that it finds its data in its own cache; the parts follow the threads'
// measured speeds (ThreadBalance.h). Sums are formed over fixed blocks of the list and the
// blocks added in order, so they are the same to the bit for any number of threads and
// wherever the parts lie.

#include <omp.h>

#include <algorithm>
#include <functional>
#include <type_traits>
#include <utility>
#include <vector>

#include "solver/core/ThreadBalance.h"
#include "solver/core/Types.h"

namespace keelson {

// Loops shorter than this run on one thread: below it, waking the team costs more than
// the loop (a few microseconds against ~1 ns a cell).
constexpr Label kMinParallelLoop = 4096;

// Items summed in order into one partial sum by parallelSum (the partial sums are then
// added in order): fixed, so that the sum does not depend on the threads.
constexpr Label kSumBlock = 2048;

// Inside a parallel region: this thread's part [first, last) of n units, cut and timed at
// the loop site of Body (one per lambda) in the balance that the region's starter
// prepared. A unit stands for `itemsPerUnit` items (the rows of a block, the values of a
// sum's block), so that the threads' overall speeds are counted in one measure over all
// loops.
template <class Body>
void shareOfRegion(ThreadBalance& balance, Label n, Body&& body, Label itemsPerUnit = 1)
{
    const int site = loopSite<std::decay_t<Body>>();
    const int t = omp_get_thread_num();
    const auto [first, last] = balance.range(site, n, t, omp_get_num_threads());
    const double start = omp_get_wtime();
    body(first, last);
    balance.record(site, t, (last - first) * itemsPerUnit, omp_get_wtime() - start);
}

// Inside a parallel region: returns when every thread of the team has called it.
inline void waitForTeam(ThreadBalance& balance)
{
    balance.waitForTeam(omp_get_num_threads());
}

// Whether a loop of n items is shared out: long enough, and not already inside a region
// (a nested region would run on one thread anyway). On one thread the loops still enter
// their (one-thread) regions, as `keelson-region-times` needs to compare 1 and 2 threads.
inline bool shareOut(Label n)
{
    return n > kMinParallelLoop && !omp_in_parallel();
}

// region(balance) run by every thread of a team, the balance prepared before and updated
// after; region calls shareOfRegion (with barriers between dependent phases).
template <class Region>
void parallelRegion(Region&& region)
{
    ThreadBalance& balance = ThreadBalance::ofThisThread();
    const double start = omp_get_wtime();
    balance.prepare(omp_get_max_threads());
#pragma omp parallel num_threads(balance.threads())
    region(balance);
    balance.update();
    balance.noteRegion(omp_get_wtime() - start);
}

// body(first, last) over parts of 0 ... n − 1, one part a thread (one call with the whole
// range when the loop is not shared out).
template <class Body>
void parallelRanges(Label n, Body&& body)
{
    if (!shareOut(n)) {
        body(Label(0), n);
        return;
    }
    parallelRegion([&](ThreadBalance& balance) { shareOfRegion(balance, n, body); });
}

// Several loops in one region: region(part) calls part(m, body) for each, body(first, last)
// then running over this thread's part of 0 ... m − 1 (a unit standing for itemsPerUnit
// items, as in shareOfRegion); with WaitBetween every thread waits for the others after
// each loop. Shared out when n is long enough; otherwise region runs once, each loop over
// its whole range.
template <bool WaitBetween, class Region>
void loopsInOneRegion(Label n, Region&& region)
{
    if (!shareOut(n)) {
        region([](Label m, auto&& body, Label = 1) { body(Label(0), m); });
        return;
    }
    parallelRegion([&](ThreadBalance& balance) {
        region([&](Label m, auto&& body, Label itemsPerUnit = 1) {
            shareOfRegion(balance, m, body, itemsPerUnit);
            if constexpr (WaitBetween) waitForTeam(balance);
        });
    });
}

// Loops that do not depend on each other, with no waiting between them.
template <class Region>
void parallelParts(Label n, Region&& region)
{
    loopsInOneRegion<false>(n, region);
}

// Loops that depend on each other: each starts when all threads have done the one before.
template <class Region>
void parallelPhases(Label n, Region&& region)
{
    loopsInOneRegion<true>(n, region);
}

// body(i) for i = 0 ... n − 1, shared out among the threads (body must not throw).
template <class Body>
void parallelFor(Label n, Body&& body)
{
    parallelRanges(n, [&](Label first, Label last) {
        for (Label i = first; i < last; ++i) body(i);
    });
}

// The partial sums of a sum over fixed blocks: each block of kSumBlock items summed in
// order. blocks(first, last) forms those of blocks first ≤ b < last (in a region, each
// thread its part: see sumInRegion); total() adds them in order.
template <class Term>
class BlockSums {
public:
    BlockSums(Label n, Term term)
        : n_(n), term_(std::move(term)), partial_(static_cast<std::size_t>(blockCount()))
    {
    }
    Label blockCount() const { return (n_ + kSumBlock - 1) / kSumBlock; }
    void blocks(Label first, Label last)
    {
        for (Label block = first; block < last; ++block) {
            const Label end = std::min<Label>(n_, (block + 1) * kSumBlock);
            Scalar s = 0;
            for (Label i = block * kSumBlock; i < end; ++i) s += term_(i);
            partial_[static_cast<std::size_t>(block)] = s;
        }
    }
    Scalar total() const
    {
        Scalar sum = 0;
        for (Scalar s : partial_) sum += s;
        return sum;
    }

private:
    Label n_;
    Term term_;
    std::vector<Scalar> partial_;
};

// Inside a parallel region: this thread's part of the blocks of `sums`.
template <class Term>
void sumInRegion(ThreadBalance& balance, BlockSums<Term>& sums)
{
    shareOfRegion(
        balance, sums.blockCount(), [&](Label first, Label last) { sums.blocks(first, last); },
        kSumBlock);
}

// Σ term(i) for i = 0 ... n − 1: each block of kSumBlock items summed in order, then the
// blocks in order.
template <class Term>
Scalar parallelSum(Label n, Term&& term)
{
    BlockSums sums(n, std::ref(term));
    if (!shareOut(n)) {
        sums.blocks(0, sums.blockCount());
    } else {
        parallelRegion([&](ThreadBalance& balance) { sumInRegion(balance, sums); });
    }
    return sums.total();
}

// combine(... combine(identity, term(0)) ..., term(n − 1)), by all threads, each over its
// part, the parts' results then combined in order. For a combine that is associative and
// commutative (a maximum, a minimum, the first index where something holds) the result
// does not depend on the threads or where the parts lie. Unlike an OpenMP reduction, the
// parts follow the loop site's measured speeds (ThreadBalance.h).
template <class T, class Term, class Combine>
T parallelReduce(Label n, T identity, Term&& term, Combine&& combine)
{
    auto part = [&](Label first, Label last) {
        T value = identity;
        for (Label i = first; i < last; ++i) value = combine(value, term(i));
        return value;
    };
    if (!shareOut(n)) return part(0, n);
    // One result a thread, each on its own cache line.
    struct alignas(64) Slot {
        T value;
    };
    std::vector<Slot> parts(static_cast<std::size_t>(omp_get_max_threads()), Slot{identity});
    parallelRegion([&](ThreadBalance& balance) {
        shareOfRegion(balance, n, [&](Label first, Label last) {
            parts[static_cast<std::size_t>(omp_get_thread_num())].value = part(first, last);
        });
    });
    T result = identity;
    for (const Slot& p : parts) result = combine(result, p.value);
    return result;
}

// to = from, the values copied by all threads.
template <class T>
void assignInParallel(std::vector<T>& to, const std::vector<T>& from)
{
    to.resize(from.size());
    parallelFor(static_cast<Label>(from.size()), [&](Label i) { to[i] = from[i]; });
}

// Whether a and b hold the same values, compared by all threads.
template <class T>
bool equalInParallel(const std::vector<T>& a, const std::vector<T>& b)
{
    if (a.size() != b.size()) return false;
    const auto n = static_cast<Label>(a.size());
    // One flag a thread, each on its own cache line.
    struct alignas(64) Flag {
        bool equal = true;
    };
    std::vector<Flag> flags(static_cast<std::size_t>(omp_get_max_threads()) + 1);
    auto compare = [&](Label first, Label last) {
        bool equal = true;
        for (Label i = first; i < last && equal; ++i) equal = a[i] == b[i];
        flags[static_cast<std::size_t>(omp_get_thread_num())].equal = equal;
    };
    if (!shareOut(n)) {
        compare(0, n);
    } else {
        // Not timed into the balance: a part that stops at its first difference says
        // nothing about its thread's speed.
        parallelRegion([&](ThreadBalance& balance) {
            const auto [first, last] =
                balance.range(n, omp_get_thread_num(), omp_get_num_threads());
            compare(first, last);
        });
    }
    for (const Flag& f : flags) {
        if (!f.equal) return false;
    }
    return true;
}

}  // namespace keelson
