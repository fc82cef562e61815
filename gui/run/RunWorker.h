#pragma once
// The object that runs a case in the run controller's QThread (STYLE.md, Tiled): it
// builds the CaseRun there, takes time steps one by one, and between steps honours pause,
// stop and live setting changes. It reports through signals only (queued to the GUI
// thread): batches of step samples at most every `sampleInterval`, field snapshots at
// most every `snapshotInterval` of wall time, log lines, and the outcome.
//
// Stopping finishes the step under way and writes the fields (CaseRun::writeFields), so
// the results folder ends with a consistent state.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include <QObject>
#include <QString>

#include <nlohmann/json.hpp>

#include "gui/run/RunSnapshot.h"

namespace keelson {
class CaseRun;
struct StepReport;
}

namespace keelson::gui {

struct RunOptions {
    std::filesystem::path resultsDirectory;  // empty: the case's output.directory
    int threads = 1;                         // OpenMP threads of the solver
    bool writeFields = true;
    std::chrono::milliseconds sampleInterval{100};
    std::chrono::milliseconds snapshotInterval{500};
};

class RunWorker : public QObject {
    Q_OBJECT
public:
    // `caseDocument` must be valid with defaults filled in (CaseDocument::runnableCase).
    RunWorker(nlohmann::json caseDocument, std::filesystem::path caseFile, RunOptions options);
    ~RunWorker() override;

    // Thread-safe; take effect between time steps.
    void requestPause(bool pause);
    void requestStop();
    // A changed case value that can apply to a running case (LiveSettings.h).
    void queueLiveSetting(std::string pointer, nlohmann::json value);

public slots:
    void run();

signals:
    void logLine(const QString& line);
    void meshReady(const keelson::gui::MeshSnapshotPtr& mesh);
    void stepsTaken(const keelson::gui::StepBatch& steps);
    void fieldsReady(const keelson::gui::FieldSnapshotPtr& fields);
    void pausedChanged(bool paused);
    void finished(keelson::gui::RunOutcome outcome, const QString& message);

private:
    bool stopRequested() const;
    // Blocks while paused; returns false when asked to stop.
    bool waitWhilePaused();
    void record(const StepReport& report);
    void sendSnapshot(CaseRun& run);
    void flushSamples();
    void applyLiveSettings(CaseRun& run);

    nlohmann::json case_;
    std::filesystem::path caseFile_;
    RunOptions options_;

    std::atomic<bool> stop_{false};
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    bool pause_ = false;
    std::vector<std::pair<std::string, nlohmann::json>> liveSettings_;

    std::vector<StepSample> pending_;
    std::chrono::steady_clock::time_point lastSamples_{};
    std::chrono::steady_clock::time_point lastSnapshot_{};
    bool snapshotDue_ = true;
};

}  // namespace keelson::gui
