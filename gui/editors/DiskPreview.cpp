#include "gui/editors/DiskPreview.h"

#include <algorithm>

#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include <nlohmann/json.hpp>
#include <qcustomplot.h>

#include "io/setup/PropulsionFromCase.h"

namespace keelson::gui {

namespace {

// The operating point the preview draws: the prescribed T and Q, or the open-water table
// at the chosen J clamped to the table's range (the run finds its own J from the inflow).
std::pair<PropellerLoad, QString> previewLoad(const DiskSpecification& disk, double chosenJ)
{
    const auto& table = disk.loading.table();
    if (!table) return {disk.loading.load(0.0), QObject::tr("prescribed")};
    const double J = std::clamp(chosenJ, table->minAdvanceRatio(), table->maxAdvanceRatio());
    const QString clamped = J != chosenJ ? QObject::tr(" (the table's end; it covers %1 to %2)")
                                               .arg(table->minAdvanceRatio(), 0, 'g', 3)
                                               .arg(table->maxAdvanceRatio(), 0, 'g', 3)
                                         : QString();
    return {disk.loading.load(J * disk.revolutionsPerSecond * disk.diameter),
            QObject::tr("open water at J = %1%2").arg(J, 0, 'g', 3).arg(clamped)};
}

}  // namespace

DiskPreview::DiskPreview(QWidget* parent) : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    plot_ = new QCustomPlot(this);
    plot_->setMinimumHeight(180);
    plot_->xAxis->setLabel(tr("radius r [m]"));
    plot_->yAxis->setLabel(tr("force density [N/m\u00b3]"));
    plot_->legend->setVisible(true);
    note_ = new QLabel(this);
    note_->setWordWrap(true);
    advanceRow_ = new QWidget(this);
    auto* row = new QHBoxLayout(advanceRow_);
    row->setContentsMargins(0, 0, 0, 0);
    auto* label = new QLabel(tr("Open-water disks at J [-]:"), advanceRow_);
    advanceRatio_ = new QDoubleSpinBox(advanceRow_);
    advanceRatio_->setDecimals(3);
    advanceRatio_->setSingleStep(0.05);
    advanceRatio_->setToolTip(tr("Advance ratio J = U_a / (n D) at which the open-water disks "
                                 "are previewed; the run measures its own J from the inflow"));
    label->setBuddy(advanceRatio_);
    row->addWidget(label);
    row->addWidget(advanceRatio_);
    row->addStretch(1);
    advanceRow_->setVisible(false);
    connect(advanceRatio_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this] {
        userPickedJ_ = true;
        redraw();
    });
    layout->addWidget(plot_, 1);
    layout->addWidget(advanceRow_, 0);
    layout->addWidget(note_, 0);
}

std::optional<double> DiskPreview::advanceRatio() const
{
    if (!advanceRow_->isVisibleTo(this)) return std::nullopt;
    return advanceRatio_->value();
}

void DiskPreview::setAdvanceRatio(double J)
{
    advanceRatio_->setValue(J);  // redraws through valueChanged
}

QString DiskPreview::note() const
{
    return note_->text();
}

void DiskPreview::showCase(const nlohmann::json& caseDocument, const std::filesystem::path& caseFile)
{
    document_ = caseDocument;
    caseFile_ = caseFile;
    redraw();
}

void DiskPreview::redraw()
{
    const nlohmann::json& caseDocument = document_;
    const std::filesystem::path& caseFile = caseFile_;
    plot_->clearGraphs();
    diskCount_ = 0;
    QStringList notes;
    double waterDensity = 1000;
    try {
        waterDensity = caseDocument.at("fluids").at("water").value("density", 1000.0);
    } catch (const nlohmann::json::exception&) {
    }
    std::vector<DiskSpecification> disks;
    try {
        if (caseDocument.contains("propulsion")) {
            // The run's own reading and checks, so the preview shows what the run will use.
            disks = diskSpecificationsFromCase(caseDocument["propulsion"], waterDensity, caseFile);
        }
    } catch (const std::exception& e) {
        notes << tr("Not drawn: %1").arg(QString::fromUtf8(e.what()));
    }
    // The J spin box spans every open-water table; it starts (and returns, until the user
    // picks a J) at the middle of the range the tables share.
    double lowest = 0, highest = 0, sharedLow = 0, sharedHigh = 0;
    bool anyTable = false;
    for (const DiskSpecification& spec : disks) {
        const auto& table = spec.loading.table();
        if (!table) continue;
        const double lo = table->minAdvanceRatio(), hi = table->maxAdvanceRatio();
        lowest = anyTable ? std::min(lowest, lo) : lo;
        highest = anyTable ? std::max(highest, hi) : hi;
        sharedLow = anyTable ? std::max(sharedLow, lo) : lo;
        sharedHigh = anyTable ? std::min(sharedHigh, hi) : hi;
        anyTable = true;
    }
    advanceRow_->setVisible(anyTable);
    if (anyTable) {
        const QSignalBlocker quiet(advanceRatio_);
        advanceRatio_->setRange(lowest, highest);
        if (!userPickedJ_) {
            advanceRatio_->setValue(sharedLow <= sharedHigh ? 0.5 * (sharedLow + sharedHigh)
                                                            : 0.5 * (lowest + highest));
        }
    }
    const double chosenJ = advanceRatio_->value();
    const QColor colours[] = {QColor(0, 114, 178), QColor(213, 94, 0), QColor(0, 158, 115),
                              QColor(204, 121, 167)};
    for (const DiskSpecification& spec : disks) {
        const QString name = QString::fromStdString(spec.name);
        const auto [load, where] = previewLoad(spec, chosenJ);
        const ActuatorDisk disk(spec.geometry);
        QVector<double> r, axial, tangential;
        const int samples = 200;
        const double hub = spec.geometry.hubRadius, tip = spec.geometry.tipRadius;
        for (int i = 0; i <= samples; ++i) {
            const double radius = hub + (tip - hub) * i / samples;
            r << radius;
            axial << disk.axialForceDensity(radius, load.thrust);
            tangential << disk.tangentialForceDensity(radius, load.torque);
        }
        const QColor colour = colours[diskCount_ % 4];
        QCPGraph* fx = plot_->addGraph();
        fx->setName(tr("%1: f_bx (T = %2 N)").arg(name).arg(load.thrust, 0, 'g', 4));
        fx->setData(r, axial);
        fx->setPen(QPen(colour, 2));
        QCPGraph* ft = plot_->addGraph();
        ft->setName(tr("%1: f_b\u03b8 (Q = %2 N m)").arg(name).arg(load.torque, 0, 'g', 4));
        ft->setData(r, tangential);
        ft->setPen(QPen(colour, 2, Qt::DashLine));
        notes << tr("%1: %2").arg(name, where);
        ++diskCount_;
    }
    plot_->rescaleAxes();
    plot_->replot();
    note_->setText(diskCount_ == 0 && notes.isEmpty() ? tr("No actuator disks in the case.")
                                                      : notes.join(QStringLiteral("\n")));
}

}  // namespace keelson::gui
