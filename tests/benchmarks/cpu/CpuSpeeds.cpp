// How fast each CPU of this machine computes, alone and while the other CPUs are busy
// too: a static partition of a parallel loop gives every thread the same share, so the
// loop lasts as long as the slowest CPU takes for its share. On a virtual machine one CPU
// can be much slower than another for minutes at a time (its host core is shared), which
// no change to the code undoes; this tells whether it is so when a benchmark runs.
//
// Each round times a fixed chain of dependent multiply-adds (registers only, no memory
// traffic) on every CPU in turn, pinned to it, and then on all CPUs at once, one thread
// pinned to each. It prints every round, then per CPU the best and the median over the
// rounds, and the slowest CPU's median against the fastest's (the last line).
//
//   keelson-cpu-speeds [rounds]      (default 7; Linux only)

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <vector>

namespace {

// Where each chain leaves its result, so that the compiler keeps the chain.
std::atomic<double> chainResult{0};

// Seconds for a chain of `steps` dependent multiply-adds on the calling thread.
double chainSeconds(long steps)
{
    const auto start = std::chrono::steady_clock::now();
    double x = 1.0;
    for (long i = 0; i < steps; ++i) {
        x = x * 0.999999 + 1e-6;
        // An empty instruction that claims to change x: the compiler must do every step
        // (without it, g++ -O3 dropped the loop).
        asm volatile("" : "+x"(x));
    }
    chainResult.store(x, std::memory_order_relaxed);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

bool pinTo(int cpu)
{
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(cpu, &set);
    return pthread_setaffinity_np(pthread_self(), sizeof(set), &set) == 0;
}

// The chain's time on `cpu`, run by a thread pinned to it; negative if it cannot be pinned.
double secondsOn(int cpu, long steps)
{
    double seconds = -1;
    std::thread worker([&] {
        if (pinTo(cpu)) seconds = chainSeconds(steps);
    });
    worker.join();
    return seconds;
}

// The chain's time on every CPU at once, one pinned thread each.
std::vector<double> secondsTogether(const std::vector<int>& cpus, long steps)
{
    std::vector<double> seconds(cpus.size(), -1);
    std::vector<std::thread> workers;
    for (std::size_t k = 0; k < cpus.size(); ++k) {
        workers.emplace_back([&, k] {
            if (pinTo(cpus[k])) seconds[k] = chainSeconds(steps);
        });
    }
    for (auto& w : workers) w.join();
    return seconds;
}

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv)
{
    const int rounds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 7;
    cpu_set_t allowed;
    CPU_ZERO(&allowed);
    if (sched_getaffinity(0, sizeof(allowed), &allowed) != 0) {
        std::fprintf(stderr, "keelson-cpu-speeds: cannot read the CPUs this process may use\n");
        return 1;
    }
    std::vector<int> cpus;
    for (int c = 0; c < CPU_SETSIZE; ++c) {
        if (CPU_ISSET(c, &allowed)) cpus.push_back(c);
    }
    // About 0.3 s a chain on a 2 GHz core (4 cycles a step).
    const long steps = 150'000'000;
    std::printf("a chain of %ld dependent multiply-adds per CPU, %d rounds; seconds\n", steps,
                rounds);
    std::vector<std::vector<double>> alone(cpus.size()), together(cpus.size());
    for (int r = 0; r < rounds; ++r) {
        std::printf("round %d  alone:", r + 1);
        for (std::size_t k = 0; k < cpus.size(); ++k) {
            alone[k].push_back(secondsOn(cpus[k], steps));
            std::printf(" cpu%d %.3f", cpus[k], alone[k].back());
        }
        const std::vector<double> both = secondsTogether(cpus, steps);
        std::printf("  all at once:");
        for (std::size_t k = 0; k < cpus.size(); ++k) {
            together[k].push_back(both[k]);
            std::printf(" cpu%d %.3f", cpus[k], both[k]);
        }
        std::printf("\n");
    }
    std::printf("\n   cpu   alone best  median   all at once best  median\n");
    double slowest = 0, fastest = 1e300, slowestTogether = 0, fastestTogether = 1e300;
    for (std::size_t k = 0; k < cpus.size(); ++k) {
        const double m = median(alone[k]);
        const double mt = median(together[k]);
        slowest = std::max(slowest, m);
        fastest = std::min(fastest, m);
        slowestTogether = std::max(slowestTogether, mt);
        fastestTogether = std::min(fastestTogether, mt);
        std::printf("%6d   %9.3f  %6.3f   %15.3f  %6.3f\n", cpus[k],
                    *std::min_element(alone[k].begin(), alone[k].end()), m,
                    *std::min_element(together[k].begin(), together[k].end()), mt);
    }
    std::printf("slowest CPU's median against the fastest's: alone %.2fx, all at once %.2fx\n",
                slowest / fastest, slowestTogether / fastestTogether);
    return 0;
}
