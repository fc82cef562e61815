// How fast each CPU of this machine computes, alone and while the other CPUs are busy
// too: a static partition of a parallel loop gives every thread the same share, so the
// loop lasts as long as the slowest CPU takes for its share. On a virtual machine one CPU
// can be much slower than another for minutes at a time (its host core is shared), which
// no change to the code undoes; this tells whether it is so when a benchmark runs.
//
// Two kinds of work, each timed per round on every CPU in turn, pinned to it, and then on
// all CPUs at once, one thread pinned to each:
// - a fixed chain of dependent multiply-adds (registers only, no memory traffic);
// - sweeps of a = b + s c over three lists of 3.5 MB together, the size of the pressure
//   matrix and its vectors on the 36,288-cell dam break: work that lives in the caches.
//   On the project's virtual machine the two CPUs ran the chain equally fast while CPU 0
//   took 1.3-1.5x as long as CPU 1 for such sweeps (and for a whole one-thread dam break
//   run, 21-26 s against 18-20 s pinned; tests/benchmarks/README.md, session 13): the
//   chain alone does not see it.
// It prints every round, then per CPU the best and the median over the rounds, and the
// slowest CPU's median against the fastest's. For the sweeps also the most that all CPUs
// together can do against the fastest alone, Σ_k t_fastest alone / t_k at once: a loop
// shared by measured speeds cannot run faster than that on all of them, which bounds the
// speed-up of a many-thread run over a one-thread run on the fastest CPU. The last line
// gives both ratios and that bound.
//
//   keelson-cpu-speeds [rounds]      (default 7; Linux only)

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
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

// Seconds for `sweeps` sweeps of a = b + s c over lists of `n` doubles each, the lists
// allocated and first written by the calling thread (so on its CPU's side of the caches)
// and swept once before the clock starts.
double sweepSeconds(std::size_t n, int sweeps)
{
    std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
    const double s = 0.5;
    const auto sweep = [&] {
        for (std::size_t i = 0; i < n; ++i) a[i] = b[i] + s * c[i];
        asm volatile("" : : "r"(a.data()) : "memory");
    };
    sweep();
    const auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < sweeps; ++k) sweep();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    chainResult.store(a[n / 2], std::memory_order_relaxed);
    return seconds;
}

using Work = std::function<double()>;

// The work's time on `cpu`, run by a thread pinned to it; negative if it cannot be pinned.
double secondsOn(int cpu, const Work& work)
{
    double seconds = -1;
    std::thread worker([&] {
        if (pinTo(cpu)) seconds = work();
    });
    worker.join();
    return seconds;
}

// The work's time on every CPU at once, one pinned thread each.
std::vector<double> secondsTogether(const std::vector<int>& cpus, const Work& work)
{
    std::vector<double> seconds(cpus.size(), -1);
    std::vector<std::thread> workers;
    for (std::size_t k = 0; k < cpus.size(); ++k) {
        workers.emplace_back([&, k] {
            if (pinTo(cpus[k])) seconds[k] = work();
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
    // About 0.25-0.3 s each here: the chain 4 cycles a step, a sweep of the lists
    // (3 x 145,152 doubles, 3.5 MB) about 50 us.
    const long steps = 150'000'000;
    const std::size_t listLength = 145'152;
    const int sweeps = 5000;
    struct Kind {
        const char* name;
        Work work;
        std::vector<std::vector<double>> alone, together;
    };
    std::vector<Kind> kinds;
    kinds.push_back({"chain", [=] { return chainSeconds(steps); }, {}, {}});
    kinds.push_back({"lists", [=] { return sweepSeconds(listLength, sweeps); }, {}, {}});
    std::printf(
        "per CPU: a chain of %ld dependent multiply-adds, and %d sweeps of a = b + s c "
        "over lists of 3.5 MB; %d rounds; seconds\n",
        steps, sweeps, rounds);
    for (Kind& kind : kinds) {
        kind.alone.resize(cpus.size());
        kind.together.resize(cpus.size());
    }
    for (int r = 0; r < rounds; ++r) {
        for (Kind& kind : kinds) {
            std::printf("round %d %s  alone:", r + 1, kind.name);
            for (std::size_t k = 0; k < cpus.size(); ++k) {
                kind.alone[k].push_back(secondsOn(cpus[k], kind.work));
                std::printf(" cpu%d %.3f", cpus[k], kind.alone[k].back());
            }
            const std::vector<double> all = secondsTogether(cpus, kind.work);
            std::printf("  all at once:");
            for (std::size_t k = 0; k < cpus.size(); ++k) {
                kind.together[k].push_back(all[k]);
                std::printf(" cpu%d %.3f", cpus[k], all[k]);
            }
            std::printf("\n");
        }
    }
    std::string summary;
    for (Kind& kind : kinds) {
        std::printf("\n%s   cpu   alone best  median   all at once best  median\n", kind.name);
        double slowest = 0, fastest = 1e300, slowestTogether = 0, fastestTogether = 1e300;
        std::vector<double> medianTogether;
        for (std::size_t k = 0; k < cpus.size(); ++k) {
            const double m = median(kind.alone[k]);
            const double mt = median(kind.together[k]);
            medianTogether.push_back(mt);
            slowest = std::max(slowest, m);
            fastest = std::min(fastest, m);
            slowestTogether = std::max(slowestTogether, mt);
            fastestTogether = std::min(fastestTogether, mt);
            std::printf("%s %6d   %9.3f  %6.3f   %15.3f  %6.3f\n", kind.name, cpus[k],
                        *std::min_element(kind.alone[k].begin(), kind.alone[k].end()), m,
                        *std::min_element(kind.together[k].begin(), kind.together[k].end()), mt);
        }
        char line[160];
        std::snprintf(line, sizeof line, "%s%s alone %.2fx, all at once %.2fx",
                      summary.empty() ? "" : "; ", kind.name, slowest / fastest,
                      slowestTogether / fastestTogether);
        summary += line;
        if (kind.name == std::string("lists")) {
            double bound = 0;
            for (double mt : medianTogether) bound += fastest / mt;
            std::snprintf(line, sizeof line,
                          "; all CPUs at most %.2fx the fastest alone on the lists", bound);
            summary += line;
        }
    }
    std::printf("slowest CPU's median against the fastest's: %s\n", summary.c_str());
    return 0;
}
