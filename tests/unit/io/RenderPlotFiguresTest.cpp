// The data side of the plots: CSV reading (io/results/CsvTable.h) and the panels made from
// monitors and comparison files (io/render/PlotFigures.h). Drawing needs a GL context and is
// covered by the image tests.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "io/render/PlotFigures.h"
#include "io/results/CsvTable.h"
#include "tests/image/SyntheticResults.h"

namespace keelson::render {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name)
{
    const fs::path dir =
        fs::path(KEELSON_BINARY_DIR) / "tests" / "scratch" / ("RenderPlotFiguresTest_" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

TEST(RenderPlotFigures, CsvHeadersGiveNamesAndUnits)
{
    const fs::path file = scratch("csv") / "m.csv";
    std::ofstream(file) << "# comment\n\ntime [s], waterVolume [m^3],note\n0,1.5,nan\n0.1,+2e-3,\n";
    const results::CsvTable table = results::readCsv(file);
    ASSERT_EQ(table.columns.size(), 3u);
    EXPECT_EQ(table.rowCount(), 2u);
    EXPECT_EQ(table.columns[1].name, "waterVolume");
    EXPECT_EQ(table.columns[1].unit, "m^3");
    EXPECT_EQ(table.columns[1].header, "waterVolume [m^3]");
    EXPECT_EQ(table.columns[2].unit, "");
    EXPECT_EQ(table.columns[1].values[1], 2e-3);
    EXPECT_TRUE(std::isnan(table.columns[2].values[0]));
    EXPECT_TRUE(std::isnan(table.columns[2].values[1]));
    EXPECT_EQ(&table.column("waterVolume [m^3]"), &table.columns[1]);
}

TEST(RenderPlotFigures, CsvErrorsNameFileLineAndColumn)
{
    const fs::path file = scratch("csvErrors") / "bad.csv";
    std::ofstream(file) << "a [m],b [s]\n1,2\n3,x\n";
    try {
        results::readCsv(file);
        FAIL() << "'x' was read as a number";
    } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("bad.csv:3"), std::string::npos) << what;
        EXPECT_NE(what.find("'b [s]'"), std::string::npos) << what;
    }
    std::ofstream(file) << "a,b\n1\n";
    EXPECT_THROW(results::readCsv(file), std::runtime_error);
    std::ofstream(file) << "a,b\n1,2\n";
    try {
        results::readCsv(file).column("c");
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("'a', 'b'"), std::string::npos) << e.what();
    }
}

TEST(RenderPlotFigures, MonitorKindsPickTheirColumnsOnePanelPerUnit)
{
    const fs::path file = scratch("monitors") / "monitors.csv";
    testing::writeMonitorsCsv(file);
    const results::CsvTable monitors = results::readCsv(file);

    FigureSpec residuals;
    residuals.kind = FigureKind::Residuals;
    const ChartFigure r = monitorFigure(monitors, residuals, "damBreak");
    ASSERT_EQ(r.panels.size(), 1u);
    EXPECT_TRUE(r.panels[0].logY);
    EXPECT_EQ(r.panels[0].xLabel, "time [s]");
    EXPECT_EQ(r.panels[0].yLabel, "initial residual [-]");
    ASSERT_EQ(r.panels[0].lines.size(), 4u);
    EXPECT_EQ(r.panels[0].lines[2].name, "p_rgh");
    EXPECT_EQ(r.panels[0].lines[2].y.size(), monitors.rowCount());

    FigureSpec forces;
    forces.kind = FigureKind::Forces;
    const ChartFigure f = monitorFigure(monitors, forces, "damBreak");
    ASSERT_EQ(f.panels.size(), 2u);  // N and N m
    EXPECT_EQ(f.panels[0].yLabel, "force [N]");
    EXPECT_EQ(f.panels[0].lines.size(), 2u);
    EXPECT_EQ(f.panels[1].yLabel, "hull.My [N m]");  // a single series is named itself

    FigureSpec motions;
    motions.kind = FigureKind::Motions;
    const ChartFigure m = monitorFigure(monitors, motions, "damBreak");
    ASSERT_EQ(m.panels.size(), 2u);  // m and deg
    EXPECT_EQ(m.panels[0].yLabel, "hull.heave [m]");
    EXPECT_EQ(m.panels[1].yLabel, "hull.pitch [deg]");
    EXPECT_FALSE(m.panels[0].logY);

    FigureSpec chosen = parseFigureSpec("kind=monitors,columns=deltaT;Courant [-]");
    const ChartFigure c = monitorFigure(monitors, chosen, "damBreak");
    ASSERT_EQ(c.panels.size(), 2u);
    EXPECT_EQ(c.panels[1].yLabel, "Courant [-]");
    EXPECT_EQ(c.title, "damBreak \u2014 monitors");
}

TEST(RenderPlotFigures, MissingMonitorsAreNamedWithTheColumnsThereAre)
{
    const fs::path file = scratch("noForces") / "monitors.csv";
    std::ofstream(file) << "time [s],residual:p [-]\n0,1\n";
    FigureSpec forces;
    forces.kind = FigureKind::Forces;
    try {
        monitorFigure(results::readCsv(file), forces, "c");
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("no forces columns"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("'residual:p [-]'"), std::string::npos) << e.what();
    }
}

TEST(RenderPlotFigures, ComparisonKeepsTheSelectedReferenceRows)
{
    const fs::path dir = scratch("comparison");
    testing::writeComparisonCsvs(dir);
    const FigureSpec spec = parseFigureSpec(
        "kind=comparison,computed=front.csv,x=T,y=Z,reference=reference.csv,where=series=1");
    const ChartFigure figure = comparisonFigure(spec.comparison, dir, "front");
    ASSERT_EQ(figure.panels.size(), 1u);
    const ChartPanel& panel = figure.panels[0];
    EXPECT_EQ(panel.xLabel, "T [-]");
    EXPECT_EQ(panel.yLabel, "Z [-]");
    ASSERT_EQ(panel.lines.size(), 1u);
    EXPECT_EQ(panel.lines[0].x.size(), 61u);
    ASSERT_EQ(panel.points.size(), 1u);
    EXPECT_EQ(panel.points[0].x.size(), 7u);  // the series-2 row is left out
    EXPECT_EQ(panel.points[0].name, "reference");
}

}  // namespace
}  // namespace keelson::render
