// How much faster two threads stream memory than one on this machine: the ceiling on the
// two-thread speed-up of loops that are limited by memory traffic, as most finite-volume
// loops are (a face or cell loop does a few flops per value it loads).
//
// For working sets from 0.3 MB (one cell field of the 36,288-cell dam break) to 384 MB,
// it times the triad a[i] = b[i] + s c[i] (three arrays, two read, one written) with one
// and with two threads, alternating the two and keeping the best of several rounds of
// each (the machine is shared: its speed drifts within minutes), and prints the time of
// one triad and the bandwidth on each and their ratio. First it times an empty parallel
// region on two threads: the fixed cost of starting and joining the threads, which every
// parallel loop pays once and which decides how long a loop must be to gain from them.
// Then the same on one thread, and a barrier inside a region on one and on two threads:
// libgomp ends a barrier (and a region) with a FUTEX_WAKE system call by the last thread to
// arrive, whether or not another thread sleeps, so on a machine with costly system calls
// (a virtual machine) a barrier costs about one such call even in a one-thread team. On
// Linux it also times that call alone, waking nobody. Last, Keelson's own barrier between
// the loops of a region (solver/core/TeamBarrier.h), which spins instead.
//
//   keelson-memory-scaling [rounds]      (default 7)

#include <omp.h>

#if defined(__linux__)
#include <linux/futex.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "solver/core/TeamBarrier.h"

namespace {

// Seconds per triad over the arrays on `threads` threads, averaged over `repeats` triads.
double triadSeconds(std::vector<double>& a, const std::vector<double>& b,
                    const std::vector<double>& c, int threads, int repeats)
{
    const long n = static_cast<long>(a.size());
    const double start = omp_get_wtime();
    for (int r = 0; r < repeats; ++r) {
#pragma omp parallel for schedule(static) num_threads(threads)
        for (long i = 0; i < n; ++i) a[i] = b[i] + 1.5 * c[i];
    }
    return (omp_get_wtime() - start) / repeats;
}

// Seconds to start and join an empty parallel region on `threads` threads.
double emptyRegionSeconds(int threads, int repeats)
{
    int sink = 0;
    const double start = omp_get_wtime();
    for (int r = 0; r < repeats; ++r) {
#pragma omp parallel num_threads(threads) reduction(+ : sink)
        sink += 1;
    }
    const double seconds = (omp_get_wtime() - start) / repeats;
    return sink > 0 ? seconds : 0.0;
}

// Seconds per `#pragma omp barrier` (or, with `own`, per keelson::TeamBarrier::wait) in a
// region of `threads` threads.
double barrierSeconds(int threads, int repeats, bool own = false)
{
    double seconds = 0;
    keelson::TeamBarrier team;
#pragma omp parallel num_threads(threads)
    {
#pragma omp barrier
        const int size = omp_get_num_threads();
        const double start = omp_get_wtime();
        for (int r = 0; r < repeats; ++r) {
            if (own) {
                team.wait(size);
            } else {
#pragma omp barrier
            }
        }
#pragma omp master
        seconds = (omp_get_wtime() - start) / repeats;
    }
    return seconds;
}

#if defined(__linux__)
// Seconds per FUTEX_WAKE on a word no thread waits on: the call libgomp's barrier makes.
double futexWakeSeconds(int repeats)
{
    int word = 0;
    const double start = omp_get_wtime();
    for (int r = 0; r < repeats; ++r) {
        syscall(SYS_futex, &word, FUTEX_WAKE_PRIVATE, 1, nullptr, nullptr, 0);
    }
    return (omp_get_wtime() - start) / repeats;
}
#endif

}  // namespace

int main(int argc, char** argv)
{
    const int rounds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 7;
    std::printf(
        "triad a = b + s c, three arrays of doubles; best of %d rounds, 1 and 2 "
        "threads alternating\n",
        rounds);
    for (int threads = 2; threads >= 1; --threads) {
        double region = 1e300, barrier = 1e300;
        for (int r = 0; r < rounds; ++r) {
            region = std::min(region, emptyRegionSeconds(threads, 20000));
            barrier = std::min(barrier, barrierSeconds(threads, 20000));
        }
        std::printf("on %d thread%s: an empty parallel region %.2f us, a barrier in a region %.2f us\n",
                    threads, threads == 1 ? "" : "s", region * 1e6, barrier * 1e6);
    }
#if defined(__linux__)
    double wake = 1e300;
    for (int r = 0; r < rounds; ++r) wake = std::min(wake, futexWakeSeconds(20000));
    std::printf("a FUTEX_WAKE system call that wakes nobody: %.2f us\n", wake * 1e6);
#endif
    double own = 1e300;
    for (int r = 0; r < rounds; ++r) own = std::min(own, barrierSeconds(2, 20000, true));
    std::printf("keelson::TeamBarrier on 2 threads: %.2f us\n", own * 1e6);
    std::printf("%14s %10s %22s %22s %8s\n", "working set", "values", "1 thread", "2 threads",
                "ratio");
    for (const long n : {12096L, 48384L, 145152L, 580608L, 2322432L, 16000000L}) {
        std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
        // About 0.4 GB of traffic a timing, at least one triad.
        const int repeats = static_cast<int>(std::max(1L, 400000000L / (24 * n)));
        double best[2] = {1e300, 1e300};
        for (int r = 0; r < rounds; ++r) {
            for (int t = 0; t < 2; ++t) {
                best[t] = std::min(best[t], triadSeconds(a, b, c, t + 1, repeats));
            }
        }
        const double bytes = 24.0 * n;
        std::printf("%11.2f MB %10ld %9.1f us %7.1f GB/s %9.1f us %7.1f GB/s %7.2fx\n", bytes / 1e6,
                    n, best[0] * 1e6, bytes / best[0] / 1e9, best[1] * 1e6, bytes / best[1] / 1e9,
                    best[0] / best[1]);
    }
    return 0;
}
