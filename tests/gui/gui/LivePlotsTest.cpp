// The live plots and what feeds them: the monitors file followed line by line while it is
// written, the estimate of the time left, the plots' curves and their CSV export, and the
// settings a running case can take.
#include <gtest/gtest.h>

#include <fstream>

#include <qcustomplot.h>

#include "GuiTestSupport.h"
#include "gui/plots/LivePlots.h"
#include "gui/plots/MonitorFileFollower.h"
#include "gui/plots/PlotTools.h"
#include "gui/run/LiveSettings.h"
#include "gui/run/TimeLeftEstimate.h"
#include "solver/algorithms/TwoPhasePimple.h"

namespace keelson::gui {
namespace {

TEST(MonitorFileFollower, ReadsOnlyCompleteLinesAsTheFileGrows)
{
    test::TemporaryFolder folder;
    const auto file = folder.path() / "monitors.csv";
    MonitorFileFollower follower(file);
    EXPECT_FALSE(follower.poll());  // not written yet
    std::ofstream out(file);
    out << "# a comment\ntime [s],probe:wall.p [Pa]\n0.1,5\n0.2,6\n0.3,";
    out.flush();
    ASSERT_TRUE(follower.poll());
    ASSERT_EQ(follower.columns().size(), 2u);
    EXPECT_EQ(follower.columns()[1].name, "probe:wall.p");
    EXPECT_EQ(follower.columns()[1].unit, "Pa");
    EXPECT_EQ(follower.rowCount(), 2u);  // the half-written row waits
    out << "7\n";
    out.flush();
    ASSERT_TRUE(follower.poll());
    EXPECT_EQ(follower.rowCount(), 3u);
    EXPECT_EQ(follower.columns()[1].values.back(), 7.0);
    EXPECT_FALSE(follower.poll());
    out << "0.4,seven\n";
    out.flush();
    try {
        follower.poll();
        FAIL() << "a row that is not numeric was read";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("monitors.csv:6"), std::string::npos) << e.what();
    }
}

TEST(TimeLeftEstimate, DividesTheTimeLeftByTheRecentRate)
{
    TimeLeftEstimate estimate(10.0);
    EXPECT_FALSE(estimate.secondsLeft(1.0));
    // Slow at first, then 0.1 s of flow per second of wall time: the last 10 s count.
    estimate.add(0.0, 0.0);
    estimate.add(0.01, 20.0);
    for (int i = 1; i <= 10; ++i) estimate.add(0.01 + 0.1 * i, 20.0 + i);
    // At 30 s the window starts at 20 s, where t = 0.01; t = 1.01 now, so the rate is 0.1
    // and 1 s of flow is left to 2.01 s: 10 s of wall time.
    ASSERT_TRUE(estimate.secondsLeft(2.01));
    EXPECT_NEAR(*estimate.secondsLeft(2.01), 10.0, 1e-9);
    // Half-way into a sample interval the start of the window is interpolated.
    estimate.add(1.06, 30.5);
    EXPECT_NEAR(*estimate.secondsLeft(2.06), 10.0, 1e-9);
    EXPECT_EQ(durationText(59.6), "1 min 00 s");
    EXPECT_EQ(durationText(7384), "2 h 03 min");
    EXPECT_EQ(durationText(12), "12 s");
}

StepBatch batch(long firstStep, int count)
{
    auto steps = std::make_shared<std::vector<StepSample>>();
    for (int i = 0; i < count; ++i) {
        StepSample s;
        s.step = firstStep + i;
        s.time = 0.001 * double(s.step);
        s.deltaT = 0.001;
        s.courant = 0.5;
        s.interfaceCourant = 0.25;
        s.waterVolume = 0.0062;
        s.residuals = {{"alpha", 1e-3}, {"p_rgh", 1e-2 / double(s.step)}};
        steps->push_back(s);
    }
    return steps;
}

TEST(LivePlots, EveryStepBecomesAPointOfEveryCurveAndExportsAsCsv)
{
    test::application();
    LivePlots plots;
    plots.addSteps(batch(1, 30));
    plots.addSteps(batch(31, 20));
    EXPECT_EQ(plots.sampleCount(), 50);
    ASSERT_EQ(plots.residuals()->graphCount(), 2);  // one per equation
    EXPECT_EQ(plots.residuals()->graph(1)->name(), "p_rgh");
    EXPECT_EQ(plots.residuals()->graph(1)->dataCount(), 50);
    EXPECT_EQ(plots.residuals()->yAxis->scaleType(), QCPAxis::stLogarithmic);
    ASSERT_EQ(plots.courant()->graphCount(), 3);  // Courant, interface Courant, Δt
    EXPECT_EQ(plots.courant()->graph(2)->valueAxis(), plots.courant()->yAxis2);

    test::TemporaryFolder folder;
    const QString csv = QString::fromStdString((folder.path() / "residuals.csv").string());
    savePlotCsv(*plots.residuals(), csv);
    std::ifstream in(csv.toStdString());
    std::string header, line;
    std::getline(in, header);
    EXPECT_EQ(header, "time [s],alpha,p_rgh");
    long rows = 0;
    while (std::getline(in, line)) ++rows;
    EXPECT_EQ(rows, 50);

    plots.clear();
    EXPECT_EQ(plots.sampleCount(), 0);
    EXPECT_EQ(plots.residuals()->graphCount(), 0);
}

TEST(LivePlots, EmptyPlotsSpanTheCasesTimeAndPlotsWithDataTheirData)
{
    test::application();
    LivePlots plots;
    plots.setTimeSpan(0.5, 3.0);
    for (QCustomPlot* plot : {plots.residuals(), plots.courant(), plots.waterVolume()}) {
        EXPECT_DOUBLE_EQ(plot->xAxis->range().lower, 0.5);
        EXPECT_DOUBLE_EQ(plot->xAxis->range().upper, 3.0);
    }
    plots.setTimeSpan(2.0, 1.0);  // not a span: ignored
    EXPECT_DOUBLE_EQ(plots.residuals()->xAxis->range().upper, 3.0);
    // With data a plot leaves the span alone; emptied for the next run, it shows it again.
    plots.addSteps(batch(1, 30));
    plots.setTimeSpan(0.0, 10.0);
    EXPECT_DOUBLE_EQ(plots.residuals()->xAxis->range().upper, 3.0);
    plots.clear();
    EXPECT_DOUBLE_EQ(plots.residuals()->xAxis->range().lower, 0.0);
    EXPECT_DOUBLE_EQ(plots.residuals()->xAxis->range().upper, 10.0);
}

TEST(LiveSettings, IterationControlsApplyOthersAreRefused)
{
    EXPECT_EQ(classifyLiveEdit("/solver/nCorrectors"), LiveEdit::NextStep);
    EXPECT_EQ(classifyLiveEdit("/solver/pressure/tolerance"), LiveEdit::NextStep);
    EXPECT_EQ(classifyLiveEdit("/description"), LiveEdit::NotForSolver);
    EXPECT_EQ(classifyLiveEdit("/solver/endTime"), LiveEdit::Refused);
    EXPECT_EQ(classifyLiveEdit("/boundaryConditions/leftWall/U"), LiveEdit::Refused);
    EXPECT_FALSE(liveEditRefusal("/fluids/water/density").empty());
    EXPECT_TRUE(liveEditRefusal("/solver/nCorrectors").empty());
    EXPECT_EQ(liveSettingsUnder("/solver/alpha").size(), 4u);
    EXPECT_EQ(liveSettingsUnder("/solver/nCorrectors"), std::vector<std::string>{"/solver/nCorrectors"});
    EXPECT_TRUE(liveSettingsUnder("/solver/n").empty());

    PimpleSettings settings;
    applyLiveSetting(settings, "/solver/nCorrectors", 2);
    applyLiveSetting(settings, "/solver/pressure/finalTolerance", 1e-9);
    applyLiveSetting(settings, "/solver/alpha/cAlpha", 0.5);
    EXPECT_EQ(settings.nCorrectors, 2);
    EXPECT_EQ(settings.pressureFinal.tolerance, 1e-9);
    EXPECT_EQ(settings.alpha.cAlpha, 0.5);
    EXPECT_THROW(applyLiveSetting(settings, "/solver/endTime", 2.0), std::invalid_argument);
    EXPECT_THROW(applyLiveSetting(settings, "/solver/nCorrectors", "many"), std::invalid_argument);
}

}  // namespace
}  // namespace keelson::gui
