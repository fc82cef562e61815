#include "gui/run/RunProgress.h"

namespace keelson::gui {

namespace {
constexpr int Resolution = 1000;  // the bar counts in thousandths of the time range
}

RunProgress::RunProgress(QWidget* parent) : QProgressBar(parent)
{
    setRange(0, Resolution);
    setValue(0);
    setTextVisible(true);
    setFormat(tr("no run"));
    setMinimumWidth(380);
}

void RunProgress::begin(double startTime, double endTime)
{
    startTime_ = startTime;
    endTime_ = endTime;
    estimate_.clear();
    last_.reset();
    setValue(0);
    setFormat(tr("setting up the case..."));
}

void RunProgress::addSteps(const StepBatch& steps)
{
    if (steps->empty()) return;
    for (const StepSample& s : *steps) estimate_.add(s.time, s.wallSeconds);
    last_ = steps->back();
}

void RunProgress::refresh()
{
    if (!last_) return;
    const StepSample last = *last_;
    last_.reset();
    const double span = endTime_ - startTime_;
    const double fraction = span > 0 ? (last.time - startTime_) / span : 1.0;
    setValue(static_cast<int>(std::clamp(fraction, 0.0, 1.0) * Resolution));
    const auto left = estimate_.secondsLeft(endTime_);
    const QString remaining = left ? tr(", about %1 left").arg(QString::fromStdString(durationText(*left)))
                                   : QString();
    setFormat(tr("t = %1 of %2 s, step %3%4")
                  .arg(last.time, 0, 'f', 4)
                  .arg(endTime_)
                  .arg(last.step)
                  .arg(remaining));
}

void RunProgress::end(const QString& text)
{
    refresh();
    setFormat(text);
}

}  // namespace keelson::gui
