#pragma once
// The live plots of a run, in tabs: initial residuals per equation (logarithmic), Courant
// numbers and time step, water volume, and every monitor of the case's monitors CSV
// (probes, gauges, fronts, forces, motions: one plot per kind and unit). Step samples
// arrive in batches from the run controller; the monitors file is followed as it grows.
// The plots are redrawn on a timer, three times a second, when there is something new, so a
// fast solver cannot flood the GUI thread with redraws.

#include <map>
#include <memory>
#include <string>

#include <QElapsedTimer>
#include <QTabWidget>
#include <QTimer>
#include <vector>

#include "gui/run/RunSnapshot.h"

class QComboBox;
class QCustomPlot;
class QCPAxis;
class QCPGraph;

namespace keelson::gui {

class MonitorFileFollower;

class LivePlots : public QTabWidget {
    Q_OBJECT
public:
    explicit LivePlots(QWidget* parent = nullptr);
    ~LivePlots() override;

    // Empties every plot (a new run).
    void clear();
    // The case's time span [s]: the time axes of plots without data show it, so that an
    // empty plot before a run reads as the run to come.
    void setTimeSpan(double start, double end);
    void addSteps(const StepBatch& steps);
    // Starts following the monitors CSV of a run (read at each redraw).
    void followMonitors(const QString& file);
    // Reads the monitors to their end and stops following.
    void finishMonitors();

    // For tests and the status bar.
    long sampleCount() const { return samples_; }
    long redrawCount() const { return redraws_; }
    // How long new steps waited to be drawn: the fraction `q` of the redraws came within
    // this many milliseconds of the first step they drew.
    double drawDelayQuantile(double q) const;
    QCustomPlot* residuals() const { return residuals_; }
    QCustomPlot* courant() const { return courant_; }
    QCustomPlot* waterVolume() const { return water_; }
    QCustomPlot* monitors() const { return monitors_; }
    QStringList monitorGroups() const;
    void showMonitorGroup(const QString& group);

signals:
    // Every redraw tick (three times a second), so that other live displays can update in
    // the same repaint of the window.
    void ticked();

private:
    QCustomPlot* makePlot(const QString& exportName, const QString& xLabel, const QString& yLabel);
    QCPGraph* graphFor(QCustomPlot* plot, std::map<std::string, QCPGraph*>& graphs,
                       const std::string& name, QCPAxis* valueAxis = nullptr);
    void redraw();
    void pollMonitors();
    void rebuildMonitorPlot();

    QCustomPlot* residuals_;
    QCustomPlot* courant_;
    QCustomPlot* water_;
    QCustomPlot* monitors_;
    QComboBox* monitorGroup_;
    std::map<std::string, QCPGraph*> residualGraphs_, courantGraphs_, waterGraphs_;
    std::unique_ptr<MonitorFileFollower> follower_;
    std::size_t monitorRowsShown_ = 0;
    QTimer redrawTimer_;
    bool dirty_ = false;
    std::map<QCustomPlot*, bool> stale_;  // replotted when its tab is shown
    long samples_ = 0;
    double spanStart_ = 0, spanEnd_ = 1;  // [s]
    long redraws_ = 0;
    QElapsedTimer waiting_;           // since the oldest step not drawn yet
    std::vector<double> drawDelays_;  // [ms]
};

}  // namespace keelson::gui
