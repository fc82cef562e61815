// File -> Import geometry (menu, toolbar, Ctrl+I and dropped files) and the ship's preview:
// the surfaces, waterplane and towing-tank box in the 3D view, the hydrostatics panel.
#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QPointer>
#include <QStatusBar>
#include <QStringList>
#include <QStyle>
#include <QThread>
#include <QTimer>

#include "gui/MainWindow.h"
#include "gui/document/JsonPointerEdit.h"
#include "gui/geometry/GeometryImportDialog.h"
#include "gui/geometry/HydrostaticsPanel.h"
#include "gui/view/SceneView.h"
#include "io/geometry/GeometryImport.h"

namespace keelson::gui {

namespace {

QString geometryFileFilter()
{
    QStringList patterns;
    for (const std::string& extension : supportedGeometryExtensions()) {
        patterns << QStringLiteral("*.") + QString::fromStdString(extension);
    }
    return QObject::tr("Surfaces (%1);;All files (*)").arg(patterns.join(' '));
}

}  // namespace

bool MainWindow::isCaseSectionWithShip(const std::string& pointer)
{
    for (const char* part : {"/geometry", "/hydrostatics", "/domain"}) {
        if (pointer.rfind(part, 0) == 0) return true;
    }
    return false;
}

void MainWindow::createGeometryAction()
{
    importGeometryAction_ = new QAction(style()->standardIcon(QStyle::SP_FileLinkIcon), tr("&Import geometry..."), this);
    importGeometryAction_->setShortcut(QKeySequence(QStringLiteral("Ctrl+I")));
    importGeometryAction_->setStatusTip(tr("Add a hull, propeller or appendage surface (STL, OBJ, ...) to the case"));
    connect(importGeometryAction_, &QAction::triggered, this, [this] {
        const QString folder = document_.hasFile() ? QFileInfo(document_.filePath()).absolutePath() : QString();
        const QString file =
            QFileDialog::getOpenFileName(this, tr("Import geometry"), folder, geometryFileFilter());
        if (!file.isEmpty()) importGeometry(file);
    });
}

void MainWindow::connectShipPreview()
{
    connect(&document_, &CaseDocument::documentReset, this, [this] { requestShipPreview(); });
    connect(&document_, &CaseDocument::filePathChanged, this, [this] { requestShipPreview(); });
    connect(&document_, &CaseDocument::changed, this, [this](const QString& pointer) {
        for (const char* part : {"/geometry", "/hydrostatics", "/domain", "/fluids"}) {
            if (pointer.startsWith(part) || pointer.isEmpty()) {
                requestShipPreview();
                return;
            }
        }
    });
    connect(&ship_, &ShipPreview::ready, this, [this](const ShipPreviewResultPtr& result) {
        view_->setShip(result->drawing);
        hydrostatics_->showResult(result);
    });
    connect(&ship_, &ShipPreview::surfacesImported, this, [this](const QStringList& reports) {
        for (const QString& report : reports) {
            for (const QString& line : report.split('\n', Qt::SkipEmptyParts)) log(line);
        }
    });
    connect(hydrostatics_, &HydrostaticsPanel::message, this, [this](const QString& text) {
        log(text);
        statusBar()->showMessage(text, 8000);
    });
}

void MainWindow::requestShipPreview()
{
    if (ship_.result() == nullptr) hydrostatics_->showBusy(tr("Reading the case's surfaces..."));
    ship_.request(document_.caseJson(), caseFileForRun());
}

void MainWindow::importGeometry(const QString& file)
{
    if (run_.isActive()) {
        statusBar()->showMessage(tr("Stop the run before importing geometry"), 6000);
        return;
    }
    if (geometryReader_ != nullptr) {
        statusBar()->showMessage(tr("Still reading the last surface file"), 6000);
        return;
    }
    if (!isSupportedGeometryFile(file.toStdString())) {
        showImportError(file, tr("not a surface format Keelson reads (it reads %1)")
                                  .arg(geometryFileFilter().section('(', 1).section(')', 0, 0)));
        return;
    }
    statusBar()->showMessage(tr("Reading %1 ...").arg(file));
    // The file's own coordinates (metres and +x/+z leave them as they are), for the dialog's
    // bounding box; the case's import with the chosen unit and axes follows in ShipPreview.
    QPointer<MainWindow> self(this);
    geometryReader_ = QThread::create([self, file] {
        std::shared_ptr<const ImportedSurface> surface;
        QString error;
        try {
            surface = std::make_shared<const ImportedSurface>(keelson::importGeometry(file.toStdString()));
        } catch (const std::exception& e) {
            error = QString::fromStdString(e.what());
        }
        // The destructor waits for this thread, so `self` is alive while the call is queued.
        QMetaObject::invokeMethod(self.data(), [self, file, surface, error] {
            if (!self) return;
            self->geometryReader_->wait();
            delete self->geometryReader_;
            self->geometryReader_ = nullptr;
            self->statusBar()->clearMessage();
            if (surface)
                self->showImportDialog(file, surface);
            else
                self->showImportError(file, error);
        }, Qt::QueuedConnection);
    });
    geometryReader_->start();
}

void MainWindow::showImportDialog(const QString& file, const std::shared_ptr<const ImportedSurface>& surface)
{
    auto* dialog = new GeometryImportDialog(file, surface->surface.boundingBox(), surface->surface.nTriangles(),
                                            document_.caseJson(), this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &QDialog::accepted, this, [this, dialog] {
        const SurfaceImportChoice choice = dialog->choice();
        const nlohmann::json entry = surfaceEntry(choice, document_.hasFile() ? document_.filePath() : QString());
        const EditOutcome outcome = appendSurface(document_, entry);
        if (!outcome) {
            showImportError(choice.file, outcome.reason);
            return;
        }
        log(tr("Imported %1 as surface '%2' (%3)")
                .arg(choice.file, QString::fromStdString(choice.name), QString::fromStdString(entry.dump())));
        const std::optional<nlohmann::json> surfaces = valueAt(document_.caseJson(), "/geometry/surfaces");
        if (surfaces && surfaces->is_array() && !surfaces->empty()) {
            const std::string pointer = "/geometry/surfaces/" + std::to_string(surfaces->size() - 1);
            // The tree rebuilds in a later turn of the event loop; select after it.
            QTimer::singleShot(0, this, [this, pointer] { tree_->selectPointer(pointer); });
        }
    });
    dialog->open();
}

void MainWindow::showImportError(const QString& file, const QString& reason)
{
    log(tr("Import of %1 failed: %2").arg(file, reason));
    auto* box = new QMessageBox(QMessageBox::Warning, tr("Import geometry"),
                                tr("%1 cannot be imported:\n\n%2").arg(file, reason), QMessageBox::Ok, this);
    box->setObjectName(QStringLiteral("geometryImportError"));
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
}

}  // namespace keelson::gui
