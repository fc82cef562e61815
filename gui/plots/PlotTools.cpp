#include "gui/plots/PlotTools.h"

#include <array>
#include <fstream>
#include <stdexcept>

#include <QColorDialog>
#include <QFileDialog>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>

#include <qcustomplot.h>

namespace keelson::gui {

QColor paletteColour(int index)
{
    static const std::array<QColor, 8> palette = {
        QColor(0, 114, 178), QColor(213, 94, 0),  QColor(0, 158, 115), QColor(204, 121, 167),
        QColor(230, 159, 0), QColor(86, 180, 233), QColor(0, 0, 0),    QColor(240, 228, 66)};
    return palette[static_cast<std::size_t>(index) % palette.size()];
}

QColor curveColour(const QString& name, int index)
{
    const QVariant stored = QSettings().value(QStringLiteral("plots/colours/") + name);
    const QColor colour = stored.value<QColor>();
    return colour.isValid() ? colour : paletteColour(index);
}

void setCurveColour(QCPGraph* graph, const QColor& colour)
{
    QPen pen = graph->pen();
    pen.setColor(colour);
    graph->setPen(pen);
    QSettings().setValue(QStringLiteral("plots/colours/") + graph->name(), colour);
}

void savePlotCsv(const QCustomPlot& plot, const QString& file)
{
    std::ofstream out(file.toStdString());
    if (!out) throw std::runtime_error(file.toStdString() + ": cannot be written");
    out.precision(10);
    const int n = plot.graphCount();
    bool shared = n > 0;
    for (int g = 1; g < n && shared; ++g) {
        const auto a = plot.graph(0)->data(), b = plot.graph(g)->data();
        shared = a->size() == b->size();
        for (int i = 0; shared && i < a->size(); ++i) shared = a->at(i)->key == b->at(i)->key;
    }
    const QString keyLabel = plot.xAxis->label().isEmpty() ? QStringLiteral("x") : plot.xAxis->label();
    if (shared) {
        out << keyLabel.toStdString();
        for (int g = 0; g < n; ++g) out << "," << plot.graph(g)->name().toStdString();
        out << "\n";
        const auto keys = plot.graph(0)->data();
        for (int i = 0; i < keys->size(); ++i) {
            out << keys->at(i)->key;
            for (int g = 0; g < n; ++g) out << "," << plot.graph(g)->data()->at(i)->value;
            out << "\n";
        }
    } else {
        out << "curve," << keyLabel.toStdString() << ",value\n";
        for (int g = 0; g < n; ++g) {
            const auto data = plot.graph(g)->data();
            for (int i = 0; i < data->size(); ++i) {
                out << plot.graph(g)->name().toStdString() << "," << data->at(i)->key << ","
                    << data->at(i)->value << "\n";
            }
        }
    }
    if (!out) throw std::runtime_error(file.toStdString() + ": writing failed");
}

void installPlotTools(QCustomPlot* plot, const QString& exportName)
{
    plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    plot->setContextMenuPolicy(Qt::CustomContextMenu);
    QObject::connect(plot, &QWidget::customContextMenuRequested, plot, [plot, exportName](const QPoint& at) {
        QMenu menu(plot);
        menu.addAction(QObject::tr("Save as PNG..."), plot, [plot, exportName] {
            const QString file = QFileDialog::getSaveFileName(plot, QObject::tr("Save plot"),
                                                              exportName + ".png", QObject::tr("PNG images (*.png)"));
            if (!file.isEmpty() && !plot->savePng(file, 0, 0, 2.0)) {
                QMessageBox::warning(plot, QObject::tr("Save plot"), QObject::tr("%1 could not be written").arg(file));
            }
        });
        menu.addAction(QObject::tr("Save as CSV..."), plot, [plot, exportName] {
            const QString file = QFileDialog::getSaveFileName(plot, QObject::tr("Save plot data"),
                                                              exportName + ".csv", QObject::tr("CSV files (*.csv)"));
            if (file.isEmpty()) return;
            try {
                savePlotCsv(*plot, file);
            } catch (const std::exception& e) {
                QMessageBox::warning(plot, QObject::tr("Save plot data"), QString::fromStdString(e.what()));
            }
        });
        menu.addAction(QObject::tr("Fit to data"), plot, [plot] {
            plot->rescaleAxes();
            plot->replot();
        });
        if (plot->graphCount() > 0) {
            QMenu* colours = menu.addMenu(QObject::tr("Curve colour"));
            for (int g = 0; g < plot->graphCount(); ++g) {
                QCPGraph* graph = plot->graph(g);
                colours->addAction(graph->name(), plot, [plot, graph] {
                    const QColor chosen = QColorDialog::getColor(graph->pen().color(), plot, graph->name());
                    if (!chosen.isValid()) return;
                    setCurveColour(graph, chosen);
                    plot->replot();
                });
            }
        }
        menu.exec(plot->mapToGlobal(at));
    });
}

}  // namespace keelson::gui
