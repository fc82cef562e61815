#include "solver/simulation/Simulation.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace keelson {

Simulation::Simulation(TwoPhasePimple& model, TimeControls controls)
    : model_(model),
      controls_(controls),
      time_(controls.startTime),
      deltaT_(controls.deltaT),
      naturalDeltaT_(controls.deltaT)
{
    if (!(controls_.endTime > controls_.startTime)) {
        throw std::invalid_argument("end time must be after the start time");
    }
    if (!(controls_.deltaT > 0)) throw std::invalid_argument("time step must be positive");
    lastReport_.time = time_;
    lastReport_.endTime = controls_.endTime;
}

void Simulation::addCallback(const std::string& name, Schedule schedule, Callback callback)
{
    callbacks_.push_back({name, schedule, std::move(callback), time_});
}

void Simulation::addInitialCallback(const std::string& name, Callback callback)
{
    initialCallbacks_.push_back({name, Schedule::everyStep(), std::move(callback), time_});
}

Scalar Simulation::chooseDeltaT()
{
    Scalar dt = deltaT_;
    if (controls_.adjustTimeStep && step_ > 0) {
        const Scalar co = model_.courantNumber(deltaT_);
        const Scalar alphaCo = model_.interfaceCourantNumber(deltaT_);
        const Scalar factor = std::min(controls_.maxCo / (co + 1e-300),
                                       controls_.maxAlphaCo / (alphaCo + 1e-300));
        // Growth limited to 20 % a step (and damped a little further above 1) to avoid
        // oscillating step sizes. It grows from the step the Courant limit allowed, not
        // from one shortened to land on a write time, so frequent writes do not hold the
        // step down.
        const Scalar base = std::max(deltaT_, std::min(naturalDeltaT_, factor * deltaT_));
        dt = std::min({factor * deltaT_, (1 + 0.1 * factor) * base, 1.2 * base});
        dt = std::min(dt, controls_.maxDeltaT);
    } else if (controls_.adjustTimeStep) {
        dt = std::min(dt, controls_.maxDeltaT);
    }
    naturalDeltaT_ = dt;
    // Land exactly on the next scheduled time (writes) and on the end time.
    Scalar next = controls_.endTime;
    for (const Entry& e : callbacks_) next = std::min(next, e.schedule.nextTime(e.lastTime));
    const Scalar remaining = next - time_;
    if (remaining > 0) {
        const Scalar nSteps = std::max(1.0, std::ceil(remaining / dt - 1e-6));
        dt = remaining / nSteps;
    }
    return dt;
}

bool Simulation::step()
{
    if (!initialised_) {
        started_ = std::chrono::steady_clock::now();
        lastReport_.waterVolume = model_.waterVolume();
        lastReport_.courant = model_.courantNumber(deltaT_);
        for (Entry& e : initialCallbacks_) e.callback(*this, lastReport_);
        initialised_ = true;
    }
    if (finished()) return false;
    const Scalar dt = chooseDeltaT();
    StepReport report;
    try {
        report.diagnostics = model_.advance(dt);
    } catch (const std::runtime_error& e) {
        std::ostringstream s;
        s << "diverged at step " << step_ + 1 << ", t = " << time_ + dt << " s: " << e.what();
        throw SimulationDiverged(s.str(), step_ + 1, time_ + dt);
    }
    deltaT_ = dt;
    time_ += dt;
    ++step_;
    report.step = step_;
    report.time = time_;
    report.deltaT = dt;
    report.endTime = controls_.endTime;
    report.courant = model_.courantNumber(dt);
    report.interfaceCourant = model_.interfaceCourantNumber(dt);
    report.waterVolume = model_.waterVolume();
    report.wallSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    if (!(report.courant <= controls_.divergenceCourant)) {
        std::ostringstream s;
        s << "diverged at step " << step_ << ", t = " << time_ << " s: Courant number "
          << report.courant << " exceeds the limit " << controls_.divergenceCourant;
        throw SimulationDiverged(s.str(), step_, time_);
    }
    lastReport_ = report;
    for (Entry& e : callbacks_) {
        if (e.schedule.due(step_, time_, e.lastTime, dt) || finished()) {
            e.callback(*this, report);
            e.lastTime = time_;
        }
    }
    return true;
}

bool Simulation::run(const std::atomic<bool>* stop)
{
    while (!finished()) {
        if (stop && stop->load()) return false;
        step();
    }
    if (!initialised_) step();
    return true;
}

}  // namespace keelson
