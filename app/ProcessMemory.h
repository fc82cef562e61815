#pragma once
// Memory settings of the Keelson processes. The solver builds many temporary arrays of a
// mesh's size each step (fluxes, gradients, interpolates). glibc serves an allocation of
// 128 KB or more with a fresh mmap and unmaps it on free, so every such array page-faults
// its memory in again and the kernel zeroes it. Measured on the 36,288-cell dam break, 28
// steps on one thread: 470,287 minor page faults and 11.6 s; with freed memory kept in the
// heap for reuse, 24,943 faults and 5.7–6.2 s.
#include <malloc.h>

namespace keelson::app {

inline void keepFreedMemoryForReuse()
{
    // Largest threshold glibc accepts on 64-bit systems (32 MB): arrays below it come from
    // the heap; the heap is trimmed only when 1 GB lies free at its top.
    mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
    mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);
    mallopt(M_TOP_PAD, 64 * 1024 * 1024);
}

}  // namespace keelson::app
