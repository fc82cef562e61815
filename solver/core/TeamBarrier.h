#pragma once
// The barrier between dependent loops inside one parallel region (ParallelLoops.h,
// GaussSeidelOrdering): every thread of the team waits until all have arrived.
//
// Why not `#pragma omp barrier`: libgomp's barrier ends with a FUTEX_WAKE system call by
// the last thread to arrive whether or not another thread sleeps, so every barrier costs a
// system call on the critical path, even in a one-thread team. On the project's virtual
// machine that is 1.3 us a call, about what the whole barrier costs on one thread (1.34 us)
// and on two (1.57 us) (keelson-memory-scaling), and a two-phase step of the 36,288-cell
// dam break passes some six hundred barriers (perf stat counted 283,611 futex calls in a
// one-thread run of 298 steps). Here the threads spin on a generation counter, and go to
// sleep only when the wait grows long (a thread whose CPU was taken away); the last to
// arrive calls into the kernel only if one of them sleeps.
//
// A one-thread team returns at once. The object may serve one team at a time (the regions
// started from one thread, ThreadBalance::ofThisThread).

#include <atomic>

namespace keelson {

class TeamBarrier {
public:
    // Returns when all `teamSize` threads of the team have called it (each with the same
    // teamSize). What each thread wrote before is visible to every thread after.
    void wait(int teamSize)
    {
        if (teamSize <= 1) return;
        const unsigned generation = generation_.load(std::memory_order_acquire);
        if (arrived_.fetch_add(1, std::memory_order_acq_rel) + 1 == teamSize) {
            arrived_.store(0, std::memory_order_relaxed);
            generation_.store(generation + 1, std::memory_order_seq_cst);
            if (sleepers_.load(std::memory_order_seq_cst) > 0) generation_.notify_all();
            return;
        }
        for (int k = 0; k < kSpins; ++k) {
            if (generation_.load(std::memory_order_acquire) != generation) return;
            pause();
        }
        // Counted before the last look, so that the last thread to arrive either sees the
        // sleeper or the sleeper sees the new generation (both sequentially consistent).
        sleepers_.fetch_add(1, std::memory_order_seq_cst);
        while (generation_.load(std::memory_order_seq_cst) == generation) {
            generation_.wait(generation, std::memory_order_seq_cst);
        }
        sleepers_.fetch_sub(1, std::memory_order_relaxed);
    }

private:
    // About 100 us of spinning (a pause took 20 ns on the project's machine) before a
    // waiting thread sleeps: far longer than the threads' usual difference in arrival
    // (tens of microseconds at most), far shorter than a scheduler's time slice.
    static constexpr int kSpins = 5000;

    static void pause()
    {
#if defined(__x86_64__) || defined(__i386__)
        __builtin_ia32_pause();
#elif defined(__aarch64__)
        asm volatile("yield");
#endif
    }

    // Apart, so that arriving threads and spinning ones do not take one line from each other.
    alignas(64) std::atomic<int> arrived_{0};
    alignas(64) std::atomic<unsigned> generation_{0};
    alignas(64) std::atomic<int> sleepers_{0};
};

}  // namespace keelson
