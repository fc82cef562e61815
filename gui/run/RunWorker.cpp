#include "gui/run/RunWorker.h"

#include <exception>
#include <sstream>

#include <QThread>

#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

#include "gui/run/LiveSettings.h"
#include "io/case/CaseProblem.h"
#include "io/results/MeshToVtk.h"
#include "io/setup/CaseRun.h"
#include "io/setup/PropulsionFromCase.h"

namespace keelson::gui {

using Clock = std::chrono::steady_clock;

RunWorker::RunWorker(nlohmann::json caseDocument, std::filesystem::path caseFile,
                     RunOptions options)
    : case_(std::move(caseDocument)), caseFile_(std::move(caseFile)), options_(options)
{
}

RunWorker::~RunWorker() = default;

void RunWorker::requestPause(bool pause)
{
    {
        std::lock_guard lock(mutex_);
        pause_ = pause;
    }
    wake_.notify_all();
}

void RunWorker::requestStop()
{
    stop_ = true;
    wake_.notify_all();
}

void RunWorker::queueLiveSetting(std::string pointer, nlohmann::json value)
{
    std::lock_guard lock(mutex_);
    liveSettings_.emplace_back(std::move(pointer), std::move(value));
}

bool RunWorker::stopRequested() const
{
    return stop_ || QThread::currentThread()->isInterruptionRequested();
}

bool RunWorker::waitWhilePaused()
{
    std::unique_lock lock(mutex_);
    if (!pause_) return !stopRequested();
    lock.unlock();
    flushSamples();
    emit pausedChanged(true);
    lock.lock();
    // The timeout only bounds how late an interruption request (which cannot notify) is seen.
    while (pause_ && !stopRequested()) wake_.wait_for(lock, std::chrono::milliseconds(50));
    const bool resumed = !stopRequested();
    lock.unlock();
    emit pausedChanged(false);
    return resumed;
}

void RunWorker::record(const StepReport& report)
{
    StepSample s;
    s.step = report.step;
    s.time = report.time;
    s.deltaT = report.deltaT;
    s.endTime = report.endTime;
    s.courant = report.courant;
    s.interfaceCourant = report.interfaceCourant;
    s.waterVolume = report.waterVolume;
    s.wallSeconds = report.wallSeconds;
    s.continuityError = report.diagnostics.continuityError;
    s.linearSolves = static_cast<int>(report.diagnostics.solves.size());
    for (const SolverPerformance& solve : report.diagnostics.solves) {
        bool seen = false;
        for (const auto& [field, unused] : s.residuals) seen = seen || field == solve.field;
        if (!seen) s.residuals.emplace_back(solve.field, solve.initialResidual);
    }
    pending_.push_back(std::move(s));
    if (Clock::now() - lastSamples_ >= options_.sampleInterval) flushSamples();
    if (Clock::now() - lastSnapshot_ >= options_.snapshotInterval) snapshotDue_ = true;
}

void RunWorker::flushSamples()
{
    if (pending_.empty()) return;
    emit stepsTaken(std::make_shared<const std::vector<StepSample>>(std::move(pending_)));
    pending_.clear();
    lastSamples_ = Clock::now();
}

void RunWorker::sendSnapshot(CaseRun& run)
{
    auto snapshot = std::make_shared<FieldSnapshot>();
    const TwoPhasePimple& model = run.model();
    snapshot->step = run.simulation().stepCount();
    snapshot->time = run.simulation().time();
    snapshot->alpha = model.alpha().internal();
    snapshot->pRgh = model.pRgh().internal();
    snapshot->p = model.p();
    snapshot->U = model.U().internal();
    if (run.bodyCoupling() != nullptr) {
        // The mesh follows a body: the view needs the points and patches of this moment.
        snapshot->points = run.mesh().points();
        snapshot->boundary = results::boundaryToVtk(run.mesh());
        // Body-frame disks ride with the body (earth-frame ones stay where the case put
        // them, but all are sent so the view draws one consistent set).
        if (const CasePropulsion* propulsion = run.propulsion()) {
            for (std::size_t i = 0; i < propulsion->size(); ++i) {
                const ActuatorDisk& disk = propulsion->disk(i);
                snapshot->disks.push_back({disk.centre(), disk.axis(),
                                           disk.geometry().hubRadius,
                                           disk.geometry().tipRadius});
            }
        }
    }
    emit fieldsReady(std::move(snapshot));
    lastSnapshot_ = Clock::now();
    snapshotDue_ = false;
}

void RunWorker::applyLiveSettings(CaseRun& run)
{
    std::vector<std::pair<std::string, nlohmann::json>> settings;
    {
        std::lock_guard lock(mutex_);
        settings.swap(liveSettings_);
    }
    for (const auto& [pointer, value] : settings) {
        applyLiveSetting(run.model().settings(), pointer, value);
        std::ostringstream line;
        line << pointer.substr(1) << " = " << value.dump() << " from step "
             << run.simulation().stepCount() + 1;
        emit logLine(QString::fromStdString(line.str()));
    }
}

void RunWorker::run()
{
#ifdef __linux__
    // The solver is background work: a higher nice value for this thread (and the OpenMP
    // threads it starts, which inherit it) lets the window's thread have a core first, so
    // the GUI stays responsive on a busy machine. QThread priorities do nothing for
    // SCHED_OTHER threads on Linux, hence setpriority on the thread id.
    setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 10);
#endif
    try {
        CaseRunOptions caseOptions;
        caseOptions.resultsDirectory = options_.resultsDirectory;
        caseOptions.threads = options_.threads;
        caseOptions.writeFields = options_.writeFields;
        caseOptions.log = [this](const std::string& line) { emit logLine(QString::fromStdString(line)); };
        CaseRun run(case_, caseFile_, caseOptions);

        auto mesh = std::make_shared<MeshSnapshot>();
        mesh->cells = results::cellsToVtk(run.mesh());
        mesh->boundary = results::boundaryToVtk(run.mesh());
        mesh->gravity = run.model().gravity();
        mesh->caseName = run.name();
        mesh->resultsDirectory = run.resultsDirectory().string();
        emit meshReady(std::move(mesh));
        emit logLine(tr("results in %1").arg(QString::fromStdString(run.resultsDirectory().string())));

        run.simulation().addCallback("gui", Schedule::everyStep(),
                                     [this](const Simulation&, const StepReport& report) {
                                         record(report);
                                     });
        lastSamples_ = lastSnapshot_ = Clock::now();
        sendSnapshot(run);  // the initial state

        bool completed = false;
        while (waitWhilePaused()) {
            applyLiveSettings(run);
            if (!run.simulation().step()) {
                completed = true;
                break;
            }
            if (snapshotDue_) sendSnapshot(run);
        }
        flushSamples();
        sendSnapshot(run);
        const QString when = tr("t = %1 s (step %2)")
                                 .arg(run.simulation().time())
                                 .arg(run.simulation().stepCount());
        if (completed) {
            emit finished(RunOutcome::Completed, tr("reached the end time at %1").arg(when));
        } else {
            run.writeFields();
            emit finished(RunOutcome::Stopped, tr("stopped at %1; fields written").arg(when));
        }
    } catch (const SimulationDiverged& e) {
        flushSamples();
        emit finished(RunOutcome::Failed, tr("the solution diverged: %1").arg(e.what()));
    } catch (const CaseSetupError& e) {
        emit finished(RunOutcome::Failed, tr("the case cannot be set up: %1").arg(e.what()));
    } catch (const CaseError& e) {
        emit finished(RunOutcome::Failed, QString::fromStdString(e.problem().message()));
    } catch (const std::exception& e) {
        flushSamples();
        emit finished(RunOutcome::Failed, tr("the solver stopped with an error: %1").arg(e.what()));
    }
}

}  // namespace keelson::gui
