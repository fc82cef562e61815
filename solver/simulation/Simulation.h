#pragma once
// The time loop, apart from the physics (STYLE.md, Oceananigans): owns time, the time
// step and its adaptation, the stop criteria, and the callbacks (monitors, writers,
// figures) with their schedules. The model advances one step when asked.
//
// Adaptive time step (as OpenFOAM's interFoam with adjustTimeStep): the new step is
//   Δt_new = min(Δt · min(Co_max/Co, α_max/Co_α), 1.2 Δt, Δt_max)
// and is shortened so that time-interval callbacks (writes) land exactly on their times.

#include <atomic>
#include <chrono>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "solver/algorithms/TwoPhasePimple.h"
#include "solver/simulation/Schedule.h"

namespace keelson {

struct TimeControls {
    Scalar startTime = 0;     // [s]
    Scalar endTime = 1;       // [s]
    Scalar deltaT = 1e-3;     // initial or fixed step [s]
    bool adjustTimeStep = true;
    Scalar maxCo = 1;
    Scalar maxAlphaCo = 1;
    Scalar maxDeltaT = 1;     // [s]
    Scalar divergenceCourant = 20;  // a Courant number above this stops the run
};

struct StepReport {
    long step = 0;
    Scalar time = 0;         // at the end of the step [s]
    Scalar deltaT = 0;       // of the step just taken [s]
    Scalar endTime = 0;      // [s]
    Scalar courant = 0;
    Scalar interfaceCourant = 0;
    Scalar waterVolume = 0;  // [m³]
    double wallSeconds = 0;  // since the run began
    StepDiagnostics diagnostics;
};

// Thrown when the solution diverges; says where and when.
class SimulationDiverged : public std::runtime_error {
public:
    SimulationDiverged(const std::string& what, long step, Scalar time)
        : std::runtime_error(what), step_(step), time_(time) {}
    long step() const { return step_; }
    Scalar time() const { return time_; }

private:
    long step_;
    Scalar time_;
};

class Simulation {
public:
    using Callback = std::function<void(const Simulation&, const StepReport&)>;

    Simulation(TwoPhasePimple& model, TimeControls controls);

    void addCallback(const std::string& name, Schedule schedule, Callback callback);
    // Callbacks that also run once before the first step (writing the initial state).
    void addInitialCallback(const std::string& name, Callback callback);

    // Runs to the end time or until `stop` becomes true. Returns true when the end time
    // was reached. Throws SimulationDiverged.
    bool run(const std::atomic<bool>* stop = nullptr);
    // Takes one step (and runs the callbacks that are due); false once at the end time.
    bool step();

    Scalar time() const { return time_; }
    long stepCount() const { return step_; }
    Scalar deltaT() const { return deltaT_; }
    const TimeControls& controls() const { return controls_; }
    const TwoPhasePimple& model() const { return model_; }
    bool finished() const { return time_ >= controls_.endTime - 1e-9 * controls_.deltaT; }
    const StepReport& lastReport() const { return lastReport_; }

private:
    struct Entry {
        std::string name;
        Schedule schedule;
        Callback callback;
        Scalar lastTime = 0;
    };
    Scalar chooseDeltaT();

    TwoPhasePimple& model_;
    TimeControls controls_;
    Scalar time_;
    Scalar deltaT_;
    Scalar naturalDeltaT_;  // the last step before shortening it to land on a write time
    long step_ = 0;
    bool initialised_ = false;
    std::vector<Entry> callbacks_;
    std::vector<Entry> initialCallbacks_;
    StepReport lastReport_;
    std::chrono::steady_clock::time_point started_;
};

}  // namespace keelson
