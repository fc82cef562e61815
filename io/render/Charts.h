#pragma once
// Line and point plots drawn with VTK's charts (vtkChartXY in a vtkContextActor), into any
// renderer: the off-screen window of the batch figures or a view of the GUI. Panels are
// stacked top to bottom and share the x axis quantity.

#include <string>
#include <vector>

class vtkRenderer;

namespace keelson::render {

struct Series {
    std::string name;  // legend entry
    std::vector<double> x;
    std::vector<double> y;
};

struct ChartPanel {
    std::string xLabel;  // with unit, e.g. "time [s]"
    std::string yLabel;  // with unit, e.g. "water volume [m^3]"
    bool logY = false;   // points with y <= 0 are left out of a logarithmic panel
    std::vector<Series> lines;
    std::vector<Series> points;  // drawn as circles, e.g. measurements
};

struct ChartFigure {
    std::string title;
    std::vector<ChartPanel> panels;
};

// Adds the charts and the title to `renderer`, laid out for an image of width x height
// pixels. Throws std::invalid_argument when a panel has no data to draw.
void drawCharts(vtkRenderer* renderer, const ChartFigure& figure, int width, int height);

}  // namespace keelson::render
