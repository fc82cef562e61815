#include "solver/core/ThreadBalance.h"

#include <algorithm>
#include <cmath>

namespace keelson {

namespace {

// Busy time (summed over the threads) to gather before the cuts move: some tens of loops,
// so that one loop a thread lost to the host (a virtual CPU taken away for a moment) does
// not swing them.
constexpr Scalar kSecondsPerMove = 0.02;
// How far the cuts move towards the measured speeds in one move: part of the way, so that
// they settle instead of swinging.
constexpr Scalar kStep = 0.5;
// Differences in share smaller than this are left alone: the parts stay where the data
// already is.
constexpr Scalar kDeadBand = 0.01;
// No thread takes less than this fraction, or more than 2 − this, of an equal part.
constexpr Scalar kLeastOfEqualPart = 0.4;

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
}

void ThreadBalance::update()
{
    if (threads_ <= 1) return;
    Scalar busy = 0;
    for (const Slot& s : slots_) busy += s.busy;
    if (busy < kSecondsPerMove) return;
    const auto T = static_cast<std::size_t>(threads_);
    std::vector<Scalar> speed(T);
    Scalar totalSpeed = 0;
    bool complete = true;
    for (std::size_t t = 0; t < T; ++t) {
        complete = complete && slots_[t].busy > 0 && slots_[t].items > 0;
        speed[t] = complete ? slots_[t].items / slots_[t].busy : 0;
        totalSpeed += speed[t];
    }
    slots_.assign(T, Slot{});
    if (!complete || !(totalSpeed > 0) || !std::isfinite(totalSpeed)) return;
    const Scalar equal = 1.0 / threads_;
    std::vector<Scalar> share(T);
    bool moved = false;
    Scalar sum = 0;
    for (std::size_t t = 0; t < T; ++t) {
        const Scalar now = cuts_[t + 1] - cuts_[t];
        const Scalar target = speed[t] / totalSpeed;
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
