#pragma once
// The run's progress in the status bar: simulated time against the end time, the step,
// and an estimate of the wall time left (TimeLeftEstimate.h).

#include <optional>

#include <QProgressBar>

#include "gui/run/RunSnapshot.h"
#include "gui/run/TimeLeftEstimate.h"

namespace keelson::gui {

class RunProgress : public QProgressBar {
    Q_OBJECT
public:
    explicit RunProgress(QWidget* parent = nullptr);

    void begin(double startTime, double endTime);
    // Takes the steps in; the bar shows them at the next refresh().
    void addSteps(const StepBatch& steps);
    void refresh();
    void end(const QString& text);

private:
    std::optional<StepSample> last_;
    double startTime_ = 0;
    double endTime_ = 1;
    TimeLeftEstimate estimate_;
};

}  // namespace keelson::gui
