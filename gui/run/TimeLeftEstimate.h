#pragma once
// How long a run still needs: the simulated time left divided by the recent rate of
// progress (simulated seconds per wall-clock second over the last `window` of wall time).
// A recent window follows a run whose time step shrinks (a dam break as the surge hits
// the wall) better than the average since the start.

#include <deque>
#include <optional>
#include <string>
#include <utility>

namespace keelson::gui {

class TimeLeftEstimate {
public:
    explicit TimeLeftEstimate(double windowSeconds = 20.0) : window_(windowSeconds) {}

    void clear() { samples_.clear(); }
    // The simulated time reached after `wallSeconds` of running.
    void add(double simulatedTime, double wallSeconds);
    // Wall seconds to reach `endTime`; nullopt until two samples span some wall time.
    std::optional<double> secondsLeft(double endTime) const;

private:
    double window_;
    std::deque<std::pair<double, double>> samples_;  // (wall, simulated)
};

// "2 h 05 min", "3 min 20 s", "12 s".
std::string durationText(double seconds);

}  // namespace keelson::gui
