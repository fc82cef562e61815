// The run controller's states with the damBreak case shortened in memory: start to the
// end, pause and resume, stop (a consistent written state), stop while paused, destroy
// during a run, and a case that cannot be set up. Every test checks that the worker
// thread is gone afterwards (the process has as many threads as before).
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>

#include <QElapsedTimer>
#include <QThread>

#include "GuiTestSupport.h"
#include "gui/run/RunController.h"
#include "io/case/CaseFile.h"
#include "io/results/CsvTable.h"
#include "io/results/ResultsReader.h"

#include <vtkCellData.h>
#include <vtkUnstructuredGrid.h>

namespace keelson::gui {
namespace {

using test::waitFor;

using nlohmann::json;

long processThreadCount()
{
    long count = 0;
    for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator("/proc/self/task")) ++count;
    return count;
}

class RunControllerTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        test::application();
        threadsBefore = processThreadCount();
        caseJson = test::exampleCase();
        fillCaseDefaults(caseJson);
        caseJson["solver"]["endTime"] = 0.02;
        options.resultsDirectory = folder.path() / "results";
        options.threads = 1;
        options.sampleInterval = std::chrono::milliseconds(20);
        options.snapshotInterval = std::chrono::milliseconds(50);
    }

    void watch(RunController& controller)
    {
        QObject::connect(&controller, &RunController::stepsTaken, [this](const StepBatch& batch) {
            samples.insert(samples.end(), batch->begin(), batch->end());
        });
        QObject::connect(&controller, &RunController::fieldsReady,
                         [this](const FieldSnapshotPtr& fields) { snapshots.push_back(fields); });
        QObject::connect(&controller, &RunController::meshReady,
                         [this](const MeshSnapshotPtr& m) { mesh = m; });
        QObject::connect(&controller, &RunController::stateChanged,
                         [this](RunController::State s) { states.push_back(s); });
        QObject::connect(&controller, &RunController::logLine,
                         [this](const QString& line) { log.push_back(line); });
        QObject::connect(&controller, &RunController::runFinished,
                         [this](RunOutcome o, const QString& message) {
                             outcome = o;
                             finishMessage = message;
                         });
    }

    QString caseFile() const { return CaseDocument::templateCasePath(); }

    void expectNoThreadLeft()
    {
        // The worker thread has ended and nothing else was left running.
        EXPECT_TRUE(waitFor([&] { return processThreadCount() <= threadsBefore; }, 2000))
            << processThreadCount() << " threads, " << threadsBefore << " before the run";
    }

    test::TemporaryFolder folder;
    long threadsBefore = 0;
    json caseJson;
    RunOptions options;
    std::vector<StepSample> samples;
    std::vector<FieldSnapshotPtr> snapshots;
    MeshSnapshotPtr mesh;
    std::vector<RunController::State> states;
    QStringList log;
    std::optional<RunOutcome> outcome;
    QString finishMessage;
};

TEST_F(RunControllerTest, RunsToTheEndTime)
{
    RunController controller;
    watch(controller);
    ASSERT_TRUE(controller.start(caseJson, caseFile(), options));
    EXPECT_EQ(controller.state(), RunController::State::Running);
    EXPECT_FALSE(controller.start(caseJson, caseFile(), options));  // one run at a time
    ASSERT_TRUE(waitFor([&] { return outcome.has_value(); }));
    EXPECT_EQ(*outcome, RunOutcome::Completed) << finishMessage.toStdString();
    EXPECT_EQ(controller.state(), RunController::State::Idle);
    ASSERT_FALSE(samples.empty());
    // Every step arrives once and in order; the last ends at the end time.
    for (std::size_t i = 0; i < samples.size(); ++i) EXPECT_EQ(samples[i].step, long(i + 1));
    EXPECT_NEAR(samples.back().time, 0.02, 1e-12);
    // The pressure equation is solved every step, so it has a residual in every sample.
    for (const StepSample& s : samples) {
        const auto pRgh = std::find_if(s.residuals.begin(), s.residuals.end(),
                                       [](const auto& r) { return r.first == "p_rgh"; });
        ASSERT_NE(pRgh, s.residuals.end()) << "step " << s.step;
        EXPECT_GT(pRgh->second, 0.0);
    }
    ASSERT_TRUE(mesh);
    EXPECT_EQ(mesh->cells->GetNumberOfCells(), 2268);  // the tutorial's mesh
    ASSERT_GE(snapshots.size(), 2u);
    EXPECT_EQ(snapshots.front()->time, 0.0);
    EXPECT_EQ(snapshots.back()->alpha.size(), 2268u);
    EXPECT_NEAR(snapshots.back()->time, 0.02, 1e-12);
    EXPECT_TRUE(std::filesystem::exists(options.resultsDirectory / "monitors.csv"));
    expectNoThreadLeft();
}

TEST_F(RunControllerTest, PauseHoldsTheRunAndResumeContinuesIt)
{
    caseJson["solver"]["endTime"] = 1.0;
    RunController controller;
    watch(controller);
    ASSERT_TRUE(controller.start(caseJson, caseFile(), options));
    ASSERT_TRUE(waitFor([&] { return samples.size() >= 3; }));
    controller.pause();
    ASSERT_TRUE(waitFor([&] { return controller.state() == RunController::State::Paused; }));
    const std::size_t stepsAtPause = samples.size();
    waitFor([] { return false; }, 300);
    // Paused: no step is taken (the worker sends the steps it took before blocking).
    EXPECT_EQ(samples.size(), stepsAtPause);
    controller.resume();
    ASSERT_TRUE(waitFor([&] { return controller.state() == RunController::State::Running; }));
    ASSERT_TRUE(waitFor([&] { return samples.size() >= stepsAtPause + 3; }));
    EXPECT_EQ(samples[stepsAtPause].step, samples[stepsAtPause - 1].step + 1);
    controller.stop();
    ASSERT_TRUE(waitFor([&] { return outcome.has_value(); }));
    EXPECT_EQ(*outcome, RunOutcome::Stopped);
    using S = RunController::State;
    EXPECT_EQ(states, (std::vector<S>{S::Running, S::Paused, S::Running, S::Stopping, S::Idle}));
    expectNoThreadLeft();
}

TEST_F(RunControllerTest, StopLeavesAConsistentWrittenState)
{
    caseJson["solver"]["endTime"] = 1.0;
    RunController controller;
    watch(controller);
    ASSERT_TRUE(controller.start(caseJson, caseFile(), options));
    ASSERT_TRUE(waitFor([&] { return samples.size() >= 5; }));
    controller.stop();
    EXPECT_EQ(controller.state(), RunController::State::Stopping);
    ASSERT_TRUE(waitFor([&] { return outcome.has_value(); }));
    EXPECT_EQ(*outcome, RunOutcome::Stopped) << finishMessage.toStdString();
    ASSERT_FALSE(samples.empty());
    // The last written fields are those of the last step taken, complete and readable.
    const results::ResultsReader reader(options.resultsDirectory);
    EXPECT_NEAR(reader.time(reader.latestTimeIndex()), samples.back().time, 1e-12);
    const auto cells = reader.readCells(reader.latestTimeIndex());
    ASSERT_NE(cells->GetCellData()->GetArray("alpha"), nullptr);
    EXPECT_EQ(cells->GetCellData()->GetArray("alpha")->GetNumberOfTuples(), 2268);
    expectNoThreadLeft();
}

TEST_F(RunControllerTest, StopWhilePausedEndsTheRun)
{
    caseJson["solver"]["endTime"] = 1.0;
    RunController controller;
    watch(controller);
    ASSERT_TRUE(controller.start(caseJson, caseFile(), options));
    ASSERT_TRUE(waitFor([&] { return samples.size() >= 2; }));
    controller.pause();
    ASSERT_TRUE(waitFor([&] { return controller.state() == RunController::State::Paused; }));
    const long lastStep = samples.back().step;
    controller.stop();
    ASSERT_TRUE(waitFor([&] { return outcome.has_value(); }));
    EXPECT_EQ(*outcome, RunOutcome::Stopped);
    EXPECT_EQ(samples.back().step, lastStep);  // no step after the pause
    const results::ResultsReader reader(options.resultsDirectory);
    EXPECT_NEAR(reader.time(reader.latestTimeIndex()), samples.back().time, 1e-12);
    expectNoThreadLeft();
}

TEST_F(RunControllerTest, DestroyingTheControllerDuringARunStopsTheWorker)
{
    caseJson["solver"]["endTime"] = 1.0;
    auto controller = std::make_unique<RunController>();
    watch(*controller);
    ASSERT_TRUE(controller->start(caseJson, caseFile(), options));
    ASSERT_TRUE(waitFor([&] { return samples.size() >= 2; }));
    QElapsedTimer clock;
    clock.start();
    controller.reset();
    // It waits for the step under way only (a damBreak step takes milliseconds).
    EXPECT_LT(clock.elapsed(), 5000);
    expectNoThreadLeft();
    QCoreApplication::processEvents();  // signals queued from the worker reach nobody
}

TEST_F(RunControllerTest, ACaseThatCannotBeSetUpFailsWithTheReason)
{
    caseJson["boundaryConditions"].erase("frontAndBack");
    RunController controller;
    watch(controller);
    ASSERT_TRUE(controller.start(caseJson, caseFile(), options));
    ASSERT_TRUE(waitFor([&] { return outcome.has_value(); }));
    EXPECT_EQ(*outcome, RunOutcome::Failed);
    EXPECT_TRUE(finishMessage.contains("frontAndBack")) << finishMessage.toStdString();
    EXPECT_EQ(controller.state(), RunController::State::Idle);
    expectNoThreadLeft();
    // The controller is ready for the next run.
    caseJson = test::exampleCase();
    fillCaseDefaults(caseJson);
    caseJson["solver"]["endTime"] = 0.005;
    outcome.reset();
    ASSERT_TRUE(controller.start(caseJson, caseFile(), options));
    ASSERT_TRUE(waitFor([&] { return outcome.has_value(); }));
    EXPECT_EQ(*outcome, RunOutcome::Completed) << finishMessage.toStdString();
}

TEST_F(RunControllerTest, IterationControlsApplyAtTheNextStep)
{
    caseJson["solver"]["endTime"] = 1.0;
    RunController controller;
    watch(controller);
    ASSERT_TRUE(controller.start(caseJson, caseFile(), options));
    ASSERT_TRUE(waitFor([&] { return samples.size() >= 2; }));
    controller.applyLiveSetting("/solver/nCorrectors", 2);
    ASSERT_TRUE(waitFor([&] { return log.filter("solver/nCorrectors = 2 from step").size() == 1; }));
    const QString line = log.filter("solver/nCorrectors = 2 from step").front();
    const long firstStep = line.section(' ', -1).toLong();
    ASSERT_TRUE(waitFor([&] { return !samples.empty() && samples.back().step > firstStep; }));
    controller.stop();
    ASSERT_TRUE(waitFor([&] { return outcome.has_value(); }));
    // One p_rgh solve fewer per step: each pressure corrector solves once (no
    // non-orthogonal correctors, one outer corrector); the other solves are unchanged.
    const StepSample& before = samples.at(static_cast<std::size_t>(firstStep - 2));
    const StepSample& after = samples.at(static_cast<std::size_t>(firstStep - 1));
    ASSERT_EQ(after.step, firstStep);
    EXPECT_EQ(after.linearSolves, before.linearSolves - 1);
    expectNoThreadLeft();
}

TEST_F(RunControllerTest, SnapshotsCarryTheDisksWhereTheMovingBodyHasTakenThem)
{
    // The 2D floating box (x 0.45 to 0.55 m), released above its floating position, with a
    // weak body-frame disk in the water beside it (well inside the one-cell thickness): the
    // snapshots place the disk where the body has moved it.
    const std::filesystem::path boxCase =
        std::filesystem::path(KEELSON_SOURCE_DIR) / "resources/cases/floatingBox/floatingBox.json";
    caseJson = loadCase(boxCase);
    caseJson["solver"]["endTime"] = 0.012;
    const json com = caseJson["motion"]["centreOfMass"];
    const json centre = {0.3, com[1], com[2]};
    caseJson["propulsion"] = {{"actuatorDisks",
                               {{{"name", "thruster"}, {"centre", centre}, {"axis", {1, 0, 0}},
                                 {"rotation", "right"}, {"hubRadius", 0.0005},
                                 {"tipRadius", 0.004}, {"thickness", 0.004}, {"frame", "body"},
                                 {"operatingPoint", {{"thrust", 1e-6}, {"torque", 0.0}}}}}}};
    fillCaseDefaults(caseJson);
    RunController controller;
    watch(controller);
    ASSERT_TRUE(controller.start(caseJson, QString::fromStdString(boxCase.string()), options));
    // About 3 s in a Release build; the sanitizer build (-O0, ASan) took 294 s.
    ASSERT_TRUE(waitFor([&] { return outcome.has_value(); }, 900000));
    ASSERT_EQ(*outcome, RunOutcome::Completed) << finishMessage.toStdString();
    ASSERT_GE(snapshots.size(), 2u);
    const FieldSnapshot& last = *snapshots.back();
    ASSERT_EQ(last.disks.size(), 1u);
    // The body's centre of mass at the end, from the monitors the run wrote.
    const results::CsvTable monitors =
        results::readCsv(options.resultsDirectory / "monitors.csv");
    const std::vector<double>& y = monitors.column("motion:y [m]").values;
    const double travel = y.back() - com[1].get<double>();
    EXPECT_LT(travel, -1e-4) << "the box should have dropped";  // it starts above its draft
    // To the digits monitors.csv keeps (10 significant).
    EXPECT_NEAR(last.disks[0].centre.y() - com[1].get<double>(), travel, 1e-9);
    EXPECT_NEAR(last.disks[0].centre.x(), 0.3, 1e-12);
    EXPECT_NEAR(last.disks[0].axis.x(), 1.0, 1e-12);  // heave only: no turn
    EXPECT_DOUBLE_EQ(last.disks[0].tipRadius, 0.004);
    expectNoThreadLeft();
}

}  // namespace
}  // namespace keelson::gui
