#include "gui/MainWindow.h"

#include <algorithm>

#include <QCloseEvent>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QFileInfo>
#include <QGuiApplication>
#include <QLabel>
#include <QMessageBox>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QScreen>
#include <QSettings>
#include <QStackedWidget>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTabWidget>
#include <QThread>
#include <QTimer>
#include <QVBoxLayout>

#include "gui/document/JsonPointerEdit.h"
#include "gui/document/SchemaProperty.h"
#include "gui/editors/BoundaryConditionEditor.h"
#include "gui/editors/DiskPreview.h"
#include "gui/editors/PropertyEditor.h"
#include "gui/geometry/HydrostaticsPanel.h"
#include "gui/plots/LivePlots.h"
#include "gui/run/LiveSettings.h"
#include "gui/run/RunProgress.h"
#include "gui/view/SceneView.h"
#include "io/case/CaseFile.h"
#include "io/geometry/GeometryImport.h"
#include "io/render/CaseDisks.h"
#include "io/render/DampingSurfaces.h"
#include "io/results/ResultsLayout.h"

namespace keelson::gui {

using nlohmann::json;

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent)
{
    setAcceptDrops(true);
    view_ = new SceneView(this);
    setCentralWidget(view_);
    createDocks();
    createActions();
    createMenus();
    progress_ = new RunProgress(this);
    latencyLabel_ = new QLabel(this);
    latencyLabel_->setToolTip(tr("How late the window answers during a run: 95 % of the checks, every "
                                 "10 ms, are answered within this time (target below 100 ms)"));
    statusBar()->addPermanentWidget(latencyLabel_);
    statusBar()->addPermanentWidget(progress_);
    connectDocument();
    connectRun();
    connectShipPreview();

    QSettings settings;
    // At first (no saved geometry) 1500 x 940 px, or nine tenths of a larger screen, so the
    // view's tool bar has room beside the case tree and the properties.
    QSize size(1500, 940);
    if (const QScreen* screen = QGuiApplication::primaryScreen()) {
        const QSize available = screen->availableGeometry().size();
        size = size.expandedTo(available * 0.9).boundedTo(available);
    }
    resize(size);
    // At first the case tree as wide as its titles, and the properties given 37 % of the
    // window (660 px, room for the boundary-condition table's longest type names, from an
    // 1800 px window), leaving the 3D view room for its tool bar.
    auto* treeDock = findChild<QDockWidget*>(QStringLiteral("caseDock"));
    auto* editorDock = findChild<QDockWidget*>(QStringLiteral("propertiesDock"));
    resizeDocks({treeDock, editorDock},
                {tree_->sizeHint().width(), std::clamp(size.width() * 37 / 100, 380, 660)},
                Qt::Horizontal);
    restoreGeometry(settings.value("window/geometry").toByteArray());
    restoreState(settings.value("window/state").toByteArray());
    updateRecentMenu();
    updateActions();
    updateTitle();
}

MainWindow::~MainWindow()
{
    // The members are destroyed before QObject drops this window's connections, and the
    // document's undo stack signals as it goes: nothing may reach the window's slots then
    // (they use the run controller and the ship preview, destroyed before the document).
    disconnect(document_.undoStack(), nullptr, this, nullptr);
    disconnect(&document_, nullptr, this, nullptr);
    disconnect(&run_, nullptr, this, nullptr);
    document_.setEditGuard({});
    run_.stopAndWait();
    if (geometryReader_ != nullptr) {
        geometryReader_->wait();
        delete geometryReader_;
    }
}

void MainWindow::createDocks()
{
    tree_ = new CaseTree(document_, this);
    auto* treeDock = new QDockWidget(tr("Case"), this);
    treeDock->setObjectName("caseDock");
    treeDock->setWidget(tree_);
    addDockWidget(Qt::LeftDockWidgetArea, treeDock);

    properties_ = new PropertyEditor(document_, this);
    conditions_ = new BoundaryConditionEditor(document_, this);
    // The property page: the editor, with the disks' force distributions under it while
    // the propulsion part of the case is open.
    propertyPage_ = new QWidget(this);
    auto* pageLayout = new QVBoxLayout(propertyPage_);
    pageLayout->setContentsMargins(0, 0, 0, 0);
    diskPreview_ = new DiskPreview(propertyPage_);
    diskPreview_->setVisible(false);
    hydrostatics_ = new HydrostaticsPanel(propertyPage_);
    hydrostatics_->setVisible(false);
    pageLayout->addWidget(properties_, 3);
    pageLayout->addWidget(diskPreview_, 2);
    pageLayout->addWidget(hydrostatics_, 3);
    connect(&document_, &CaseDocument::changed, this, [this](const QString& pointer) {
        if (diskPreview_->isVisible() &&
            (pointer.startsWith("/propulsion") || pointer.startsWith("/fluids") || pointer.isEmpty())) {
            diskPreview_->showCase(document_.caseJson(), document_.filePath().toStdString());
        }
    });
    editors_ = new QStackedWidget(this);
    editors_->addWidget(propertyPage_);
    editors_->addWidget(conditions_);
    auto* editorDock = new QDockWidget(tr("Properties"), this);
    editorDock->setObjectName("propertiesDock");
    editorDock->setWidget(editors_);
    editorDock->setMinimumWidth(380);
    addDockWidget(Qt::RightDockWidgetArea, editorDock);

    plots_ = new LivePlots(this);
    log_ = new QPlainTextEdit(this);
    log_->setReadOnly(true);
    log_->setMaximumBlockCount(20000);
    log_->setFont(QFont(QStringLiteral("monospace"), 9));
    auto* bottom = new QTabWidget(this);
    bottom->addTab(plots_, tr("Plots"));
    bottom->addTab(log_, tr("Log"));
    auto* bottomDock = new QDockWidget(tr("Run"), this);
    bottomDock->setObjectName("runDock");
    bottomDock->setWidget(bottom);
    addDockWidget(Qt::BottomDockWidgetArea, bottomDock);
    resizeDocks({bottomDock}, {300}, Qt::Vertical);
}

void MainWindow::connectDocument()
{
    connect(tree_, &CaseTree::selected, this, &MainWindow::showSelection);
    connect(properties_, &PropertyEditor::editRefused, this, [this](const QString& reason) {
        statusBar()->showMessage(tr("Not changed: %1").arg(reason), 8000);
    });
    connect(conditions_, &BoundaryConditionEditor::editRefused, this, [this](const QString& reason) {
        statusBar()->showMessage(tr("Not changed: %1").arg(reason), 8000);
    });
    connect(&document_, &CaseDocument::modifiedChanged, this, &MainWindow::updateTitle);
    connect(&document_, &CaseDocument::filePathChanged, this, &MainWindow::updateTitle);
    connect(&document_, &CaseDocument::documentReset, this, [this] {
        updateTitle();
        requestPreview();
        if (!run_.isActive()) showCaseTimeSpan();
        QTimer::singleShot(0, this, [this] {
            if (tree_->currentItem() == nullptr) tree_->selectPointer("/solver");
        });
    });
    connect(&document_, &CaseDocument::changed, this, [this](const QString& pointer) {
        updateTitle();
        if (run_.isActive()) {
            // The running case takes the new values (or the defaults, when they were removed);
            // an edit may have replaced a whole section that holds some.
            for (const std::string& p : liveSettingsUnder(pointer.toStdString())) {
                std::optional<json> value = valueAt(document_.caseJson(), p);
                if (!value) value = describeProperty(document_.caseJson(), p).defaultValue;
                if (value) run_.applyLiveSetting(p, *value);
            }
        }
        // Disks are drawn over the mesh on show: no new mesh for them.
        if (!run_.isActive() && (pointer.startsWith("/propulsion") || pointer.isEmpty())) {
            view_->setDisks(render::caseDiskOutlines(document_.caseJson()));
        }
        if (pointer.startsWith("/waveDamping") || pointer.isEmpty()) {
            view_->setDampingZones(render::caseDampingZones(document_.caseJson()));
        }
        if (!run_.isActive() && (pointer.startsWith("/solver") || pointer.isEmpty())) {
            showCaseTimeSpan();
        }
        for (const char* part : {"/mesh", "/name", "/initialConditions", "/fluids", "/boundaryConditions"}) {
            if (pointer.startsWith(part) || pointer.isEmpty()) {
                requestPreview();
                break;
            }
        }
    });
    connect(&preview_, &MeshPreview::ready, this,
            [this](const MeshSnapshotPtr& mesh, const FieldSnapshotPtr& initial, const std::vector<Patch>& patches) {
                if (run_.isActive()) return;
                view_->showMesh(mesh);
                if (initial) view_->showFields(initial);
                conditions_->setMeshPatches(patches);
            });
    connect(&preview_, &MeshPreview::failed, this, [this](const QString& reason) {
        if (reason == lastPreviewProblem_) return;  // said once, not at every edit
        lastPreviewProblem_ = reason;
        log(tr("The case cannot be set up yet: %1").arg(reason));
    });
    connect(view_, &SceneView::patchPicked, this, [this](const QString& name) {
        tree_->selectPatch(name.toStdString());
    });
    document_.setEditGuard([this](const std::string& pointer, const json*) {
        if (!run_.isActive()) return QString();
        return QString::fromStdString(liveEditRefusal(pointer));
    });
}

void MainWindow::connectRun()
{
    connect(&run_, &RunController::stateChanged, this, [this] { updateActions(); });
    connect(&run_, &RunController::logLine, this, &MainWindow::log);
    connect(&run_, &RunController::meshReady, this, [this](const MeshSnapshotPtr& mesh) {
        resultsDirectory_ = QString::fromStdString(mesh->resultsDirectory);
        view_->useRunMesh(mesh);
        plots_->followMonitors(QString::fromStdString(results::monitorsFile(mesh->resultsDirectory).string()));
    });
    connect(&run_, &RunController::stepsTaken, this, [this](const StepBatch& steps) {
        plots_->addSteps(steps);
        progress_->addSteps(steps);
    });
    connect(&run_, &RunController::fieldsReady, view_, &SceneView::showFields);
    connect(&run_, &RunController::runFinished, this, [this](RunOutcome outcome, const QString& message) {
        latency_.stop();
        plots_->finishMonitors();
        view_->setLive(false);
        const QString latency = tr("event-loop latency during the run: max %1 ms, 99%% %2 ms")
                                    .arg(latency_.maximumMilliseconds(), 0, 'f', 1)
                                    .arg(latency_.quantileMilliseconds(0.99), 0, 'f', 1);
        log(message);
        log(latency);
        progress_->end(message);
        if (outcome == RunOutcome::Failed) {
            QMessageBox::critical(this, tr("Run failed"), message);
            return;
        }
        if (!resultsDirectory_.isEmpty()) view_->showResults(resultsDirectory_);
        statusBar()->showMessage(message, 10000);
    });
    // The progress and latency displays change with the plots, in the same repaint.
    connect(plots_, &LivePlots::ticked, this, [this] {
        progress_->refresh();
        if (!latency_.isRunning() || latency_.sampleCount() == 0) return;
        const QString text = tr("UI latency %1 ms").arg(latency_.quantileMilliseconds(0.95), 0, 'f', 0);
        if (latencyLabel_->text() != text) latencyLabel_->setText(text);
    });
}

void MainWindow::showSelection(const CaseTreeSelection& selection)
{
    if (selection.section == CaseSection::BoundaryConditions) {
        editors_->setCurrentWidget(conditions_);
        view_->setShipFocus(false);
        if (!selection.patch.empty()) conditions_->selectCondition(selection.patch, "U");
        view_->highlightPatch(QString::fromStdString(selection.patch));
        return;
    }
    editors_->setCurrentWidget(propertyPage_);
    view_->highlightPatch(QString());
    properties_->showPointer(selection.pointer, selection.title);
    const bool propulsion = selection.pointer.rfind("/propulsion", 0) == 0;
    diskPreview_->setVisible(propulsion);
    if (propulsion) diskPreview_->showCase(document_.caseJson(), document_.filePath().toStdString());
    const bool ship = isCaseSectionWithShip(selection.pointer);
    hydrostatics_->setVisible(ship);
    view_->setShipFocus(ship);
    if (selection.section == CaseSection::Results && !run_.isActive()) {
        const QString dir = resultsDirectory_.isEmpty() ? runResultsDirectory() : resultsDirectory_;
        if (!dir.isEmpty() && view_->showResults(dir)) resultsDirectory_ = dir;
    }
}

void MainWindow::updateTitle()
{
    const QString file = document_.hasFile() ? QFileInfo(document_.filePath()).fileName() : tr("untitled");
    setWindowTitle(tr("%1 (%2)[*] \u2014 Keelson").arg(document_.caseName(), file));
    setWindowModified(document_.isModified());
}

void MainWindow::log(const QString& line)
{
    log_->appendPlainText(QDateTime::currentDateTime().toString("hh:mm:ss  ") + line);
}

void MainWindow::showProblems(const QString& title)
{
    const auto problems = document_.problems();
    if (problems.empty()) return;
    QStringList lines;
    for (const CaseProblem& p : problems) lines << QString::fromStdString(p.message());
    for (const QString& line : lines) log(line);
    QMessageBox::warning(this, title, tr("The case has %n problem(s):\n\n", nullptr, int(lines.size())) +
                                          lines.mid(0, 10).join('\n'));
}

QString MainWindow::runResultsDirectory() const
{
    if (document_.hasFile()) {
        const std::string dir = document_.caseJson().value("/output/directory"_json_pointer, std::string("results"));
        return QString::fromStdString(resolveCasePath(document_.filePath().toStdString(), dir).string());
    }
    // An untitled case runs into the user's data folder, never next to the example it came from.
    const QString base = QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation);
    return QDir(base).filePath(QStringLiteral("runs/") + document_.caseName());
}

void MainWindow::startRun()
{
    if (run_.state() == RunController::State::Paused) {
        run_.resume();
        return;
    }
    if (run_.isActive()) return;
    if (!document_.problems().empty()) {
        showProblems(tr("The case cannot run"));
        return;
    }
    const json runnable = document_.runnableCase();
    RunOptions options;
    options.resultsDirectory = runResultsDirectory().toStdString();
    options.threads = runnable.value("/solver/threads"_json_pointer, 0);
    resultsDirectory_ = runResultsDirectory();
    plots_->setTimeSpan(runnable["solver"].value("startTime", 0.0),
                        runnable["solver"]["endTime"].get<double>());
    plots_->clear();
    view_->setLive(true);
    progress_->begin(runnable["solver"].value("startTime", 0.0), runnable["solver"]["endTime"].get<double>());
    log(tr("Running %1 into %2").arg(document_.caseName(), resultsDirectory_));
    latency_.start();
    run_.start(runnable, caseFileForRun(), options);
}

void MainWindow::showCaseTimeSpan()
{
    const json& doc = document_.caseJson();
    const json* solver = doc.is_object() && doc.contains("solver") ? &doc["solver"] : nullptr;
    if (solver == nullptr || !solver->is_object()) return;
    const auto number = [&](const char* key, double fallback) {
        const auto it = solver->find(key);
        return it != solver->end() && it->is_number() ? it->get<double>() : fallback;
    };
    plots_->setTimeSpan(number("startTime", 0.0), number("endTime", 0.0));
}

QString MainWindow::caseFileForRun() const
{
    // An untitled case came from the example and finds its relative paths beside it.
    return document_.hasFile() ? document_.filePath() : CaseDocument::templateCasePath();
}

void MainWindow::requestPreview()
{
    if (run_.isActive()) return;
    view_->setDisks(render::caseDiskOutlines(document_.caseJson()));
    view_->setDampingZones(render::caseDampingZones(document_.caseJson()));
    if (document_.problems().empty()) {
        const json runnable = document_.runnableCase();
        preview_.request(document_.caseJson(), &runnable, caseFileForRun());
    } else {
        preview_.request(document_.caseJson(), nullptr, caseFileForRun());
    }
}

void MainWindow::pauseRun() { run_.pause(); }
void MainWindow::stopRun() { run_.stop(); }

void MainWindow::closeEvent(QCloseEvent* event)
{
    if (run_.isActive()) {
        const auto answer = QMessageBox::question(
            this, tr("A run is going"),
            tr("%1 is running. Stop it (the fields are written) and close?").arg(document_.caseName()),
            QMessageBox::Yes | QMessageBox::No, QMessageBox::No);
        if (answer != QMessageBox::Yes) {
            event->ignore();
            return;
        }
        run_.stopAndWait();
    }
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    QSettings settings;
    settings.setValue("window/geometry", saveGeometry());
    settings.setValue("window/state", saveState());
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event)
{
    for (const QUrl& url : event->mimeData()->urls()) {
        if (url.isLocalFile() && (url.toLocalFile().endsWith(".json", Qt::CaseInsensitive) ||
                                  isSupportedGeometryFile(url.toLocalFile().toStdString()))) {
            event->acceptProposedAction();
            return;
        }
    }
}

void MainWindow::dropEvent(QDropEvent* event)
{
    for (const QUrl& url : event->mimeData()->urls()) {
        if (url.isLocalFile() && url.toLocalFile().endsWith(".json", Qt::CaseInsensitive)) {
            event->acceptProposedAction();
            // After the drop returns: a modal question inside a drop handler upsets some desktops.
            const QString file = url.toLocalFile();
            QTimer::singleShot(0, this, [this, file] { openCase(file); });
            return;
        }
        if (url.isLocalFile() && isSupportedGeometryFile(url.toLocalFile().toStdString())) {
            event->acceptProposedAction();
            const QString file = url.toLocalFile();
            QTimer::singleShot(0, this, [this, file] { importGeometry(file); });
            return;
        }
    }
}

}  // namespace keelson::gui
