#pragma once
// What every live plot offers: export as PNG or CSV, a choice of colour for each curve
// (remembered in QSettings by curve name; a GUI setting, not part of the case, so it can
// change during a run), and the colour palette (Okabe & Ito, distinguishable by people
// with colour-vision deficiencies).

#include <QColor>
#include <QString>

class QCustomPlot;
class QCPGraph;

namespace keelson::gui {

QColor paletteColour(int index);

// The remembered colour of the curve `name`, else the palette's `index`-th.
QColor curveColour(const QString& name, int index);
void setCurveColour(QCPGraph* graph, const QColor& colour);  // applies and remembers

// Writes every graph of the plot: one column of keys and one per graph when all graphs
// share their keys (time series of one run), else rows of (graph, key, value). Throws
// std::runtime_error when the file cannot be written.
void savePlotCsv(const QCustomPlot& plot, const QString& file);

// Adds the context menu (Save as PNG, Save as CSV, colour of each curve) and mouse
// zoom and drag to `plot`.
void installPlotTools(QCustomPlot* plot, const QString& exportName);

}  // namespace keelson::gui
