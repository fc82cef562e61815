#pragma once
// When a callback runs: every N time steps, or every T seconds of simulated time.

#include <cmath>
#include <limits>

namespace keelson {

struct Schedule {
    enum class Kind { EveryStep, StepInterval, TimeInterval };
    Kind kind = Kind::EveryStep;
    long steps = 1;
    double interval = 0;  // [s] for TimeInterval

    static Schedule everyStep() { return {}; }
    static Schedule everySteps(long n) { return {Kind::StepInterval, n, 0}; }
    static Schedule everySeconds(double t) { return {Kind::TimeInterval, 1, t}; }

    // Is a callback due after step `step` that ended at `time`, when it last ran at
    // `lastTime`? Time intervals tolerate round-off of a small fraction of the step.
    bool due(long step, double time, double lastTime, double deltaT) const
    {
        switch (kind) {
        case Kind::EveryStep: return true;
        case Kind::StepInterval: return steps > 0 && step % steps == 0;
        case Kind::TimeInterval: return time >= nextTime(lastTime) - 1e-6 * deltaT;
        }
        return false;
    }
    // For time intervals, the next multiple of the interval after `lastTime`.
    double nextTime(double lastTime) const
    {
        if (kind != Kind::TimeInterval || interval <= 0) {
            return std::numeric_limits<double>::infinity();
        }
        return (std::floor(lastTime / interval + 1e-9) + 1) * interval;
    }
};

}  // namespace keelson
