#include "io/render/Charts.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <vtkAxis.h>
#include <vtkBrush.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotPoints.h>
#include <vtkRect.h>
#include <vtkRenderer.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "io/render/Annotation.h"
#include "io/render/ColourMap.h"

namespace keelson::render {

namespace {

// A panel's series as drawn: finite points only; on a log axis log10(y) of the positive
// ones (drawn on a linear axis labelled in decades); and for a nearly constant quantity
// y - offset, because VTK's charts draw in single precision (7 digits) and a water volume
// that changes by 1e-7 of itself would draw as a flat, unlabelled line.
struct PreparedPanel {
    std::vector<Series> lines, points;
    std::string yLabel;
    double xMin = HUGE_VAL, xMax = -HUGE_VAL, yMin = HUGE_VAL, yMax = -HUGE_VAL;
    std::size_t count = 0;
};

std::string formatNumber(double value)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", value);
    return text;
}

PreparedPanel prepare(const ChartPanel& panel)
{
    PreparedPanel prepared;
    const auto clean = [&](const Series& s) {
        Series out{s.name, {}, {}};
        const std::size_t n = std::min(s.x.size(), s.y.size());
        for (std::size_t i = 0; i < n; ++i) {
            if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
            if (panel.logY && !(s.y[i] > 0)) continue;
            out.x.push_back(s.x[i]);
            out.y.push_back(panel.logY ? std::log10(s.y[i]) : s.y[i]);
        }
        return out;
    };
    for (const Series& s : panel.lines) prepared.lines.push_back(clean(s));
    for (const Series& s : panel.points) prepared.points.push_back(clean(s));
    std::vector<Series*> all;
    for (Series& s : prepared.lines) all.push_back(&s);
    for (Series& s : prepared.points) all.push_back(&s);
    double first = 0;
    for (const Series* s : all) {
        for (std::size_t i = 0; i < s->x.size(); ++i) {
            if (prepared.count++ == 0) first = s->y[i];
            prepared.xMin = std::min(prepared.xMin, s->x[i]);
            prepared.xMax = std::max(prepared.xMax, s->x[i]);
            prepared.yMin = std::min(prepared.yMin, s->y[i]);
            prepared.yMax = std::max(prepared.yMax, s->y[i]);
        }
    }
    prepared.yLabel = panel.yLabel;
    const double magnitude = std::max(std::abs(prepared.yMin), std::abs(prepared.yMax));
    if (!panel.logY && prepared.count > 0 && prepared.yMax - prepared.yMin < 1e-4 * magnitude) {
        // Offset by the first value, rounded to 6 digits so the label states it exactly.
        const double offset = std::stod(formatNumber(first));
        for (Series* s : all) {
            for (double& y : s->y) y -= offset;
        }
        prepared.yMin -= offset;
        prepared.yMax -= offset;
        const std::size_t bracket = panel.yLabel.rfind(" [");
        const std::string shift = " \u2212 " + formatNumber(offset);
        prepared.yLabel = bracket == std::string::npos ? panel.yLabel + shift
                                                       : panel.yLabel.substr(0, bracket) + shift +
                                                             panel.yLabel.substr(bracket);
    }
    return prepared;
}

vtkSmartPointer<vtkTable> seriesTable(const Series& series)
{
    // Fixed column names: vtkPlot finds its columns by name, so a series called "x" (the
    // x position of a body) must not share the abscissa's. The legend uses the plot label.
    vtkNew<vtkDoubleArray> x;
    x->SetName("abscissa");
    vtkNew<vtkDoubleArray> y;
    y->SetName("ordinate");
    for (std::size_t i = 0; i < series.x.size(); ++i) {
        x->InsertNextValue(series.x[i]);
        y->InsertNextValue(series.y[i]);
    }
    auto table = vtkSmartPointer<vtkTable>::New();
    table->AddColumn(x);
    table->AddColumn(y);
    return table;
}

// The corner of the plot with the fewest data points in its quarter-sized box, for the
// legend (top right, top left, bottom right, bottom left in that order of preference).
std::pair<int, int> legendCorner(const PreparedPanel& panel)
{
    const std::pair<int, int> corners[] = {{vtkChartLegend::RIGHT, vtkChartLegend::TOP},
                                           {vtkChartLegend::LEFT, vtkChartLegend::TOP},
                                           {vtkChartLegend::RIGHT, vtkChartLegend::BOTTOM},
                                           {vtkChartLegend::LEFT, vtkChartLegend::BOTTOM}};
    const double dx = panel.xMax - panel.xMin, dy = panel.yMax - panel.yMin;
    std::size_t fewest = static_cast<std::size_t>(-1);
    std::pair<int, int> best = corners[0];
    for (const auto& corner : corners) {
        std::size_t inside = 0;
        const auto count = [&](const Series& s) {
            for (std::size_t i = 0; i < s.x.size(); ++i) {
                const double u = dx > 0 ? (s.x[i] - panel.xMin) / dx : 0.5;
                const double v = dy > 0 ? (s.y[i] - panel.yMin) / dy : 0.5;
                const bool inX = corner.first == vtkChartLegend::RIGHT ? u > 0.6 : u < 0.4;
                const bool inY = corner.second == vtkChartLegend::TOP ? v > 0.7 : v < 0.3;
                if (inX && inY) ++inside;
            }
        };
        for (const Series& s : panel.lines) count(s);
        for (const Series& s : panel.points) count(s);
        if (inside < fewest) {
            fewest = inside;
            best = corner;
        }
    }
    return best;
}

void styleAxis(vtkAxis* axis, const std::string& title, int height)
{
    axis->SetTitle(title);
    styleText(axis->GetTitleProperties(), TextRole::Label, height);
    axis->GetTitleProperties()->SetBold(false);
    styleText(axis->GetLabelProperties(), TextRole::TickLabel, height);
    axis->GetPen()->SetColorF(0.1, 0.1, 0.1);
    axis->GetPen()->SetWidth(static_cast<float>(std::max(1.0, height / 1000.0)));
    axis->GetGridPen()->SetColorF(0.85, 0.85, 0.85);
}

// "10⁻³": a power of ten with Unicode superscript digits (DejaVu Sans has them).
std::string decadeLabel(int exponent)
{
    static const char* superscripts[] = {"\u2070", "\u00b9", "\u00b2", "\u00b3", "\u2074",
                                         "\u2075", "\u2076", "\u2077", "\u2078", "\u2079"};
    std::string label = "10";
    if (exponent < 0) label += "\u207b";
    const std::string digits = std::to_string(std::abs(exponent));
    for (char d : digits) label += superscripts[d - '0'];
    return label;
}

// A log10 axis as a fixed linear one over whole decades, a labelled tick at each decade
// (every other one past 8 decades). VTK 9.1's own log axis draws no line plots here.
void setDecadeAxis(vtkAxis* axis, double lowest, double highest)
{
    int low = static_cast<int>(std::floor(lowest));
    int high = static_cast<int>(std::ceil(highest));
    if (high <= low) high = low + 1;
    const int step = high - low > 8 ? 2 : 1;
    vtkNew<vtkDoubleArray> positions;
    vtkNew<vtkStringArray> labels;
    for (int e = low; e <= high; e += step) {
        positions->InsertNextValue(e);
        labels->InsertNextValue(decadeLabel(e));
    }
    axis->SetBehavior(vtkAxis::FIXED);
    axis->SetRange(low, high);
    axis->SetCustomTickPositions(positions, labels);
}

}  // namespace

void drawCharts(vtkRenderer* renderer, const ChartFigure& figure, int width, int height)
{
    if (figure.panels.empty()) throw std::invalid_argument("plot: there is nothing to draw");
    vtkNew<vtkContextActor> actor;
    vtkContextScene* scene = actor->GetScene();
    // Charts fill the image below the title, with a margin on every side.
    const float margin = 0.015f * static_cast<float>(height);
    const float top = 0.90f * static_cast<float>(height);
    const float panelHeight = (top - margin) / static_cast<float>(figure.panels.size());
    const float lineWidth = static_cast<float>(std::max(1.0, 2.5 * height / 1000.0));
    const float markerSize = static_cast<float>(std::max(5.0, 11.0 * height / 1000.0));

    for (std::size_t p = 0; p < figure.panels.size(); ++p) {
        const ChartPanel& panel = figure.panels[p];
        if (panel.lines.empty() && panel.points.empty()) {
            throw std::invalid_argument("plot '" + panel.yLabel + "': no series to draw");
        }
        const PreparedPanel prepared = prepare(panel);
        if (prepared.count == 0) {
            throw std::invalid_argument("plot '" + panel.yLabel + "': every value is missing" +
                                        (panel.logY ? " or not positive (logarithmic axis)" : ""));
        }
        vtkNew<vtkChartXY> chart;
        chart->SetAutoSize(false);
        const float y0 = top - panelHeight * static_cast<float>(p + 1);
        chart->SetSize(vtkRectf(margin, y0, static_cast<float>(width) - 2 * margin, panelHeight));
        styleAxis(chart->GetAxis(vtkAxis::BOTTOM), panel.xLabel, height);
        styleAxis(chart->GetAxis(vtkAxis::LEFT), prepared.yLabel, height);
        if (panel.logY) setDecadeAxis(chart->GetAxis(vtkAxis::LEFT), prepared.yMin, prepared.yMax);

        int colour = 0;
        const auto addSeries = [&](const Series& series, int type) {
            vtkPlot* plot = chart->AddPlot(type);
            plot->SetInputData(seriesTable(series), 0, 1);
            const Rgb c = seriesColour(colour++);
            plot->SetColor(c[0], c[1], c[2]);
            plot->SetWidth(lineWidth);
            plot->SetLabel(series.name);
            // vtkPlotLine is a vtkPlotPoints too: lines get no markers, points circles.
            if (auto* markers = vtkPlotPoints::SafeDownCast(plot)) {
                markers->SetMarkerStyle(type == vtkChart::LINE ? vtkPlotPoints::NONE
                                                               : vtkPlotPoints::CIRCLE);
                markers->SetMarkerSize(markerSize);
            }
        };
        for (const Series& series : prepared.lines) addSeries(series, vtkChart::LINE);
        for (const Series& series : prepared.points) addSeries(series, vtkChart::POINTS);

        chart->SetShowLegend(true);
        vtkChartLegend* legend = chart->GetLegend();
        legend->SetLabelSize(fontSize(TextRole::TickLabel, height));
        styleText(legend->GetLabelProperties(), TextRole::TickLabel, height);
        const auto [horizontal, vertical] = legendCorner(prepared);
        legend->SetHorizontalAlignment(horizontal);
        legend->SetVerticalAlignment(vertical);
        legend->GetBrush()->SetColorF(1.0, 1.0, 1.0, 0.85);
        legend->GetPen()->SetColorF(0.6, 0.6, 0.6);
        scene->AddItem(chart);
    }
    renderer->AddActor(actor);
    if (!figure.title.empty()) renderer->AddActor2D(makeTitle(figure.title, height));
}

}  // namespace keelson::render
