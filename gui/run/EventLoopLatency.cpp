#include "gui/run/EventLoopLatency.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace keelson::gui {

EventLoopLatency::EventLoopLatency(int periodMilliseconds, QObject* parent)
    : QObject(parent), period_(periodMilliseconds)
{
    timer_.setTimerType(Qt::PreciseTimer);
    timer_.setInterval(period_);
    connect(&timer_, &QTimer::timeout, this, &EventLoopLatency::onTimeout);
}

void EventLoopLatency::start()
{
    lateness_.clear();
    clock_.start();
    last_ = clock_.nsecsElapsed();
    timer_.start();
}

void EventLoopLatency::stop() { timer_.stop(); }

void EventLoopLatency::onTimeout()
{
    const qint64 now = clock_.nsecsElapsed();
    const double sinceLast = static_cast<double>(now - last_) * 1e-6;
    last_ = now;
    lateness_.push_back(std::max(0.0, sinceLast - period_));
}

double EventLoopLatency::maximumMilliseconds() const
{
    return lateness_.empty() ? 0.0 : *std::max_element(lateness_.begin(), lateness_.end());
}

double EventLoopLatency::meanMilliseconds() const
{
    if (lateness_.empty()) return 0.0;
    return std::accumulate(lateness_.begin(), lateness_.end(), 0.0) / static_cast<double>(lateness_.size());
}

double EventLoopLatency::quantileMilliseconds(double q) const
{
    if (lateness_.empty()) return 0.0;
    std::vector<double> sorted = lateness_;
    std::sort(sorted.begin(), sorted.end());
    const auto index = static_cast<std::size_t>(std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(sorted.size() - 1)));
    return sorted[index];
}

}  // namespace keelson::gui
