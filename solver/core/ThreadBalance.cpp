#include "solver/core/ThreadBalance.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>

namespace keelson {

namespace {

// Regions whose parts took less than this on some thread are not measured: their times
// are mostly the clock's and the barrier's.
constexpr Scalar kLeastMeasuredSeconds = 20e-6;
// How far the cuts move towards the measured speeds in one move: part of the way, so that
// they settle instead of swinging.
constexpr Scalar kStep = 0.5;
// Differences in share smaller than this are left alone: the parts stay where the data
// already is.
constexpr Scalar kDeadBand = 0.01;
// No thread takes less than this fraction, or more than 2 − this, of an equal part.
constexpr Scalar kLeastOfEqualPart = 0.4;

Scalar median(std::vector<Scalar> v)
{
    const auto middle = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
    std::nth_element(v.begin(), middle, v.end());
    return *middle;
}

std::atomic<int> loopSiteCount{0};

// The sites' names, by number (registered from inside regions too).
std::mutex loopSiteNamesMutex;
std::vector<std::string>& loopSiteNames()
{
    static std::vector<std::string> names;
    return names;
}

}  // namespace

void LoopCuts::reset(int threads)
{
    threads = std::max(threads, 1);
    cuts_.resize(static_cast<std::size_t>(threads) + 1);
    for (int t = 0; t <= threads; ++t) {
        cuts_[static_cast<std::size_t>(t)] = static_cast<Scalar>(t) / threads;
    }
    slots_.assign(static_cast<std::size_t>(threads), Slot{});
    relativeSpeeds_.assign(static_cast<std::size_t>(threads), {});
    idle_ = 0;
    busy_ = 0;
}

void LoopCuts::update(int regionsPerMove)
{
    const std::size_t T = slots_.size();
    if (T == 1) {
        busy_ += slots_[0].busy;
        slots_[0] = Slot{};
    }
    if (T <= 1) return;
    // This region's speeds (items per busy second), each against their mean: the threads
    // ran the same loops, so the ratio is theirs and not the loops'. Called after every
    // region: nothing here allocates until the first moves.
    const auto speedOf = [](const Slot& s) { return s.items / s.busy; };
    Scalar mean = 0;
    Scalar longest = 0;
    bool measured = true;
    for (const Slot& s : slots_) {
        longest = std::max(longest, s.busy);
        measured = measured && s.busy >= kLeastMeasuredSeconds && s.items > 0;
        if (measured) mean += speedOf(s) / static_cast<Scalar>(T);
    }
    for (const Slot& s : slots_) {
        idle_ += longest - s.busy;
        busy_ += s.busy;
    }
    measured = measured && mean > 0 && std::isfinite(mean);
    if (measured) {
        for (std::size_t t = 0; t < T; ++t) relativeSpeeds_[t].push_back(speedOf(slots_[t]) / mean);
    }
    std::fill(slots_.begin(), slots_.end(), Slot{});
    if (!measured || relativeSpeeds_[0].size() < static_cast<std::size_t>(regionsPerMove)) return;
    // The median over the regions: a thread whose CPU was taken away during a few of them
    // (the host running something else) is not slower in the others, and giving it less
    // would only leave the other waiting when it runs at full speed.
    std::vector<Scalar> typical(T);
    Scalar total = 0;
    for (std::size_t t = 0; t < T; ++t) {
        typical[t] = median(relativeSpeeds_[t]);
        total += typical[t];
        relativeSpeeds_[t].clear();
    }
    const Scalar equal = 1.0 / static_cast<Scalar>(T);
    std::vector<Scalar> share(T);
    bool moved = false;
    Scalar sum = 0;
    for (std::size_t t = 0; t < T; ++t) {
        const Scalar now = cuts_[t + 1] - cuts_[t];
        const Scalar target = typical[t] / total;
        share[t] = std::abs(target - now) < kDeadBand ? now : now + kStep * (target - now);
        share[t] = std::clamp(share[t], kLeastOfEqualPart * equal, (2 - kLeastOfEqualPart) * equal);
        moved = moved || share[t] != now;
        sum += share[t];
    }
    if (!moved) return;
    for (std::size_t t = 0; t < T; ++t) cuts_[t + 1] = cuts_[t] + share[t] / sum;
    cuts_[T] = 1;
}

ThreadBalance& ThreadBalance::ofThisThread()
{
    thread_local ThreadBalance balance;
    return balance;
}

int ThreadBalance::registerLoopSite(const char* name)
{
    const std::lock_guard<std::mutex> lock(loopSiteNamesMutex);
    const int site = loopSiteCount.load();
    loopSiteNames().emplace_back(name);
    loopSiteCount.store(site + 1);
    return site;
}

int ThreadBalance::loopSitesRegistered()
{
    return loopSiteCount.load();
}

void ThreadBalance::prepare(int threads)
{
    if (threads != threads_) {
        threads_ = std::max(threads, 1);
        overall_.reset(threads_);
        for (Site& s : sites_) s.cuts.reset(threads_);
    }
    const auto known = static_cast<std::size_t>(loopSitesRegistered());
    if (sites_.size() < known) {
        const std::size_t first = sites_.size();
        sites_.resize(known);
        for (std::size_t s = first; s < known; ++s) sites_[s].cuts.reset(threads_);
        sitesInRegion_.reserve(known);
    }
}

void ThreadBalance::update()
{
    overall_.update(kRegionsPerMove);
    for (int site : sitesInRegion_) {
        Site& s = sites_[static_cast<std::size_t>(site)];
        s.cuts.update(kSiteRegionsPerMove);
        s.ranInRegion = false;
    }
    sitesInRegion_.clear();
}

Scalar ThreadBalance::idleSecondsAtSites() const
{
    Scalar idle = 0;
    for (const Site& s : sites_) idle += s.cuts.idleSeconds();
    return idle;
}

std::vector<ThreadBalance::SiteTimes> ThreadBalance::siteTimes() const
{
    std::vector<SiteTimes> times;
    const std::lock_guard<std::mutex> lock(loopSiteNamesMutex);
    for (std::size_t s = 0; s < sites_.size(); ++s) {
        times.push_back({loopSiteNames().at(s), sites_[s].cuts.busySeconds(),
                         sites_[s].cuts.idleSeconds(), sites_[s].cuts.share(0)});
    }
    return times;
}

Scalar ThreadBalance::busySecondsAtSites() const
{
    Scalar busy = 0;
    for (const Site& s : sites_) busy += s.cuts.busySeconds();
    return busy;
}

}  // namespace keelson
