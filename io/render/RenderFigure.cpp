#include "io/render/RenderFigure.h"

#include <fstream>
#include <memory>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <vtkUnstructuredGrid.h>

#include "io/render/Annotation.h"
#include "io/render/CaseDisks.h"
#include "io/render/Charts.h"
#include "io/render/DampingSurfaces.h"
#include "io/render/OffscreenRenderer.h"
#include "io/render/PlotFigures.h"
#include "io/render/Scene.h"
#include "io/results/CsvTable.h"
#include "io/results/ResultsLayout.h"
#include "io/results/ResultsReader.h"

namespace keelson::render {

namespace {

// The case the results came from (its copy in the results folder), for its actuator disks
// and damping zones; null when the copy is missing or unreadable.
nlohmann::json caseCopy(const std::filesystem::path& resultsDir, const std::string& caseName)
{
    std::ifstream in(resultsDir / (caseName + ".json"));
    if (!in) return nullptr;
    nlohmann::json doc = nlohmann::json::parse(in, nullptr, false);
    return doc.is_discarded() ? nlohmann::json() : doc;
}

// The scene removes its actors when destroyed, so it must outlive the rendering.
std::unique_ptr<Scene> drawScene(vtkRenderer* renderer, const std::filesystem::path& resultsDir,
                                 const FigureSpec& spec)
{
    const results::ResultsReader reader(resultsDir);
    const std::size_t index =
        spec.time ? reader.nearestTimeIndex(*spec.time) : reader.latestTimeIndex();
    vtkSmartPointer<vtkUnstructuredGrid> cells = reader.readCells(index);
    vtkSmartPointer<vtkPolyData> boundary = reader.readBoundary(index);

    auto scene = std::make_unique<Scene>(renderer);
    scene->setData(cells, boundary);
    scene->setImageHeight(spec.height);
    SceneOptions options;
    options.freeSurface = spec.kind == FigureKind::Surface;
    options.sliceField = spec.kind == FigureKind::Slice ? spec.field : "";
    options.vectors = spec.vectors;
    options.sliceOrigin = spec.sliceOrigin;
    options.sliceNormal = spec.sliceNormal;
    options.colourRange = spec.colourRange;
    options.isoValue = spec.isoValue;
    options.surfaceField = spec.kind == FigureKind::Surface ? spec.surfaceField : "";
    options.wallField = spec.wallField;
    options.title = spec.title.empty()
                        ? reader.caseName() + " \u2014 t = " + formatTime(reader.time(index)) + " s"
                        : spec.title;
    const nlohmann::json caseDocument = caseCopy(resultsDir, reader.caseName());
    options.disks = caseDiskOutlines(caseDocument);
    if (spec.dampingZones) options.dampingZones = caseDampingZones(caseDocument);
    scene->setOptions(options);
    scene->build();
    CameraPreset camera = CameraPreset::Side;
    if (spec.camera)
        camera = *spec.camera;
    else if (spec.kind == FigureKind::Surface && !scene->isTwoDimensional())
        camera = CameraPreset::Iso;
    scene->setCamera(camera);
    return scene;
}

std::string caseNameOrFolder(const std::filesystem::path& resultsDir)
{
    try {
        return results::findCaseName(resultsDir);
    } catch (const std::runtime_error&) {
        // Plots need only monitors.csv; a folder without fields is named after itself.
        return std::filesystem::absolute(resultsDir).lexically_normal().filename().string();
    }
}

void drawPlot(vtkRenderer* renderer, const std::filesystem::path& resultsDir,
              const FigureSpec& spec)
{
    const std::string caseName = caseNameOrFolder(resultsDir);
    ChartFigure figure;
    if (spec.kind == FigureKind::Comparison) {
        const ComparisonSpec& c = spec.comparison;
        const std::string title = spec.title.empty()
                                      ? caseName + " \u2014 " + c.yColumn + " against " + c.xColumn
                                      : spec.title;
        figure = comparisonFigure(c, resultsDir, title);
    } else {
        figure = monitorFigure(results::readCsv(results::monitorsFile(resultsDir)), spec, caseName);
    }
    drawCharts(renderer, figure, spec.width, spec.height);
}

}  // namespace

void renderFigure(OffscreenRenderer& offscreen, const std::filesystem::path& resultsDir,
                  const FigureSpec& spec, const std::filesystem::path& outputPng)
{
    offscreen.removeRenderers();
    offscreen.resize(spec.width, spec.height);
    vtkRenderer* renderer = offscreen.addRenderer();
    renderer->SetBackground(1.0, 1.0, 1.0);
    std::unique_ptr<Scene> scene;
    if (spec.kind == FigureKind::Surface || spec.kind == FigureKind::Slice) {
        scene = drawScene(renderer, resultsDir, spec);
    } else {
        drawPlot(renderer, resultsDir, spec);
    }
    offscreen.writePng(outputPng);
    scene.reset();
    offscreen.removeRenderers();
}

void renderFigure(const std::filesystem::path& resultsDir, const FigureSpec& spec,
                  const std::filesystem::path& outputPng)
{
    OffscreenRenderer offscreen(spec.width, spec.height);
    renderFigure(offscreen, resultsDir, spec, outputPng);
}

}  // namespace keelson::render
