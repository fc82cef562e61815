#include "gui/run/RunController.h"

#include <QThread>

namespace keelson::gui {

RunController::RunController(QObject* parent) : QObject(parent)
{
    qRegisterMetaType<StepBatch>();
    qRegisterMetaType<MeshSnapshotPtr>();
    qRegisterMetaType<FieldSnapshotPtr>();
    qRegisterMetaType<RunOutcome>();
}

RunController::~RunController() { stopAndWait(); }

bool RunController::start(const nlohmann::json& runnableCase, const QString& caseFile,
                          RunOptions options)
{
    if (isActive()) return false;
    thread_ = new QThread();
    thread_->setObjectName(QStringLiteral("keelson-run"));
    worker_ = new RunWorker(runnableCase, caseFile.toStdString(), std::move(options));
    worker_->moveToThread(thread_);
    // Queued: the worker emits from its thread; the slots run in this (the GUI) thread.
    // Each run has its number, so that signals still queued from an earlier run (stopped
    // and joined by stopAndWait) cannot reach the next one.
    const unsigned run = ++runNumber_;
    connect(thread_, &QThread::started, worker_, &RunWorker::run);
    connect(worker_, &RunWorker::logLine, this, [this, run](const QString& line) {
        if (run == runNumber_) emit logLine(line);
    }, Qt::QueuedConnection);
    connect(worker_, &RunWorker::meshReady, this, [this, run](const MeshSnapshotPtr& mesh) {
        if (run == runNumber_) emit meshReady(mesh);
    }, Qt::QueuedConnection);
    connect(worker_, &RunWorker::stepsTaken, this, [this, run](const StepBatch& steps) {
        if (run == runNumber_) emit stepsTaken(steps);
    }, Qt::QueuedConnection);
    connect(worker_, &RunWorker::fieldsReady, this, [this, run](const FieldSnapshotPtr& fields) {
        if (run == runNumber_) emit fieldsReady(fields);
    }, Qt::QueuedConnection);
    connect(worker_, &RunWorker::pausedChanged, this, [this, run](bool paused) {
        if (run != runNumber_ || worker_ == nullptr || state_ == State::Stopping) return;
        setState(paused ? State::Paused : State::Running);
    }, Qt::QueuedConnection);
    connect(worker_, &RunWorker::finished, this,
            [this, run](RunOutcome outcome, const QString& message) {
                if (run == runNumber_) onWorkerFinished(outcome, message);
            }, Qt::QueuedConnection);
    setState(State::Running);
    thread_->start();
    return true;
}

void RunController::pause()
{
    if (worker_ != nullptr && state_ == State::Running) worker_->requestPause(true);
}

void RunController::resume()
{
    if (worker_ != nullptr && state_ == State::Paused) worker_->requestPause(false);
}

void RunController::stop()
{
    if (worker_ == nullptr || state_ == State::Stopping) return;
    worker_->requestStop();
    thread_->requestInterruption();
    setState(State::Stopping);
}

void RunController::stopAndWait()
{
    if (worker_ == nullptr) return;
    stop();
    joinWorker();
    setState(State::Idle);
}

void RunController::applyLiveSetting(const std::string& pointer, const nlohmann::json& value)
{
    if (worker_ != nullptr) worker_->queueLiveSetting(pointer, value);
}

void RunController::setState(State state)
{
    if (state_ == state) return;
    state_ = state;
    emit stateChanged(state_);
}

void RunController::joinWorker()
{
    if (thread_ == nullptr) return;
    // The worker's run() returns after its step; then the thread's event loop can quit.
    thread_->requestInterruption();
    thread_->quit();
    thread_->wait();
    // The thread has ended: deleting its objects from here is safe, and queued signals
    // still addressed to this controller from the worker are discarded with the sender.
    delete worker_;
    worker_ = nullptr;
    delete thread_;
    thread_ = nullptr;
}

void RunController::onWorkerFinished(RunOutcome outcome, const QString& message)
{
    joinWorker();
    setState(State::Idle);
    emit runFinished(outcome, message);
}

}  // namespace keelson::gui
