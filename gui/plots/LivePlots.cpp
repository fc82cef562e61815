#include "gui/plots/LivePlots.h"

#include <algorithm>
#include <cmath>

#include <QComboBox>
#include <QVBoxLayout>

#include <qcustomplot.h>

#include "gui/plots/MonitorFileFollower.h"
#include "gui/plots/PlotTools.h"

namespace keelson::gui {

namespace {

// Three redraws a second: above the twice a second asked for with room for a late tick,
// and few enough repaints of the window (each one composes the whole window with the 3D
// view's OpenGL image).
constexpr int RedrawMilliseconds = 333;

// Columns of the monitors file drawn in their own tabs already, or not worth a curve.
bool shownElsewhere(const results::CsvColumn& column)
{
    static const QStringList names = {"time", "deltaT", "Courant", "interfaceCourant", "waterVolume",
                                      "wallTime", "pressureIterations", "alphaMin", "alphaMax"};
    const QString name = QString::fromStdString(column.name);
    return names.contains(name) || name.startsWith("residual:");
}

// "probe:rightWallImpact.p [Pa]" belongs to the group "probe [Pa]"; unprefixed columns go
// to a group of their own name.
QString groupOf(const results::CsvColumn& column)
{
    const QString name = QString::fromStdString(column.name);
    const int colon = name.indexOf(':');
    const QString kind = colon > 0 ? name.left(colon) : name;
    return column.unit.empty() ? kind : QStringLiteral("%1 [%2]").arg(kind, QString::fromStdString(column.unit));
}

QString curveName(const results::CsvColumn& column)
{
    const QString name = QString::fromStdString(column.name);
    const int colon = name.indexOf(':');
    return colon > 0 ? name.mid(colon + 1) : name;
}

}  // namespace

LivePlots::LivePlots(QWidget* parent) : QTabWidget(parent)
{
    residuals_ = makePlot("residuals", tr("time [s]"), tr("initial residual [-]"));
    residuals_->yAxis->setScaleType(QCPAxis::stLogarithmic);
    QSharedPointer<QCPAxisTickerLog> logTicker(new QCPAxisTickerLog);
    residuals_->yAxis->setTicker(logTicker);
    residuals_->yAxis->setNumberFormat("eb");
    residuals_->yAxis->setNumberPrecision(0);
    addTab(residuals_, tr("Residuals"));

    courant_ = makePlot("courant", tr("time [s]"), tr("Courant number [-]"));
    courant_->yAxis2->setVisible(true);
    courant_->yAxis2->setLabel(tr("time step \u0394t [s]"));
    addTab(courant_, tr("Courant && \u0394t"));

    water_ = makePlot("waterVolume", tr("time [s]"), tr("water volume [m\u00b3]"));
    addTab(water_, tr("Water volume"));

    auto* monitorsPage = new QWidget(this);
    auto* layout = new QVBoxLayout(monitorsPage);
    layout->setContentsMargins(0, 0, 0, 0);
    monitorGroup_ = new QComboBox(monitorsPage);
    monitorGroup_->setToolTip(tr("Monitors of the case, by kind and unit"));
    monitors_ = makePlot("monitors", tr("time [s]"), QString());
    layout->addWidget(monitorGroup_);
    layout->addWidget(monitors_, 1);
    addTab(monitorsPage, tr("Monitors"));
    connect(monitorGroup_, &QComboBox::currentTextChanged, this, [this] {
        monitorRowsShown_ = 0;
        rebuildMonitorPlot();
    });

    connect(this, &QTabWidget::currentChanged, this, [this] { redraw(); });
    redrawTimer_.setInterval(RedrawMilliseconds);
    connect(&redrawTimer_, &QTimer::timeout, this, &LivePlots::redraw);
    redrawTimer_.start();
}

LivePlots::~LivePlots() = default;

QCustomPlot* LivePlots::makePlot(const QString& exportName, const QString& xLabel, const QString& yLabel)
{
    auto* plot = new QCustomPlot(this);
    plot->xAxis->setLabel(xLabel);
    plot->yAxis->setLabel(yLabel);
    plot->legend->setVisible(false);
    plot->legend->setFont(QFont(font().family(), 8));
    plot->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);
    installPlotTools(plot, exportName);
    return plot;
}

QCPGraph* LivePlots::graphFor(QCustomPlot* plot, std::map<std::string, QCPGraph*>& graphs,
                              const std::string& name, QCPAxis* valueAxis)
{
    const auto it = graphs.find(name);
    if (it != graphs.end()) return it->second;
    QCPGraph* graph = plot->addGraph(plot->xAxis, valueAxis != nullptr ? valueAxis : plot->yAxis);
    graph->setName(QString::fromStdString(name));
    graph->setPen(QPen(curveColour(graph->name(), plot->graphCount() - 1), 1.5));
    graphs[name] = graph;
    return graph;
}

void LivePlots::clear()
{
    for (QCustomPlot* plot : {residuals_, courant_, water_, monitors_}) {
        plot->clearGraphs();
        plot->legend->setVisible(false);
        plot->xAxis->setRange(spanStart_, spanEnd_);
        plot->replot();
    }
    residualGraphs_.clear();
    courantGraphs_.clear();
    waterGraphs_.clear();
    follower_.reset();
    monitorGroup_->clear();
    monitorRowsShown_ = 0;
    samples_ = 0;
    dirty_ = false;
    waiting_.invalidate();
    drawDelays_.clear();
}

void LivePlots::setTimeSpan(double start, double end)
{
    if (!(end > start)) return;
    spanStart_ = start;
    spanEnd_ = end;
    for (QCustomPlot* plot : {residuals_, courant_, water_, monitors_}) {
        if (plot->graphCount() > 0) continue;
        plot->xAxis->setRange(start, end);
        plot->replot(QCustomPlot::rpQueuedReplot);
    }
}

void LivePlots::addSteps(const StepBatch& steps)
{
    for (const StepSample& s : *steps) {
        for (const auto& [field, residual] : s.residuals) {
            // A residual of exactly zero (a converged trivial solve) has no place on a log axis.
            if (residual > 0) graphFor(residuals_, residualGraphs_, field)->addData(s.time, residual);
        }
        graphFor(courant_, courantGraphs_, "Courant")->addData(s.time, s.courant);
        graphFor(courant_, courantGraphs_, "interface Courant")->addData(s.time, s.interfaceCourant);
        graphFor(courant_, courantGraphs_, "\u0394t", courant_->yAxis2)->addData(s.time, s.deltaT);
        graphFor(water_, waterGraphs_, "water volume")->addData(s.time, s.waterVolume);
        ++samples_;
    }
    if (!steps->empty() && !waiting_.isValid()) waiting_.start();
    dirty_ = dirty_ || !steps->empty();
}

double LivePlots::drawDelayQuantile(double q) const
{
    if (drawDelays_.empty()) return 0.0;
    std::vector<double> sorted = drawDelays_;
    std::sort(sorted.begin(), sorted.end());
    const auto index = static_cast<std::size_t>(std::ceil(std::clamp(q, 0.0, 1.0) * double(sorted.size() - 1)));
    return sorted[index];
}

void LivePlots::followMonitors(const QString& file)
{
    follower_ = std::make_unique<MonitorFileFollower>(file.toStdString());
    monitorRowsShown_ = 0;
}

void LivePlots::finishMonitors()
{
    pollMonitors();
    redraw();
    follower_.reset();
}

QStringList LivePlots::monitorGroups() const
{
    QStringList groups;
    for (int i = 0; i < monitorGroup_->count(); ++i) groups << monitorGroup_->itemText(i);
    return groups;
}

void LivePlots::showMonitorGroup(const QString& group) { monitorGroup_->setCurrentText(group); }

void LivePlots::pollMonitors()
{
    if (!follower_) return;
    try {
        if (!follower_->poll()) return;
    } catch (const std::exception& e) {
        qWarning("monitors: %s", e.what());
        follower_.reset();
        return;
    }
    // The case's monitors (motions, forces, probes, gauges, fronts: "kind:name" columns)
    // first, so that the list opens on the first of them; the solver's own diagnostics
    // (the continuity error) after them.
    QStringList groups, diagnostics;
    for (const results::CsvColumn& column : follower_->columns()) {
        if (shownElsewhere(column)) continue;
        QStringList& list = column.name.find(':') != std::string::npos ? groups : diagnostics;
        if (!list.contains(groupOf(column))) list << groupOf(column);
    }
    groups << diagnostics;
    if (groups != monitorGroups()) {
        const QString current = monitorGroup_->currentText();
        const QSignalBlocker block(monitorGroup_);
        monitorGroup_->clear();
        monitorGroup_->addItems(groups);
        if (groups.contains(current)) monitorGroup_->setCurrentText(current);
        monitorRowsShown_ = 0;
    }
    rebuildMonitorPlot();
}

void LivePlots::rebuildMonitorPlot()
{
    if (!follower_) return;
    const auto& columns = follower_->columns();
    if (columns.empty()) return;
    const QString group = monitorGroup_->currentText();
    if (monitorRowsShown_ == 0) monitors_->clearGraphs();
    const std::vector<double>& time = columns.front().values;
    int curve = 0;
    for (const results::CsvColumn& column : columns) {
        if (shownElsewhere(column) || groupOf(column) != group) continue;
        if (monitors_->graphCount() <= curve) {
            QCPGraph* graph = monitors_->addGraph();
            graph->setName(curveName(column));
            graph->setPen(QPen(curveColour(graph->name(), curve), 1.5));
        }
        QCPGraph* graph = monitors_->graph(curve++);
        for (std::size_t i = monitorRowsShown_; i < column.values.size(); ++i) {
            graph->addData(time[i], column.values[i]);
        }
    }
    monitors_->yAxis->setLabel(group);
    monitorRowsShown_ = follower_->rowCount();
    dirty_ = true;
}

void LivePlots::redraw()
{
    pollMonitors();
    if (dirty_) {
        // Only the plot on show is drawn; the others when their tab is chosen.
        for (QCustomPlot* plot : {residuals_, courant_, water_, monitors_}) stale_[plot] = true;
        dirty_ = false;
        ++redraws_;
        if (waiting_.isValid()) {
            drawDelays_.push_back(double(waiting_.elapsed()));
            waiting_.invalidate();
        }
    }
    for (auto& [plot, stale] : stale_) {
        if (!stale || !plot->isVisible()) continue;
        plot->legend->setVisible(plot->graphCount() > 0);  // no empty legend box before a run
        plot->rescaleAxes();
        plot->replot(QCustomPlot::rpQueuedReplot);
        stale = false;
    }
    emit ticked();
}

}  // namespace keelson::gui
