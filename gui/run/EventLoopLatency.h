#pragma once
// Measures how responsive the GUI thread is: a precise timer asks to fire every `period`;
// the lateness of each firing (time since the previous one, less the period) is how long
// the event loop was busy with something else. The workbench shows it in the status bar
// during a run; the GUI test asserts it (target < 100 ms, issue 4).

#include <vector>

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

namespace keelson::gui {

class EventLoopLatency : public QObject {
    Q_OBJECT
public:
    explicit EventLoopLatency(int periodMilliseconds = 10, QObject* parent = nullptr);

    void start();  // clears earlier samples
    void stop();
    bool isRunning() const { return timer_.isActive(); }

    long sampleCount() const { return static_cast<long>(lateness_.size()); }
    double maximumMilliseconds() const;
    double meanMilliseconds() const;
    // The fraction `q` in [0, 1] of the samples are at most this late.
    double quantileMilliseconds(double q) const;

private:
    void onTimeout();

    int period_;
    QTimer timer_;
    QElapsedTimer clock_;
    qint64 last_ = 0;
    std::vector<double> lateness_;  // [ms]
};

}  // namespace keelson::gui
