#pragma once
// Which part of a parallel loop each thread takes, adapted to the speeds the threads show.
//
// Thread t of T takes the items [n c_t, n c_{t+1}) of a loop of n items: one contiguous
// part, at the same place in every loop over a list of that length, so that it finds in its
// own cache what it wrote in the loop before. With equal parts (c_t = t / T) every loop
// lasts as long as its slowest thread, and threads are not always equally fast: on the
// project's two-core virtual machine one of them at times ran its half of the matrix
// product 1.75x slower than the other (92 against 52 us a call over a run of the dam
// break, timed per thread in an instrumented build) while the other waited at the end of
// every loop; processors with cores of two kinds have the same trait by design. So the
// loops record how many items each thread did and how long it was busy; each region gives
// the threads' speeds relative to their mean, and every kRegionsPerMove regions the cuts
// c_t move part of the way towards parts proportional to the median relative speeds
// (keelson-batch reports where they ended in its run log). The median, not the total:
// with a CPU shared with another program the thread on it is stopped for milliseconds now
// and then and runs at full speed in between, and cuts that followed its total time
// (the first version) swung between 80/20 and 60/40 and made such a run 8-16 % slower
// than equal parts (tests/benchmarks/README.md). Every loop a thread starts reads the
// cuts the same, and they change only between loops.
//
// Results do not depend on where the cuts lie: loops that write one item each are the same
// whichever thread runs them, and sums are formed over fixed blocks (ParallelLoops.h).

#include <memory>
#include <utility>
#include <vector>

#include "solver/core/TeamBarrier.h"
#include "solver/core/Types.h"

namespace keelson {

class ThreadBalance {
public:
    // The balance of the loops started from the calling thread (each thread that starts
    // parallel loops has its own, so two solvers on two threads do not share one).
    static ThreadBalance& ofThisThread();

    // Before a parallel region of `threads` threads is started: resets the cuts to equal
    // parts when the team size has changed.
    void prepare(int threads);
    int threads() const { return threads_; }

    // Thread t's part [first, last) of n items, in a team of `teamSize` (equal parts when
    // the team is not the size prepared for).
    std::pair<Label, Label> range(Label n, int t, int teamSize) const
    {
        if (teamSize != threads_ || teamSize <= 1) {
            return {static_cast<Label>(static_cast<long long>(n) * t / teamSize),
                    static_cast<Label>(static_cast<long long>(n) * (t + 1) / teamSize)};
        }
        return {cutOf(n, t), cutOf(n, t + 1)};
    }

    // Inside a region: returns when all `teamSize` threads of its team have called it
    // (the barrier between dependent loops, TeamBarrier.h).
    void waitForTeam(int teamSize) { barrier_->wait(teamSize); }

    // Thread t did `items` items in `seconds` (inside a region; each thread its own slot).
    void record(int t, Label items, Scalar seconds)
    {
        if (t < static_cast<int>(slots_.size())) {
            slots_[static_cast<std::size_t>(t)].items += items;
            slots_[static_cast<std::size_t>(t)].busy += seconds;
        }
    }

    // After the region, by the thread that started it: takes the region's speeds, and
    // every kRegionsPerMove measured regions moves the cuts towards the median speeds.
    void update();

    // Regions measured between two moves of the cuts (a few steps of a 36,288-cell case).
    static constexpr int kRegionsPerMove = 200;

    // Thread t's share of the items (c_{t+1} − c_t), for tests and reports.
    Scalar share(int t) const { return cuts_.at(t + 1) - cuts_.at(t); }

private:
    Label cutOf(Label n, int t) const
    {
        if (t >= threads_) return n;
        // Rounded to the nearest: short loops (the eight blocks of a Gauss–Seidel sweep)
        // follow the cuts too.
        return static_cast<Label>(static_cast<Scalar>(n) * cuts_[static_cast<std::size_t>(t)] +
                                  0.5);
    }

    // One cache line per thread: two threads adding to neighbouring counters would take
    // the line from each other at the end of every loop.
    struct alignas(64) Slot {
        Scalar items = 0;
        Scalar busy = 0;
    };
    int threads_ = 0;
    std::vector<Scalar> cuts_;  // c_0 = 0 ... c_T = 1
    std::vector<Slot> slots_;
    std::vector<std::vector<Scalar>> relativeSpeeds_;  // per thread, one per measured region
    // Shared by the team of each region started from this balance's thread; held apart
    // so that a balance can be moved (the barrier cannot).
    std::unique_ptr<TeamBarrier> barrier_ = std::make_unique<TeamBarrier>();
};

}  // namespace keelson
