// The barrier between the loops of one parallel region (solver/core/TeamBarrier.h): no
// thread leaves before all have arrived and what each wrote before is seen by all after,
// also when a thread comes so late that the others have gone to sleep, and over many
// barriers in a row (the counter goes back to zero every time).

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <omp.h>

#include "solver/core/ParallelLoops.h"
#include "solver/core/TeamBarrier.h"

namespace keelson {
namespace {

// `threads` threads pass `phases` barriers; in phase k each writes k into its own slot
// (plain memory, not atomic), and after the barrier checks that every slot holds k. A
// thread chosen by the phase sleeps before writing in every `lateEvery`-th phase, long
// enough for the others to stop spinning and sleep. Returns the number of wrong slots seen.
int wrongSlotsSeen(int threads, int phases, int lateEvery)
{
    TeamBarrier barrier;
    std::vector<long> slots(static_cast<std::size_t>(threads), -1);
    std::atomic<int> wrong{0};
    std::vector<std::thread> team;
    for (int t = 0; t < threads; ++t) {
        team.emplace_back([&, t] {
            for (int k = 0; k < phases; ++k) {
                if (lateEvery > 0 && k % lateEvery == 0 && k / lateEvery % threads == t) {
                    std::this_thread::sleep_for(std::chrono::milliseconds(2));
                }
                slots[static_cast<std::size_t>(t)] = k;
                barrier.wait(threads);
                for (long s : slots) {
                    if (s != k) wrong.fetch_add(1);
                }
                // Nobody writes the next phase's value before all have checked this one.
                barrier.wait(threads);
            }
        });
    }
    for (auto& thread : team) thread.join();
    return wrong.load();
}

TEST(TeamBarrier, NoThreadLeavesBeforeAllArriveAndSeesWhatEachWrote)
{
    EXPECT_EQ(wrongSlotsSeen(2, 20000, 0), 0);
    EXPECT_EQ(wrongSlotsSeen(3, 5000, 0), 0);
}

TEST(TeamBarrier, AThreadThatComesLateWakesTheSleepers)
{
    // 2 ms late: 20 times the spinning before a waiting thread sleeps.
    EXPECT_EQ(wrongSlotsSeen(2, 400, 10), 0);
    EXPECT_EQ(wrongSlotsSeen(4, 400, 7), 0);
}

TEST(TeamBarrier, PhasesOfAParallelRegionRunInOrder)
{
    // What parallelPhases relies on: the second loop reads what other threads wrote in
    // the first (here each item reads its mirror image, written by the other thread).
    const Label n = 200000;
    std::vector<Scalar> a(static_cast<std::size_t>(n)), b(static_cast<std::size_t>(n));
    const int threads = omp_get_max_threads();
    omp_set_num_threads(2);
    for (int round = 0; round < 20; ++round) {
        parallelPhases(n, [&](auto&& phase) {
            phase(n, [&](Label first, Label last) {
                for (Label i = first; i < last; ++i) a[i] = round + i;
            });
            phase(n, [&](Label first, Label last) {
                for (Label i = first; i < last; ++i) b[i] = a[n - 1 - i];
            });
        });
        for (Label i = 0; i < n; ++i) ASSERT_EQ(b[i], round + (n - 1 - i)) << "round " << round;
    }
    omp_set_num_threads(threads);
}

}  // namespace
}  // namespace keelson
