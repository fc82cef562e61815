#include "gui/run/TimeLeftEstimate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace keelson::gui {

void TimeLeftEstimate::add(double simulatedTime, double wallSeconds)
{
    samples_.emplace_back(wallSeconds, simulatedTime);
    // Keep one sample older than the window, so the window is always spanned.
    while (samples_.size() > 2 && samples_[1].first < wallSeconds - window_) samples_.pop_front();
}

std::optional<double> TimeLeftEstimate::secondsLeft(double endTime) const
{
    if (samples_.size() < 2) return std::nullopt;
    const auto& [wall1, sim1] = samples_.back();
    // The progress at the start of the window, interpolated between the samples around it.
    auto [wall0, sim0] = samples_.front();
    const double start = wall1 - window_;
    if (wall0 < start) {
        const auto& [wallNext, simNext] = samples_[1];
        if (wallNext > wall0) {
            sim0 += (simNext - sim0) * (start - wall0) / (wallNext - wall0);
            wall0 = start;
        }
    }
    if (!(wall1 > wall0) || !(sim1 > sim0)) return std::nullopt;
    const double rate = (sim1 - sim0) / (wall1 - wall0);
    return std::max(0.0, endTime - sim1) / rate;
}

std::string durationText(double seconds)
{
    const long s = std::lround(std::max(0.0, seconds));
    char text[32];
    if (s >= 3600) {
        std::snprintf(text, sizeof text, "%ld h %02ld min", s / 3600, (s % 3600) / 60);
    } else if (s >= 60) {
        std::snprintf(text, sizeof text, "%ld min %02ld s", s / 60, s % 60);
    } else {
        std::snprintf(text, sizeof text, "%ld s", s);
    }
    return text;
}

}  // namespace keelson::gui
