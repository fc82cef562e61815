// The menus, toolbar and shortcuts of the main window, and the file commands behind them.
#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>

#include "gui/MainWindow.h"
#include "gui/document/CaseCommands.h"
#include "gui/run/LiveSettings.h"
#include "gui/view/SceneView.h"

namespace keelson::gui {

namespace {
constexpr int MaxRecentFiles = 8;
const char* const RecentKey = "recentFiles";
}  // namespace

void MainWindow::createActions()
{
    QStyle* s = style();
    newAction_ = new QAction(s->standardIcon(QStyle::SP_FileIcon), tr("&New"), this);
    newAction_->setShortcut(QKeySequence::New);
    newAction_->setStatusTip(tr("A new case from the dam-break example"));
    connect(newAction_, &QAction::triggered, this, [this] { newCase(); });

    openAction_ = new QAction(s->standardIcon(QStyle::SP_DialogOpenButton), tr("&Open..."), this);
    openAction_->setShortcut(QKeySequence::Open);
    connect(openAction_, &QAction::triggered, this, [this] {
        const QString file = QFileDialog::getOpenFileName(this, tr("Open case"), QString(),
                                                          tr("Keelson cases (*.json);;All files (*)"));
        if (!file.isEmpty()) openCase(file);
    });

    createGeometryAction();
    createOpenFoamActions();

    saveAction_ = new QAction(s->standardIcon(QStyle::SP_DialogSaveButton), tr("&Save"), this);
    saveAction_->setShortcut(QKeySequence::Save);
    connect(saveAction_, &QAction::triggered, this, [this] { save(); });
    saveAsAction_ = new QAction(tr("Save &As..."), this);
    saveAsAction_->setShortcut(QKeySequence::SaveAs);
    connect(saveAsAction_, &QAction::triggered, this, [this] { saveAs(); });

    undoAction_ = new QAction(s->standardIcon(QStyle::SP_ArrowBack), tr("&Undo"), this);
    undoAction_->setShortcut(QKeySequence::Undo);
    connect(undoAction_, &QAction::triggered, this, [this] { guardedUndo(false); });
    redoAction_ = new QAction(s->standardIcon(QStyle::SP_ArrowForward), tr("&Redo"), this);
    redoAction_->setShortcut(QKeySequence::Redo);
    connect(redoAction_, &QAction::triggered, this, [this] { guardedUndo(true); });
    QUndoStack* stack = document_.undoStack();
    connect(stack, &QUndoStack::canUndoChanged, this, [this] { updateActions(); });
    connect(stack, &QUndoStack::canRedoChanged, this, [this] { updateActions(); });
    connect(stack, &QUndoStack::undoTextChanged, this, [this] { updateActions(); });
    connect(stack, &QUndoStack::redoTextChanged, this, [this] { updateActions(); });

    runAction_ = new QAction(s->standardIcon(QStyle::SP_MediaPlay), tr("&Run"), this);
    runAction_->setShortcut(Qt::Key_F5);
    runAction_->setStatusTip(tr("Run the case (or resume a paused run)"));
    connect(runAction_, &QAction::triggered, this, &MainWindow::startRun);
    pauseAction_ = new QAction(s->standardIcon(QStyle::SP_MediaPause), tr("&Pause"), this);
    pauseAction_->setShortcut(Qt::Key_F6);
    connect(pauseAction_, &QAction::triggered, this, &MainWindow::pauseRun);
    stopAction_ = new QAction(s->standardIcon(QStyle::SP_MediaStop), tr("S&top"), this);
    stopAction_->setShortcut(QKeySequence(QStringLiteral("Shift+F5")));
    stopAction_->setStatusTip(tr("Stop after the step under way; the fields are written"));
    connect(stopAction_, &QAction::triggered, this, &MainWindow::stopRun);

    quitAction_ = new QAction(tr("&Quit"), this);
    quitAction_->setShortcut(QKeySequence::Quit);
    connect(quitAction_, &QAction::triggered, this, &QWidget::close);

    auto* toolbar = addToolBar(tr("Main"));
    toolbar->setObjectName("mainToolBar");
    toolbar->addActions({newAction_, openAction_, saveAction_, importGeometryAction_});
    toolbar->addSeparator();
    toolbar->addActions({undoAction_, redoAction_});
    toolbar->addSeparator();
    toolbar->addActions({runAction_, pauseAction_, stopAction_});
}

void MainWindow::createMenus()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addActions({newAction_, openAction_});
    recentMenu_ = file->addMenu(tr("Open &Recent"));
    file->addSeparator();
    file->addActions({saveAction_, saveAsAction_});
    file->addSeparator();
    file->addAction(importGeometryAction_);
    file->addSeparator();
    file->addActions({exportOpenFoamAction_, openOpenFoamResultsAction_});
    file->addSeparator();
    file->addAction(quitAction_);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    edit->addActions({undoAction_, redoAction_});

    QMenu* run = menuBar()->addMenu(tr("&Run"));
    run->addActions({runAction_, pauseAction_, stopAction_});

    viewMenu_ = menuBar()->addMenu(tr("&View"));
    const std::pair<render::CameraPreset, QString> presets[] = {
        {render::CameraPreset::Side, tr("&Side")}, {render::CameraPreset::Top, tr("&Top")},
        {render::CameraPreset::Bow, tr("&Bow")},   {render::CameraPreset::Stern, tr("S&tern")},
        {render::CameraPreset::Iso, tr("&Iso")},   {render::CameraPreset::Fit, tr("&Fit to view")}};
    int number = 1;
    for (const auto& [preset, label] : presets) {
        QAction* action = viewMenu_->addAction(label);
        action->setShortcut(QKeySequence(QStringLiteral("Ctrl+%1").arg(number++)));
        const render::CameraPreset p = preset;
        connect(action, &QAction::triggered, this, [this, p] { view_->setCamera(p); });
    }
    viewMenu_->addSeparator();
    for (QDockWidget* dock : findChildren<QDockWidget*>()) viewMenu_->addAction(dock->toggleViewAction());

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About Keelson"), this, [this] {
        QMessageBox::about(this, tr("About Keelson"),
                           tr("<b>Keelson %1</b><br>A workbench for ship hydrodynamics: two-phase VOF "
                              "with PIMPLE, rigid-body motion and actuator disks.")
                               .arg(QStringLiteral(KEELSON_VERSION)));
    });
}

void MainWindow::updateActions()
{
    using S = RunController::State;
    const S state = run_.state();
    QUndoStack* stack = document_.undoStack();
    undoAction_->setEnabled(stack->canUndo());
    redoAction_->setEnabled(stack->canRedo());
    undoAction_->setText(stack->canUndo() ? tr("&Undo %1").arg(stack->undoText()) : tr("&Undo"));
    redoAction_->setText(stack->canRedo() ? tr("&Redo %1").arg(stack->redoText()) : tr("&Redo"));
    runAction_->setEnabled(state == S::Idle || state == S::Paused);
    runAction_->setText(state == S::Paused ? tr("&Resume") : tr("&Run"));
    pauseAction_->setEnabled(state == S::Running);
    stopAction_->setEnabled(state == S::Running || state == S::Paused);
    newAction_->setEnabled(state == S::Idle);
    openAction_->setEnabled(state == S::Idle);
    importGeometryAction_->setEnabled(state == S::Idle);
    openOpenFoamResultsAction_->setEnabled(state == S::Idle);  // the 3D view follows the run
    recentMenu_->setEnabled(state == S::Idle);
}

void MainWindow::guardedUndo(bool redo)
{
    QUndoStack* stack = document_.undoStack();
    const int index = redo ? stack->index() : stack->index() - 1;
    if (index < 0 || index >= stack->count()) return;
    if (run_.isActive()) {
        // Undo bypasses the edit checks, so it must not change what the running case was built from.
        const auto* command = dynamic_cast<const CaseCommand*>(stack->command(index));
        if (command != nullptr && classifyLiveEdit(command->pointer()) == LiveEdit::Refused) {
            statusBar()->showMessage(tr("Not undone: %1").arg(QString::fromStdString(liveEditRefusal(command->pointer()))),
                                     8000);
            return;
        }
    }
    redo ? stack->redo() : stack->undo();
}

void MainWindow::updateRecentMenu()
{
    recentMenu_->clear();
    const QStringList files = QSettings().value(RecentKey).toStringList();
    for (const QString& file : files) {
        recentMenu_->addAction(QFileInfo(file).fileName() + QStringLiteral("  \u2014  ") + file, this,
                               [this, file] { openCase(file); });
    }
    recentMenu_->setEnabled(!files.isEmpty());
}

void MainWindow::addRecentFile(const QString& path)
{
    QSettings settings;
    QStringList files = settings.value(RecentKey).toStringList();
    files.removeAll(path);
    files.prepend(path);
    while (files.size() > MaxRecentFiles) files.removeLast();
    settings.setValue(RecentKey, files);
    updateRecentMenu();
}

bool MainWindow::openCase(const QString& path, bool ask)
{
    if (run_.isActive()) {
        statusBar()->showMessage(tr("Stop the run before opening another case"), 6000);
        return false;
    }
    if (ask && !maybeSave()) return false;
    try {
        document_.open(path);
    } catch (const CaseError& e) {
        QMessageBox::warning(this, tr("Open case"), QString::fromStdString(e.problem().message()));
        return false;
    }
    resultsDirectory_.clear();
    addRecentFile(document_.filePath());
    log(tr("Opened %1").arg(document_.filePath()));
    showProblems(tr("Problems in the case"));
    return true;
}

void MainWindow::newCase(bool ask)
{
    if (run_.isActive() || (ask && !maybeSave())) return;
    try {
        document_.newCase();
    } catch (const CaseError& e) {
        QMessageBox::critical(this, tr("New case"), QString::fromStdString(e.problem().message()));
        return;
    }
    resultsDirectory_.clear();
    log(tr("New case from %1").arg(CaseDocument::templateCasePath()));
}

bool MainWindow::save()
{
    if (!document_.hasFile()) return saveAs();
    try {
        document_.save();
    } catch (const CaseError& e) {
        QMessageBox::warning(this, tr("Save case"), QString::fromStdString(e.problem().message()));
        return false;
    }
    statusBar()->showMessage(tr("Saved %1").arg(document_.filePath()), 4000);
    return true;
}

bool MainWindow::saveAs()
{
    const QString file = QFileDialog::getSaveFileName(this, tr("Save case as"), document_.caseName() + ".json",
                                                      tr("Keelson cases (*.json)"));
    if (file.isEmpty()) return false;
    try {
        document_.saveAs(file);
    } catch (const CaseError& e) {
        QMessageBox::warning(this, tr("Save case"), QString::fromStdString(e.problem().message()));
        return false;
    }
    addRecentFile(document_.filePath());
    return true;
}

bool MainWindow::maybeSave()
{
    if (!document_.isModified()) return true;
    const auto answer = QMessageBox::warning(
        this, tr("Unsaved changes"), tr("%1 has unsaved changes. Save them?").arg(document_.caseName()),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save) return save();
    return answer == QMessageBox::Discard;
}

}  // namespace keelson::gui
