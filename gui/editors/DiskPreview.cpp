#include "gui/editors/DiskPreview.h"

#include <QLabel>
#include <QVBoxLayout>

#include <nlohmann/json.hpp>
#include <qcustomplot.h>

#include "solver/sources/ActuatorDisk.h"
#include "solver/sources/OpenWaterTable.h"

namespace keelson::gui {

namespace {

struct DiskLoad {
    ActuatorDiskGeometry geometry;
    double thrust = 0, torque = 0;  // [N], [N m]
    QString where;                  // how the operating point was chosen
};

Vec3 vec3(const nlohmann::json& j)
{
    return Vec3(j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>());
}

DiskLoad diskLoad(const nlohmann::json& d, double waterDensity)
{
    DiskLoad load;
    load.geometry.centre = vec3(d.at("centre"));
    load.geometry.axis = vec3(d.at("axis"));
    load.geometry.rotation = d.value("rotation", "right") == "left" ? RotationSense::LeftHanded
                                                                    : RotationSense::RightHanded;
    load.geometry.hubRadius = d.at("hubRadius").get<double>();
    load.geometry.tipRadius = d.at("tipRadius").get<double>();
    load.geometry.thickness = d.at("thickness").get<double>();
    const nlohmann::json& op = d.at("operatingPoint");
    if (op.contains("thrust")) {
        load.thrust = op.at("thrust").get<double>();
        load.torque = op.at("torque").get<double>();
        load.where = QObject::tr("prescribed");
        return load;
    }
    const nlohmann::json& table = op.at("openWaterTable");
    const OpenWaterTable curves(table.at("J").get<ScalarList>(), table.at("KT").get<ScalarList>(),
                                table.at("KQ").get<ScalarList>());
    const double J = 0.5 * (curves.minAdvanceRatio() + curves.maxAdvanceRatio());
    const double n = op.at("revolutionsPerSecond").get<double>();
    const double D = op.at("diameter").get<double>();
    load.thrust = waterDensity * n * n * std::pow(D, 4) * curves.thrustCoefficient(J);
    load.torque = waterDensity * n * n * std::pow(D, 5) * curves.torqueCoefficient(J);
    load.where = QObject::tr("open water at J = %1").arg(J, 0, 'g', 3);
    return load;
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
    layout->addWidget(plot_, 1);
    layout->addWidget(note_, 0);
}

void DiskPreview::showCase(const nlohmann::json& caseDocument)
{
    plot_->clearGraphs();
    diskCount_ = 0;
    QStringList notes;
    double waterDensity = 1000;
    try {
        waterDensity = caseDocument.at("fluids").at("water").value("density", 1000.0);
    } catch (const nlohmann::json::exception&) {
    }
    const nlohmann::json disks =
        caseDocument.contains("propulsion") && caseDocument["propulsion"].is_object()
            ? caseDocument["propulsion"].value("actuatorDisks", nlohmann::json::array())
            : nlohmann::json::array();
    const QColor colours[] = {QColor(0, 114, 178), QColor(213, 94, 0), QColor(0, 158, 115),
                              QColor(204, 121, 167)};
    for (const nlohmann::json& d : disks) {
        const QString name = QString::fromStdString(d.value("name", std::string("disk")));
        try {
            const DiskLoad load = diskLoad(d, waterDensity);
            const ActuatorDisk disk(load.geometry);
            QVector<double> r, axial, tangential;
            const int samples = 200;
            for (int i = 0; i <= samples; ++i) {
                const double radius = load.geometry.hubRadius +
                                      (load.geometry.tipRadius - load.geometry.hubRadius) * i / samples;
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
            notes << tr("%1: %2").arg(name, load.where);
            ++diskCount_;
        } catch (const nlohmann::json::exception& e) {
            // "[json.exception.out_of_range.403] key 'thickness' not found": the part after
            // the bracket is what the user can act on.
            QString what = QString::fromUtf8(e.what());
            what = what.mid(what.indexOf(']') + 1).trimmed();
            notes << tr("%1 not drawn: %2").arg(name, what);
        } catch (const std::exception& e) {
            notes << tr("%1 not drawn: %2").arg(name, QString::fromUtf8(e.what()));
        }
    }
    plot_->rescaleAxes();
    plot_->replot();
    note_->setText(diskCount_ == 0 && notes.isEmpty() ? tr("No actuator disks in the case.")
                                                      : notes.join(QStringLiteral("\n")));
}

}  // namespace keelson::gui
