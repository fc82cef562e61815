// The File menu's OpenFOAM commands: the case exported as an interFoam case for a run
// bigger than this machine (io/setup/OpenFoamExport.h), and such a run's results read back
// into the 3D view (io/results/OpenFoamResults.h).
#include <filesystem>

#include <QAction>
#include <QDir>
#include <QFileDialog>
#include <QInputDialog>
#include <QMessageBox>
#include <QStatusBar>

#include "gui/MainWindow.h"
#include "gui/view/SceneView.h"
#include "io/results/OpenFoamResults.h"
#include "io/setup/CaseRun.h"
#include "io/setup/OpenFoamExport.h"

namespace keelson::gui {

namespace fs = std::filesystem;

void MainWindow::createOpenFoamActions()
{
    exportOpenFoamAction_ = new QAction(tr("&Export to OpenFOAM..."), this);
    exportOpenFoamAction_->setStatusTip(
        tr("Write the case as an interFoam case of OpenFOAM v1912, with an Allrun script for MPI "
           "ranks"));
    connect(exportOpenFoamAction_, &QAction::triggered, this, [this] {
        const QString dir = QFileDialog::getExistingDirectory(
            this, tr("Export to OpenFOAM: an empty folder for the interFoam case"));
        if (dir.isEmpty()) return;
        bool ok = false;
        const int ranks =
            QInputDialog::getInt(this, tr("Export to OpenFOAM"),
                                 tr("MPI ranks of the OpenFOAM run:"), 1, 1, 65536, 1, &ok);
        if (!ok) return;
        const QString problem = exportToOpenFoam(dir, ranks);
        if (problem.isEmpty()) {
            QMessageBox::information(this, tr("Export to OpenFOAM"), lastOpenFoamExport_);
        } else {
            QMessageBox::warning(this, tr("Export to OpenFOAM"), problem);
        }
    });

    openOpenFoamResultsAction_ = new QAction(tr("Open OpenFOAM &Results..."), this);
    openOpenFoamResultsAction_->setStatusTip(
        tr("Show an interFoam run's time folders in the 3D view"));
    connect(openOpenFoamResultsAction_, &QAction::triggered, this, [this] {
        const QString dir =
            QFileDialog::getExistingDirectory(this, tr("Open OpenFOAM results: the case folder"));
        if (dir.isEmpty()) return;
        const fs::path converted = fs::path(dir.toStdString()) / kOpenFoamResultsFolder;
        std::error_code ec;
        if (fs::exists(converted, ec) && !fs::is_empty(converted, ec)) {
            const auto answer = QMessageBox::question(
                this, tr("Open OpenFOAM results"),
                tr("%1 holds an earlier reading of this run. Read the run again and replace "
                   "it? (No shows the earlier reading.)")
                    .arg(QString::fromStdString(converted.string())),
                QMessageBox::Yes | QMessageBox::No | QMessageBox::Cancel, QMessageBox::Yes);
            if (answer == QMessageBox::Cancel) return;
            if (answer == QMessageBox::No) {
                const QString earlier = QString::fromStdString(converted.string());
                if (view_->showResults(earlier)) {
                    resultsDirectory_ = earlier;
                } else {
                    QMessageBox::warning(this, tr("Open OpenFOAM results"),
                                         tr("The 3D view cannot show %1").arg(earlier));
                }
                return;
            }
        }
        const QString problem = openOpenFoamResults(dir, true);
        if (!problem.isEmpty()) QMessageBox::warning(this, tr("Open OpenFOAM results"), problem);
    });
}

QString MainWindow::exportToOpenFoam(const QString& dir, int ranks)
{
    const std::vector<CaseProblem> problems = document_.problems();
    if (!problems.empty()) {
        return tr("The case cannot be exported: %1")
            .arg(QString::fromStdString(problems.front().message()));
    }
    OpenFoamExportOptions options;
    options.ranks = ranks;
    OpenFoamExport result;
    try {
        result = keelson::exportToOpenFoam(document_.runnableCase(), caseFileForRun().toStdString(),
                                           dir.toStdString(), options);
    } catch (const std::exception& e) {
        const QString problem =
            tr("Export to OpenFOAM failed: %1").arg(QString::fromStdString(e.what()));
        log(problem);
        return problem;
    }
    QStringList lines;
    lines << tr("%1 cells written as an interFoam case (OpenFOAM v1912) in %2, %n MPI rank(s).",
                nullptr, ranks)
                 .arg(result.cells)
                 .arg(dir);
    for (const std::string& note : result.notes) lines << QString::fromStdString(note);
    lines << tr("Run it with %1").arg(QDir(dir).filePath(QStringLiteral("Allrun")));
    for (const QString& line : lines) log(line);
    statusBar()->showMessage(lines.front(), 8000);
    lastOpenFoamExport_ = lines.join("\n\n");
    return QString();
}

QString MainWindow::openOpenFoamResults(const QString& foamCase, bool replace)
{
    const fs::path caseDir = foamCase.toStdString();
    const fs::path converted = caseDir / kOpenFoamResultsFolder;
    try {
        std::error_code ec;
        if (replace) fs::remove_all(converted, ec);
        const fs::path folder = fs::absolute(caseDir).lexically_normal();
        const std::string name =
            (folder.has_filename() ? folder : folder.parent_path()).filename().string();
        const results::OpenFoamResults r = results::importOpenFoamResults(
            caseDir, converted, name,
            [this](const std::string& line) { log(QString::fromStdString(line)); });
        log(tr("Read %n snapshot(s) of %1 (t = %2 to %3 s)", nullptr, int(r.times.size()))
                .arg(foamCase)
                .arg(r.times.front())
                .arg(r.times.back()));
    } catch (const std::exception& e) {
        const QString problem =
            tr("Open OpenFOAM results failed: %1").arg(QString::fromStdString(e.what()));
        log(problem);
        return problem;
    }
    const QString results = QString::fromStdString(converted.string());
    if (!view_->showResults(results)) return tr("The 3D view cannot show %1").arg(results);
    resultsDirectory_ = results;
    return QString();
}

}  // namespace keelson::gui
