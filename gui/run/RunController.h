#pragma once
// Runs a case in a worker thread and turns it into Qt signals for the GUI thread
// (STYLE.md, Tiled: a worker object moved to a QThread, results by queued signals, shutdown
// by requestInterruption(); quit(); wait()). One run at a time.
//
// States: Idle -> start() -> Running <-> Paused (pause()/resume(), confirmed by the worker
// between steps) -> stop() -> Stopping -> Idle, or Running -> Idle at the end time or on an
// error. runFinished() tells how it ended. Destroying the controller during a run stops
// the worker and waits for it, so no thread outlives the controller.

#include <memory>

#include <QObject>
#include <QString>

#include <nlohmann/json.hpp>

#include "gui/run/RunSnapshot.h"
#include "gui/run/RunWorker.h"

class QThread;

namespace keelson::gui {

class RunController : public QObject {
    Q_OBJECT
public:
    enum class State { Idle, Running, Paused, Stopping };
    Q_ENUM(State)

    explicit RunController(QObject* parent = nullptr);
    ~RunController() override;

    // Starts a run of `runnableCase` (valid, defaults filled in); `caseFile` locates its
    // relative paths. Returns false when a run is already going.
    bool start(const nlohmann::json& runnableCase, const QString& caseFile, RunOptions options);
    void pause();
    void resume();
    // Asks the worker to stop after the step under way (it writes the fields first).
    void stop();
    // stop() and wait until the worker thread has ended (for closing the window).
    void stopAndWait();

    State state() const { return state_; }
    bool isActive() const { return state_ != State::Idle; }
    // Queues a NextStep edit (LiveSettings.h) for the running case.
    void applyLiveSetting(const std::string& pointer, const nlohmann::json& value);

signals:
    void stateChanged(keelson::gui::RunController::State state);
    void logLine(const QString& line);
    void meshReady(const keelson::gui::MeshSnapshotPtr& mesh);
    void stepsTaken(const keelson::gui::StepBatch& steps);
    void fieldsReady(const keelson::gui::FieldSnapshotPtr& fields);
    void runFinished(keelson::gui::RunOutcome outcome, const QString& message);

private:
    void setState(State state);
    void onWorkerFinished(RunOutcome outcome, const QString& message);
    void joinWorker();

    State state_ = State::Idle;
    QThread* thread_ = nullptr;
    RunWorker* worker_ = nullptr;
    unsigned runNumber_ = 0;
};

}  // namespace keelson::gui
