#pragma once
// Loops shared out among the threads, for lists of any kind (cells, faces, matrix rows).
// Each thread takes one contiguous part (static schedule), the same part in every loop
// over a list of that length, so that it finds its data in its own cache.

#include <vector>

#include "solver/core/Types.h"

namespace keelson {

// Loops shorter than this run on one thread: below it, waking the team costs more than
// the loop (a few microseconds against ~1 ns a cell).
constexpr Label kMinParallelLoop = 4096;

// body(i) for i = 0 ... n − 1, shared out among the threads (body must not throw).
template <class Body>
void parallelFor(Label n, Body&& body)
{
#pragma omp parallel for schedule(static) if (n > kMinParallelLoop)
    for (Label i = 0; i < n; ++i) body(i);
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
    bool equal = true;
#pragma omp parallel for schedule(static) reduction(&& : equal) if (n > kMinParallelLoop)
    for (Label i = 0; i < n; ++i) equal = equal && a[i] == b[i];
    return equal;
}

}  // namespace keelson
