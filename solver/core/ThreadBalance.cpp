#include "solver/core/ThreadBalance.h"

#include <algorithm>
#include <cmath>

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

}  // namespace

ThreadBalance& ThreadBalance::ofThisThread()
{
    thread_local ThreadBalance balance;
    return balance;
}

void ThreadBalance::prepare(int threads)
{
    if (threads == threads_) return;
    threads_ = std::max(threads, 1);
    cuts_.resize(static_cast<std::size_t>(threads_) + 1);
    for (int t = 0; t <= threads_; ++t) {
        cuts_[static_cast<std::size_t>(t)] = static_cast<Scalar>(t) / threads_;
    }
    slots_.assign(static_cast<std::size_t>(threads_), Slot{});
    relativeSpeeds_.assign(static_cast<std::size_t>(threads_), {});
    for (auto& speeds : relativeSpeeds_) speeds.reserve(kRegionsPerMove);
}

void ThreadBalance::update()
{
    if (threads_ <= 1) return;
    const auto T = static_cast<std::size_t>(threads_);
    // This region's speeds (items per busy second), each against their mean: the threads
    // ran the same loops, so the ratio is theirs and not the loops'. Called after every
    // region: nothing here allocates until the cuts move.
    const auto speedOf = [](const Slot& s) { return s.items / s.busy; };
    Scalar mean = 0;
    bool measured = true;
    for (const Slot& s : slots_) {
        measured = measured && s.busy >= kLeastMeasuredSeconds && s.items > 0;
        if (measured) mean += speedOf(s) / threads_;
    }
    measured = measured && mean > 0 && std::isfinite(mean);
    if (measured) {
        for (std::size_t t = 0; t < T; ++t) relativeSpeeds_[t].push_back(speedOf(slots_[t]) / mean);
    }
    std::fill(slots_.begin(), slots_.end(), Slot{});
    if (!measured || relativeSpeeds_[0].size() < static_cast<std::size_t>(kRegionsPerMove)) return;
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
    const Scalar equal = 1.0 / threads_;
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

}  // namespace keelson
