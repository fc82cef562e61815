// How parallel loops share their items among the threads (solver/core/ThreadBalance.h,
// ParallelLoops.h): the parts follow measured speeds within bounds, every item is visited
// once wherever the cuts lie, and sums are the same to the bit for any number of threads
// and any cuts.

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <omp.h>

#include "solver/core/ParallelLoops.h"
#include "solver/core/ThreadBalance.h"

namespace keelson {
namespace {

// A balance for two threads that measured thread 0 `ratio` times as fast as thread 1,
// `moves` times, over enough busy time for each to count.
ThreadBalance measured(Scalar ratio, int moves)
{
    ThreadBalance balance;
    balance.prepare(2);
    for (int region = 0; region < moves * ThreadBalance::kRegionsPerMove; ++region) {
        balance.record(0, static_cast<Label>(1000 * ratio), 1e-4);
        balance.record(1, 1000, 1e-4);
        balance.update();
    }
    return balance;
}

// The same for `regions` regions.
ThreadBalance measuredRegions(Scalar ratio, int regions)
{
    ThreadBalance balance;
    balance.prepare(2);
    for (int region = 0; region < regions; ++region) {
        balance.record(0, static_cast<Label>(1000 * ratio), 1e-4);
        balance.record(1, 1000, 1e-4);
        balance.update();
    }
    return balance;
}

// Skews the balance of this thread's loops (the one the loops below start from) so that
// thread 0 takes 70 % of every loop, at every loop site met so far and overall, then gives
// the threads back their equal parts.
struct SkewedLoops {
    SkewedLoops()
    {
        ThreadBalance& balance = ThreadBalance::ofThisThread();
        balance.prepare(1);
        balance.prepare(2);
        const int sites = ThreadBalance::loopSitesRegistered();
        for (int region = 0; region < 20 * ThreadBalance::kRegionsPerMove; ++region) {
            balance.record(0, 7000, 1e-4);
            balance.record(1, 3000, 1e-4);
            for (int site = 0; site < sites; ++site) {
                balance.record(site, 0, 7000, 1e-4);
                balance.record(site, 1, 3000, 1e-4);
            }
            balance.update();
        }
        for (int site = 0; site < sites; ++site) EXPECT_NEAR(balance.share(site, 0), 0.7, 0.01);
    }
    ~SkewedLoops() { ThreadBalance::ofThisThread().prepare(1); }
};

TEST(ThreadBalance, StartsEqualAndMovesPartOfTheWayTowardsTheMeasuredSpeeds)
{
    ThreadBalance balance;
    balance.prepare(2);
    EXPECT_DOUBLE_EQ(balance.share(0), 0.5);
    // Thread 0 twice as fast: the target share is 2/3, and one move goes half the way.
    const ThreadBalance once = measured(2.0, 1);
    EXPECT_NEAR(once.share(0), 0.5 + 0.5 * (2.0 / 3.0 - 0.5), 1e-12);
    EXPECT_NEAR(once.share(0) + once.share(1), 1.0, 1e-15);
    // Repeated, it settles at the speeds' ratio, within the band it leaves alone (0.01).
    EXPECT_NEAR(measured(2.0, 30).share(0), 2.0 / 3.0, 0.01);
    EXPECT_GT(measured(2.0, 30).share(0), once.share(0));
}

TEST(ThreadBalance, KeepsItsPartsWithinBoundsAndIgnoresSmallOrShortMeasurements)
{
    // However slow a thread looks, it keeps 40 % of an equal part.
    EXPECT_NEAR(measured(100.0, 30).share(1), 0.4 * 0.5, 1e-12);
    // Speeds within 1 %: the parts stay where the data already is.
    EXPECT_DOUBLE_EQ(measured(1.01, 30).share(0), 0.5);
    // Regions too short to time, or where a thread recorded nothing, are not measured.
    ThreadBalance balance;
    balance.prepare(2);
    for (int region = 0; region < 3 * ThreadBalance::kRegionsPerMove; ++region) {
        balance.record(0, 30, 1e-6);
        balance.record(1, 10, 1e-6);
        balance.update();
        balance.record(0, 3000, 1e-4);
        balance.update();
    }
    EXPECT_DOUBLE_EQ(balance.share(0), 0.5);
    // One region fewer than a move needs: no move.
    EXPECT_DOUBLE_EQ(measuredRegions(2.0, ThreadBalance::kRegionsPerMove - 1).share(0), 0.5);
    // Another team size starts from equal parts again.
    ThreadBalance skewed = measured(2.0, 30);
    skewed.prepare(3);
    EXPECT_DOUBLE_EQ(skewed.share(0), 1.0 / 3.0);
}

TEST(ThreadBalance, AThreadStoppedNowAndThenKeepsItsPart)
{
    // Thread 1 as fast as thread 0, but stopped for ten times its loop in every fourth
    // region (its CPU shared with another program): the median speeds are equal.
    ThreadBalance balance;
    balance.prepare(2);
    for (int region = 0; region < 10 * ThreadBalance::kRegionsPerMove; ++region) {
        balance.record(0, 1000, 1e-4);
        balance.record(1, 1000, region % 4 == 0 ? 1e-3 : 1e-4);
        balance.update();
    }
    EXPECT_DOUBLE_EQ(balance.share(0), 0.5);
}

TEST(ThreadBalance, EachLoopSiteLearnsPartsOfItsOwn)
{
    // Thread 0 twice as fast as thread 1 in the loops of one site, half as fast in those of
    // another (where, say, the interface lies in its part): each site settles at its own
    // ratio, and the overall parts, from both, stay equal.
    const int fastFirst = ThreadBalance::registerLoopSite();
    const int slowFirst = ThreadBalance::registerLoopSite();
    ThreadBalance balance;
    balance.prepare(2);
    for (int region = 0; region < 30 * ThreadBalance::kSiteRegionsPerMove; ++region) {
        balance.record(fastFirst, 0, 2000, 1e-4);
        balance.record(fastFirst, 1, 1000, 1e-4);
        balance.record(slowFirst, 0, 1000, 1e-4);
        balance.record(slowFirst, 1, 2000, 1e-4);
        balance.update();
    }
    EXPECT_NEAR(balance.share(fastFirst, 0), 2.0 / 3.0, 0.01);
    EXPECT_NEAR(balance.share(slowFirst, 0), 1.0 / 3.0, 0.01);
    EXPECT_DOUBLE_EQ(balance.share(0), 0.5);
    EXPECT_EQ(balance.range(fastFirst, 3000, 1, 2).first,
              balance.range(fastFirst, 3000, 0, 2).second);
    EXPECT_NEAR(balance.range(fastFirst, 3000, 0, 2).second, 2000, 30);
    EXPECT_NEAR(balance.range(slowFirst, 3000, 0, 2).second, 1000, 30);
    // A site first met after the balance was prepared takes the overall parts until the
    // next region makes room for it.
    const int late = ThreadBalance::registerLoopSite();
    balance.record(late, 0, 5000, 1e-4);
    balance.record(late, 1, 1000, 1e-4);
    balance.update();
    EXPECT_EQ(balance.range(late, 3000, 0, 2), balance.range(3000, 0, 2));
    balance.prepare(2);
    EXPECT_DOUBLE_EQ(balance.share(late, 0), 0.5);
}

TEST(ThreadBalance, CountsTheTimeThreadsWaitAtTheEndsOfTheLoops)
{
    const int site = ThreadBalance::registerLoopSite();
    ThreadBalance balance;
    balance.prepare(2);
    // Thread 0 busy 300 us, thread 1 100 us: thread 1 waits 200 us for thread 0.
    balance.record(site, 0, 1000, 3e-4);
    balance.record(site, 1, 1000, 1e-4);
    balance.update();
    // Two calls in one region add up before the comparison: 100 + 200 against 300 us.
    balance.record(site, 0, 1000, 1e-4);
    balance.record(site, 0, 1000, 2e-4);
    balance.record(site, 1, 1000, 3e-4);
    balance.update();
    EXPECT_NEAR(balance.idleSecondsAtSites(), 2e-4, 1e-15);
    EXPECT_NEAR(balance.busySecondsAtSites(), 1e-3, 1e-15);
    // A new team size starts the count again.
    balance.prepare(3);
    EXPECT_DOUBLE_EQ(balance.idleSecondsAtSites(), 0.0);
}

TEST(ThreadBalance, ReportsTheTimesOfEachSiteByName)
{
    const int site = ThreadBalance::registerLoopSite("the test's loop");
    ThreadBalance balance;
    balance.prepare(1);
    // On one thread the busy time is counted too, for comparing one thread and two.
    balance.record(site, 0, 100, 2e-4);
    balance.update();
    const std::vector<ThreadBalance::SiteTimes> times = balance.siteTimes();
    ASSERT_GT(times.size(), static_cast<std::size_t>(site));
    EXPECT_EQ(times[static_cast<std::size_t>(site)].name, "the test's loop");
    EXPECT_NEAR(times[static_cast<std::size_t>(site)].busy, 2e-4, 1e-15);
    EXPECT_DOUBLE_EQ(times[static_cast<std::size_t>(site)].idle, 0.0);
    EXPECT_DOUBLE_EQ(times[static_cast<std::size_t>(site)].shareOfFirst, 1.0);
    // A site met by a loop is named after its body's type (reported once the region
    // after the one that met it has made room for it).
    const auto loop = [] { parallelFor(kMinParallelLoop + 1, [](Label) {}); };
    loop();
    loop();
    bool named = false;
    for (const auto& t : ThreadBalance::ofThisThread().siteTimes()) {
        named = named || t.name.find("ReportsTheTimesOfEachSiteByName") != std::string::npos;
    }
    EXPECT_TRUE(named);
}

TEST(ThreadBalance, PartsAreContiguousAndCoverEveryItemOnce)
{
    for (const Scalar ratio : {1.0, 1.3, 2.0, 100.0}) {
        const ThreadBalance balance = measured(ratio, 30);
        for (const Label n : {0, 1, 7, 8, 4097, 36288}) {
            const auto [first0, last0] = balance.range(n, 0, 2);
            const auto [first1, last1] = balance.range(n, 1, 2);
            EXPECT_EQ(first0, 0);
            EXPECT_EQ(last0, first1) << n << " items, ratio " << ratio;
            EXPECT_EQ(last1, n);
            EXPECT_LE(first0, last0);
            EXPECT_LE(first1, last1);
        }
        // A team not of the prepared size gets equal parts.
        EXPECT_EQ(balance.range(9, 1, 3), std::make_pair(Label(3), Label(6)));
    }
}

TEST(ParallelLoops, VisitEveryItemOnceWithUnequalParts)
{
    const int threads = omp_get_max_threads();
    omp_set_num_threads(std::min(2, omp_get_num_procs()));
    const Label n = 50001;
    std::vector<int> visits(n, 0);
    const auto visitAll = [&] {
        parallelFor(n, [&](Label i) { ++visits[i]; });
        parallelPhases(n, [&](auto&& phase) {
            phase(n, [&](Label first, Label last) {
                for (Label i = first; i < last; ++i) ++visits[i];
            });
            phase(n / 2, [&](Label first, Label last) {
                for (Label i = first; i < last; ++i) ++visits[2 * i];
            });
        });
    };
    // Once with equal parts, which meets the loops' sites, then with the sites skewed.
    visitAll();
    {
        const SkewedLoops skewed;
        visitAll();
    }
    omp_set_num_threads(threads);
    for (Label i = 0; i < n; ++i) {
        ASSERT_EQ(visits[i], i % 2 == 0 && i < 2 * (n / 2) ? 6 : 4) << "item " << i;
    }
}

TEST(ParallelLoops, CountTheRegionsTheyStartAndTheWallTimeInThem)
{
    ThreadBalance& balance = ThreadBalance::ofThisThread();
    const long long regionsBefore = balance.regions();
    const Scalar secondsBefore = balance.regionSeconds();
    const Label n = 3 * kMinParallelLoop;
    std::vector<double> x(n, 0.0);
    // A region that lasts at least 20 ms on its slowest thread, then a loop too short to be
    // shared out, which starts no region.
    const double start = omp_get_wtime();
    parallelRanges(n, [&](Label first, Label last) {
        const double begun = omp_get_wtime();
        while (omp_get_wtime() - begun < 0.02) {
            for (Label i = first; i < last; ++i) x[i] += 1.0;
        }
    });
    const double elapsed = omp_get_wtime() - start;
    parallelFor(kMinParallelLoop / 2, [&](Label i) { x[i] += 1.0; });
    EXPECT_EQ(balance.regions(), regionsBefore + 1);
    const Scalar inRegion = balance.regionSeconds() - secondsBefore;
    EXPECT_GE(inRegion, 0.02);
    EXPECT_LE(inRegion, elapsed);
}

TEST(ParallelLoops, SumsAreTheSameToTheBitForAnyThreadsAndParts)
{
    std::mt19937 generator(7);
    std::uniform_real_distribution<Scalar> uniform(-1.0, 1.0);
    const Label n = 100003;
    ScalarList v(n);
    for (Scalar& x : v) x = uniform(generator) * std::pow(10.0, 8 * uniform(generator));
    // The definition: blocks of kSumBlock summed in order, then the blocks in order.
    Scalar expected = 0;
    for (Label start = 0; start < n; start += kSumBlock) {
        Scalar block = 0;
        for (Label i = start; i < std::min(n, start + kSumBlock); ++i) block += v[i];
        expected += block;
    }
    const auto sum = [&] { return parallelSum(n, [&](Label i) { return v[i]; }); };
    const int threads = omp_get_max_threads();
    omp_set_num_threads(1);
    const Scalar one = sum();
    omp_set_num_threads(std::min(2, omp_get_num_procs()));
    const Scalar two = sum();
    Scalar skewedTwo = 0;
    {
        const SkewedLoops skewed;
        skewedTwo = sum();
    }
    omp_set_num_threads(threads);
    EXPECT_EQ(one, expected);
    EXPECT_EQ(two, expected);
    EXPECT_EQ(skewedTwo, expected);
}

}  // namespace
}  // namespace keelson
