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
// Each place in the code that shares out a loop (a loop site: one kind of loop body) has
// cuts of its own besides the overall ones, because an item's work is not the same
// everywhere: the α flux and limiter loops work only near the interface, which lies in
// one thread's part more than in the other's, and the blocks of a Gauss–Seidel sweep hold
// unequal numbers of interior rows. With one set of cuts for all loops, the two threads of
// a dam break run (36,288 cells, 298 steps) sat idle at the ends of the loops for 2.0-2.5 s
// of the 20.4-23.3 s they were busy (four runs); with cuts at each site, 1.3-1.6 s of
// 20.8-23.5 s (four runs; keelson-batch logs both figures, tests/benchmarks/README.md,
// session 12).
// A site learns as the overall cuts do, from fewer regions a move, since some sites run
// once a step. The overall cuts serve the loops not timed at a site and are the ones
// reported.
//
// Results do not depend on where the cuts lie: loops that write one item each are the same
// whichever thread runs them, and sums are formed over fixed blocks (ParallelLoops.h).

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "solver/core/TeamBarrier.h"
#include "solver/core/Types.h"

namespace keelson {

// Cuts c_0 = 0 ... c_T = 1 learned from the busy times of one set of loops.
class LoopCuts {
public:
    // Equal parts for `threads` threads, nothing measured.
    void reset(int threads);

    // Thread t's part [first, last) of n items, in a team of `teamSize` (equal parts when
    // the team is not the size the cuts were made for).
    std::pair<Label, Label> range(Label n, int t, int teamSize) const
    {
        const int threads = static_cast<int>(slots_.size());
        if (teamSize != threads || teamSize <= 1) {
            return {static_cast<Label>(static_cast<long long>(n) * t / teamSize),
                    static_cast<Label>(static_cast<long long>(n) * (t + 1) / teamSize)};
        }
        return {cutOf(n, t), cutOf(n, t + 1)};
    }

    // Thread t did `items` items in `seconds` (inside a region; each thread its own slot).
    void record(int t, Label items, Scalar seconds)
    {
        if (t < static_cast<int>(slots_.size())) {
            slots_[static_cast<std::size_t>(t)].items += items;
            slots_[static_cast<std::size_t>(t)].busy += seconds;
        }
    }

    // After a region: takes its speeds, and every `regionsPerMove` measured regions moves
    // the cuts towards the median speeds.
    void update(int regionsPerMove);

    // Thread t's share of the items (c_{t+1} − c_t).
    Scalar share(int t) const { return cuts_.at(t + 1) - cuts_.at(t); }

    // Over the regions measured so far (short ones too): the seconds threads spent done
    // with their parts while another thread of the team was still busy with its own,
    // Σ over regions of Σ_t (max busy − busy_t); and the busy seconds of all threads (of
    // the one thread too, for comparing one and two).
    Scalar idleSeconds() const { return idle_; }
    Scalar busySeconds() const { return busy_; }

private:
    Label cutOf(Label n, int t) const
    {
        if (t + 1 >= static_cast<int>(cuts_.size())) return n;
        // Rounded to the nearest: short loops (the blocks of a Gauss–Seidel sweep) follow
        // the cuts too.
        return static_cast<Label>(static_cast<Scalar>(n) * cuts_[static_cast<std::size_t>(t)] +
                                  0.5);
    }

    // One cache line per thread: two threads adding to neighbouring counters would take
    // the line from each other at the end of every loop.
    struct alignas(64) Slot {
        Scalar items = 0;
        Scalar busy = 0;
    };
    std::vector<Scalar> cuts_{0.0, 1.0};
    std::vector<Slot> slots_;
    std::vector<std::vector<Scalar>> relativeSpeeds_;  // per thread, one per measured region
    Scalar idle_ = 0;
    Scalar busy_ = 0;
};

class ThreadBalance {
public:
    // The balance of the loops started from the calling thread (each thread that starts
    // parallel loops has its own, so two solvers on two threads do not share one).
    static ThreadBalance& ofThisThread();

    // A new loop site's number (once per site: loopSite<Body>()), and how many there are.
    // The name says where it is (the compiler's name of the loop body's type).
    static int registerLoopSite(const char* name = "");
    static int loopSitesRegistered();

    // Before a parallel region of `threads` threads is started: resets the cuts to equal
    // parts when the team size has changed, and makes room for the sites met so far.
    void prepare(int threads);
    int threads() const { return threads_; }

    // Thread t's part [first, last) of n items by the overall cuts, in a team of
    // `teamSize` (equal parts when the team is not the size prepared for).
    std::pair<Label, Label> range(Label n, int t, int teamSize) const
    {
        return overall_.range(n, t, teamSize);
    }

    // The same by the cuts of loop site `site` (the overall ones for a site first met
    // inside the running region: its room is made before the next).
    std::pair<Label, Label> range(int site, Label n, int t, int teamSize) const
    {
        return site < static_cast<int>(sites_.size())
                   ? sites_[static_cast<std::size_t>(site)].cuts.range(n, t, teamSize)
                   : overall_.range(n, t, teamSize);
    }

    // Inside a region: returns when all `teamSize` threads of its team have called it
    // (the barrier between dependent loops, TeamBarrier.h).
    void waitForTeam(int teamSize) { barrier_->wait(teamSize); }

    // Thread t did `items` items in `seconds` (inside a region; each thread its own slot).
    void record(int t, Label items, Scalar seconds) { overall_.record(t, items, seconds); }

    // The same at loop site `site`, counted in the overall speeds too. Thread 0 (the one
    // that started the region, which takes a part of every loop) notes the site.
    void record(int site, int t, Label items, Scalar seconds)
    {
        overall_.record(t, items, seconds);
        if (site >= static_cast<int>(sites_.size())) return;
        Site& s = sites_[static_cast<std::size_t>(site)];
        s.cuts.record(t, items, seconds);
        if (t == 0 && !s.ranInRegion) {
            s.ranInRegion = true;
            sitesInRegion_.push_back(site);  // room reserved by prepare: no allocation
        }
    }

    // After the region, by the thread that started it: takes the region's speeds, overall
    // and at each site that ran, and moves the cuts as LoopCuts::update says.
    void update();

    // Regions measured between two moves of the overall cuts (a few steps of a
    // 36,288-cell case), and of a site's (some sites run once a step).
    static constexpr int kRegionsPerMove = 200;
    static constexpr int kSiteRegionsPerMove = 16;

    // Thread t's share of the items (c_{t+1} − c_t), overall and at a site (the overall
    // share for a site without room yet), for tests and reports.
    Scalar share(int t) const { return overall_.share(t); }
    Scalar share(int site, int t) const
    {
        return site < static_cast<int>(sites_.size())
                   ? sites_[static_cast<std::size_t>(site)].cuts.share(t)
                   : overall_.share(t);
    }

    // The threads' idle and busy seconds at the ends of the loops timed at their sites
    // (LoopCuts::idleSeconds, summed over the sites), since the team size last changed.
    Scalar idleSecondsAtSites() const;
    Scalar busySecondsAtSites() const;

    // Per loop site met so far: its name, the threads' busy and idle seconds (busy ones on
    // one thread too) and thread 0's share, for finding the loops that scale badly
    // (tests/benchmarks/regions/compareLoopSites.py).
    struct SiteTimes {
        std::string name;
        Scalar busy = 0;
        Scalar idle = 0;
        Scalar shareOfFirst = 1;
    };
    std::vector<SiteTimes> siteTimes() const;

    // The regions started from this balance's thread and the wall seconds from before
    // each one's start to after its end (parallelRegion), since the thread began: what
    // lies between them is that thread's work alone (and whatever starts threads of its
    // own, such as the field writers), which no second thread of these loops shortens.
    void noteRegion(Scalar wallSeconds)
    {
        ++regions_;
        regionSeconds_ += wallSeconds;
    }
    long long regions() const { return regions_; }
    Scalar regionSeconds() const { return regionSeconds_; }

private:
    struct Site {
        LoopCuts cuts;
        bool ranInRegion = false;
    };
    int threads_ = 0;
    LoopCuts overall_;
    std::vector<Site> sites_;
    std::vector<int> sitesInRegion_;
    long long regions_ = 0;
    Scalar regionSeconds_ = 0;
    // Shared by the team of each region started from this balance's thread; held apart
    // so that a balance can be moved (the barrier cannot).
    std::unique_ptr<TeamBarrier> barrier_ = std::make_unique<TeamBarrier>();
};

// The number of the loop site of loops with body type Body (one per lambda, so one per
// place in the code), given it the first time it is asked for.
template <class Body>
int loopSite()
{
    static const int site = ThreadBalance::registerLoopSite(__PRETTY_FUNCTION__);
    return site;
}

}  // namespace keelson
